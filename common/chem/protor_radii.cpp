#include "common/chem/protor_radii.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <functional>
#include <sstream>
#include <unordered_map>

#include "common/chem/element_data.h"
#include "common/chem/freesasa_config.h"
#include "common/base/error.h"
#include "common/base/input_file.h"
#include "common/base/text.h"
#include "common/chem/selection.h"

namespace ocular {

namespace {


// ProtOr classes and radii (Tsai et al. 1999, Table 2; the extra classes as FreeSASA 2.1's
// protor.config defines them).
const std::unordered_map<std::string, double>& class_radii() {
  static const std::unordered_map<std::string, double> m = {
      {"C3H0", 1.61}, {"C3H1", 1.76}, {"C4H1", 1.88}, {"C4H2", 1.88}, {"C4H3", 1.88},
      {"N3H0", 1.64}, {"N3H1", 1.64}, {"N3H2", 1.64}, {"N4H3", 1.64}, {"N2H0", 1.64},
      {"N2H2", 1.64}, {"O1H0", 1.42}, {"O2H0", 1.46}, {"O2H1", 1.46}, {"O2H2", 1.46},
      {"S2H0", 1.77}, {"S2H1", 1.77}, {"P4H0", 1.80}, {"SE2H0", 1.90}, {"SE2H1", 1.90},
      {"X1H0", 1.50},
  };
  return m;
}

// Atom classes per residue, as "ATOM CLASS" pairs. Amino acids share the backbone below.
const char* const kAminoBackbone = "N N3H2 CA C4H1 C C3H0 O O1H0 OXT O2H1";
struct ResidueClasses {
  const char* residue;
  bool amino_backbone;
  const char* atoms;
};
// clang-format off
const ResidueClasses kResidues[] = {
    {"ALA", true, "CB C4H3"},
    {"ARG", true, "CB C4H2 CG C4H2 CD C4H2 NE N3H1 CZ C3H0 NH1 N3H2 NH2 N3H2"},
    {"ASN", true, "CB C4H2 CG C3H0 OD1 O1H0 ND2 N3H2"},
    {"ASP", true, "CB C4H2 CG C3H0 OD1 O1H0 OD2 O2H1"},
    {"CYS", true, "CB C4H2 SG S2H1"},
    {"GLN", true, "CB C4H2 CG C4H2 CD C3H0 OE1 O1H0 NE2 N3H2"},
    {"GLU", true, "CB C4H2 CG C4H2 CD C3H0 OE1 O1H0 OE2 O2H1"},
    {"GLY", true, "CA C4H2"},
    {"HIS", true, "CB C4H2 CG C3H0 ND1 N3H1 CD2 C3H1 CE1 C3H1 NE2 N3H1"},
    {"ILE", true, "CB C4H1 CG1 C4H2 CG2 C4H3 CD1 C4H3"},
    {"LEU", true, "CB C4H2 CG C4H1 CD1 C4H3 CD2 C4H3"},
    {"LYS", true, "CB C4H2 CG C4H2 CD C4H2 CE C4H2 NZ N4H3"},
    {"MET", true, "CB C4H2 CG C4H2 SD S2H0 CE C4H3"},
    {"PHE", true, "CB C4H2 CG C3H0 CD1 C3H1 CD2 C3H1 CE1 C3H1 CE2 C3H1 CZ C3H1"},
    {"PRO", true, "N N3H1 CB C4H2 CG C4H2 CD C4H2"},
    {"SER", true, "CB C4H2 OG O2H1"},
    {"THR", true, "CB C4H1 OG1 O2H1 CG2 C4H3"},
    {"TRP", true, "CB C4H2 CG C3H0 CD1 C3H1 CD2 C3H0 NE1 N3H1 CE2 C3H0 CE3 C3H1 CZ2 C3H1 CZ3 C3H1 CH2 C3H1"},
    {"TYR", true, "CB C4H2 CG C3H0 CD1 C3H1 CD2 C3H1 CE1 C3H1 CE2 C3H1 CZ C3H0 OH O2H1"},
    {"VAL", true, "CB C4H1 CG1 C4H3 CG2 C4H3"},
    {"ASX", true, "CB C4H2 CG C3H0 XD1 X1H0 XD2 X1H0"},
    {"GLX", true, "CB C4H2 CG C4H2 CD C3H0 XE1 X1H0 XE2 X1H0"},
    {"SEC", true, "CB C4H2 SE SE2H1"},
    {"MSE", true, "CB C4H2 CG C4H2 SE SE2H0 CE C4H3"},
    {"PYL", true, "CB2 C4H3 CG2 C4H1 CD2 C4H2 CE2 C3H1 N2 N2H0 CA2 C4H1 C2 C3H0 O2 O1H0 NZ N3H1 "
                  "CE C4H2 CD C4H2 CG C4H2 CB C4H2"},
    {"HOH", false, "O O2H2"},
    {"NH2", false, "N N2H2"},
    {"ACE", false, "C C3H1 O O1H0 CH3 C4H3"},
};
// Nucleotides: phosphate and sugar, then the base.
const char* const kPhosphateSugar =
    "OP3 O2H1 P P4H0 OP1 O1H0 OP2 O2H1 O5' O2H0 C5' C4H2 C4' C4H1 O4' O2H0 C3' C4H1 O3' O2H1 "
    "C1' C4H1";
const char* const kRiboseExtra = "C2' C4H1 O2' O2H1";
const char* const kDeoxyExtra = "C2' C4H2";
struct Base {
  const char* letter;
  const char* atoms;
};
const Base kBases[] = {
    {"A", "N9 N3H0 C8 C3H1 N7 N2H0 C5 C3H0 C6 C3H0 N6 N3H2 N1 N2H0 C2 C3H1 N3 N2H0 C4 C3H0"},
    {"C", "N1 N3H0 C2 C3H0 O2 O1H0 N3 N2H0 C4 C3H0 N4 N3H2 C5 C3H1 C6 C3H1"},
    {"G", "N9 N3H0 C8 C3H1 N7 N2H0 C5 C3H0 C6 C3H0 O6 O1H0 N1 N3H1 C2 C3H0 N2 N3H2 N3 N2H0 C4 C3H0"},
    {"I", "N9 N3H0 C8 C3H1 N7 N2H0 C5 C3H0 C6 C3H0 O6 O1H0 N1 N3H1 C2 C3H1 N3 N2H0 C4 C3H0"},
    {"T", "N1 N3H0 C2 C3H0 O2 O1H0 N3 N3H1 C4 C3H0 O4 O1H0 C5 C3H0 C7 C4H3 C6 C3H1"},
    {"U", "N1 N3H0 C2 C3H0 O2 O1H0 N3 N3H1 C4 C3H0 O4 O1H0 C5 C3H1 C6 C3H1"},
};
// clang-format on

using ClassTable = std::unordered_map<std::string, std::unordered_map<std::string, std::string>>;

void add_pairs(std::unordered_map<std::string, std::string>& m, const char* pairs) {
  std::istringstream in(pairs);
  std::string atom, cls;
  while (in >> atom >> cls) m[atom] = cls;  // later entries override (PRO N, GLY CA)
}

const ClassTable& class_table() {
  static const ClassTable t = [] {
    ClassTable t;
    for (const ResidueClasses& r : kResidues) {
      auto& m = t[r.residue];
      if (r.amino_backbone) add_pairs(m, kAminoBackbone);
      add_pairs(m, r.atoms);
    }
    for (const Base& b : kBases) {
      for (bool deoxy : {false, true}) {
        // Thymine (T) and deoxythymidine (DT) both have the deoxy sugar in the PDB's
        // definitions that FreeSASA's table follows.
        std::string name = (deoxy ? "D" : "") + std::string(b.letter);
        auto& m = t[name];
        add_pairs(m, kPhosphateSugar);
        add_pairs(m, (deoxy || name == "T") ? kDeoxyExtra : kRiboseExtra);
        add_pairs(m, b.atoms);
      }
    }
    return t;
  }();
  return t;
}

}  // namespace

std::string protor_class(const std::string& residue_name, const std::string& atom_name) {
  const ClassTable& t = class_table();
  auto r = t.find(ascii_upper(residue_name));
  if (r == t.end()) return "";
  auto a = r->second.find(ascii_upper(atom_name));
  return a == r->second.end() ? "" : a->second;
}

std::optional<double> protor_radius(const std::string& residue_name, const std::string& atom_name) {
  std::string c = protor_class(residue_name, atom_name);
  if (c.empty()) return std::nullopt;
  return class_radii().at(c);
}

std::vector<std::pair<std::string, std::string>> protor_table_atoms() {
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& [residue, atoms] : class_table())
    for (const auto& a : atoms) out.emplace_back(residue, a.first);
  std::sort(out.begin(), out.end());
  return out;
}

bool RadiiTable::add(const std::string& residue_name, const std::string& atom_name, double radius_A) {
  std::string r = ascii_upper(residue_name), a = ascii_upper(atom_name);
  if (r == "*") return wildcard_.emplace(a, radius_A).second;
  return exact_.emplace(std::make_pair(r, a), radius_A).second;
}

std::optional<double> RadiiTable::lookup(const std::string& residue_name, const std::string& atom_name) const {
  std::string a = ascii_upper(atom_name);
  auto e = exact_.find({ascii_upper(residue_name), a});
  if (e != exact_.end()) return e->second;
  auto w = wildcard_.find(a);
  if (w != wildcard_.end()) return w->second;
  return std::nullopt;
}

double parse_table_radius(const std::string& field, const std::string& name_for_messages, int line_no) {
  char* end = nullptr;
  double r = std::strtod(field.c_str(), &end);
  if (end == field.c_str() || *end != '\0' || !std::isfinite(r) || !(r > 0) || r > kMaxTableRadiusA)
    throw InputError(name_for_messages, line_no,
                     "radius '" + shorten(field, 40) + "' is not a number in (0, " +
                         std::to_string(int(kMaxTableRadiusA)) + "] (Angstrom)");
  return r;
}

RadiiTable parse_radii_table(const std::string& text, const std::string& name_for_messages) {
  if (looks_like_freesasa_config(text)) return parse_freesasa_config(text, name_for_messages);
  RadiiTable t;
  t.source = name_for_messages;
  std::map<std::pair<std::string, std::string>, int> first_line;
  for (const RadiusFileLine& l : radius_file_lines(text)) {
    const int line_no = l.number;
    const std::vector<std::string>& f = l.words;
    if (f.size() != 3)
      throw InputError(name_for_messages, line_no,
                       "expected 'RESNAME ATOMNAME RADIUS' (3 fields), got " + std::to_string(f.size()));
    const double r = parse_table_radius(f[2], name_for_messages, line_no);
    auto key = std::make_pair(ascii_upper(f[0]), ascii_upper(f[1]));
    auto [it, inserted] = first_line.emplace(key, line_no);
    if (!inserted)
      throw InputError(name_for_messages, line_no,
                       "repeated entry " + shorten(f[0], 40) + " " + shorten(f[1], 40) + " (first on line " + std::to_string(it->second) + ")");
    t.add(key.first, key.second, r);
  }
  if (t.size() == 0)
    throw InputError(name_for_messages + ": no radius entries (expected lines 'RESNAME ATOMNAME RADIUS')");
  return t;
}

RadiiTable load_radii_table(const std::string& path) {
  return parse_radii_table(read_input_file(path, "radius table", InputKind::Text), path);
}

double element_radius_A(int atomic_number) {
  return std::round(double(element_info(atomic_number).vdw_radius_A) * 100.0) / 100.0;
}

namespace {

AtomRadii assign(const Structure& s, const std::function<std::optional<double>(size_t)>& get) {
  AtomRadii out;
  const size_t n = s.atom_count();
  out.radius_A.resize(n);
  out.from_fallback.assign(n, 0);
  for (size_t i = 0; i < n; ++i) {
    std::optional<double> r = get(i);
    if (r) {
      out.radius_A[i] = *r;
    } else {
      out.radius_A[i] = element_radius_A(s.element[i]);
      out.from_fallback[i] = 1;
    }
  }
  return out;
}

}  // namespace

AtomRadii assign_protor_radii(const Structure& s) {
  return assign(s, [&](size_t i) { return protor_radius(s.residues[s.residue[i]].name, s.atom_name[i]); });
}

AtomRadii assign_table_radii(const Structure& s, const RadiiTable& table) {
  return assign(s, [&](size_t i) { return table.lookup(s.residues[s.residue[i]].name, s.atom_name[i]); });
}

AtomRadii assign_element_radii(const Structure& s) {
  AtomRadii out = assign(s, [](size_t) { return std::optional<double>(); });
  // Here the element radius is the set itself; only atoms without a published radius
  // (unknown elements and Z > 103: element_data.h's 2.0 A stand-in) count as fallbacks.
  for (size_t i = 0; i < s.atom_count(); ++i)
    out.from_fallback[i] = std::string(element_info(s.element[i]).radius_source).rfind("fallback", 0) == 0;
  return out;
}

ProtorAtoms protor_atoms(const Structure& s, const std::string& selection) {
  const std::vector<uint8_t> mask = evaluate_selection(s, selection);
  const AtomRadii radii = assign_protor_radii(s);
  ProtorAtoms out;
  for (size_t i = 0; i < s.atom_count(); ++i)
    if (mask[i]) {
      out.index.push_back(uint32_t(i));
      out.centers.push_back(s.position[i]);
      out.radii_A.push_back(radii.radius_A[i]);
    }
  return out;
}

}  // namespace ocular
