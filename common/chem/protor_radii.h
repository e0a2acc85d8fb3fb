// Atomic radii for surface areas: the ProtOr set and user radius tables.
//
// ProtOr: J. Tsai, R. Taylor, C. Chothia, M. Gerstein, "The packing density in proteins:
// standard radii and volumes", J. Mol. Biol. 290, 253 (1999), as FreeSASA 2.1 uses it by
// default (its protor.config): each atom of a known residue (the 20 amino acids, ASX, GLX,
// SEC, MSE, PYL, the ACE and NH2 caps, HOH, ribo- and deoxyribonucleotides A C G I T U
// DA DC DG DI DT DU) belongs to a class with a radius, in Angstrom:
//   C3H0 1.61   C3H1 1.76   C4H1, C4H2, C4H3 1.88
//   N3H0, N3H1, N3H2, N4H3, N2H0, N2H2 1.64   O1H0 1.42   O2H0, O2H1, O2H2 1.46
//   S2H0, S2H1 1.77   P4H0 1.80   SE2H0, SE2H1 1.90   X1H0 (ASX/GLX XD1 ...) 1.50
// (the class names say valence and attached hydrogens: C3H1 is an aromatic CH).
// Atoms that are not in the table (other residues, hydrogens, unusual names) get their
// element's van der Waals radius (element_data.h: Bondi 1964) and are counted as
// fallbacks; FreeSASA's default (--unknown=guess) likewise guesses from the element, from
// its own element table, so results on such atoms may differ from FreeSASA's.
//
// Radius tables (`ocular area --radii FILE`) come in two formats, told apart by content:
//  - simple: one entry per line,
//      RESNAME ATOMNAME RADIUS      e.g.  "ALA CB 1.88", "* OXT 1.46"
//  - FreeSASA's classifier configuration (its protor.config, naccess.config, oons.config),
//    recognised by a line starting with "types:", "atoms:" or "name:"; see
//    freesasa_config.h.
// In both, '*' (FreeSASA: ANY) as residue matches any residue (an exact residue entry
// wins over it); residue and atom names are case-insensitive; '#' starts a comment;
// blank lines are ignored. Every malformed line (wrong field count, a radius that is not
// a finite number in (0, kMaxTableRadiusA], a repeated entry) is an InputError naming the
// file and line; a table without entries is an error too.
#pragma once
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "common/chem/structure.h"

namespace ocular {

// ProtOr radius of atom `atom_name` of residue `residue_name` (case-insensitive), or
// nullopt when the pair is not in the ProtOr table.
std::optional<double> protor_radius(const std::string& residue_name, const std::string& atom_name);

// ProtOr class name ("C4H1", ...) of the atom, or "" when not in the table.
std::string protor_class(const std::string& residue_name, const std::string& atom_name);

// Every (residue, atom) pair of the ProtOr table, upper case, sorted.
std::vector<std::pair<std::string, std::string>> protor_table_atoms();

class RadiiTable {
 public:
  // Exact (residue, atom) entry, else the '*' entry for the atom, else nullopt.
  std::optional<double> lookup(const std::string& residue_name, const std::string& atom_name) const;
  size_t size() const { return exact_.size() + wildcard_.size(); }
  // Adds an entry (residue "*": any residue); false, changing nothing, when the pair is
  // already there. The parsers check the radius.
  bool add(const std::string& residue_name, const std::string& atom_name, double radius_A);
  std::string source;  // file name, for messages
  std::string name;    // FreeSASA's "name:" ("ProtOr"); "" for the simple format

 private:
  std::map<std::pair<std::string, std::string>, double> exact_;  // upper-case names
  std::map<std::string, double> wildcard_;
};

// The largest radius a table may give (coarse-grained beads stay well below).
constexpr double kMaxTableRadiusA = 100;

// The radius written `field` on line `line_no`: a finite number in (0, kMaxTableRadiusA]
// A, else an InputError naming the file and line.
double parse_table_radius(const std::string& field, const std::string& name_for_messages, int line_no);

// Parses the text of a radius table, either format; `name_for_messages` stands for the
// file in errors.
RadiiTable parse_radii_table(const std::string& text, const std::string& name_for_messages);
// Reads and parses a radius table file (InputError if unreadable).
RadiiTable load_radii_table(const std::string& path);

// Radii of the atoms of a structure, with where each came from.
struct AtomRadii {
  std::vector<double> radius_A;          // one per atom of the structure
  std::vector<uint8_t> from_fallback;    // 1 where the element radius stood in
};

// ProtOr radii for every atom of `s` (fallback: element van der Waals radius).
AtomRadii assign_protor_radii(const Structure& s);
// Radii from `table` (fallback: element van der Waals radius).
AtomRadii assign_table_radii(const Structure& s, const RadiiTable& table);
// Element van der Waals radii (element_data.h, Bondi 1964 where tabulated).
AtomRadii assign_element_radii(const Structure& s);

// FreeSASA's default atom set: no HETATM records, no hydrogens (selection.h language).
constexpr const char* kFreeSasaSelection = "not hetero and not hydrogen";

// The atoms `selection` picks, with their ProtOr radii: the input of the area peers
// (FreeSASA, PyMOL) and benchmarks, in the structure's atom order.
struct ProtorAtoms {
  std::vector<uint32_t> index;   // atom index in the structure
  std::vector<Vec3d> centers;    // A
  std::vector<double> radii_A;   // ProtOr (element radius where the table has none)
};
ProtorAtoms protor_atoms(const Structure& s, const std::string& selection = kFreeSasaSelection);

// Element van der Waals radius as a double, rounded to the table's 0.01 A precision (the
// table stores floats: 1.7f would otherwise enter the area as 1.70000005).
double element_radius_A(int atomic_number);

}  // namespace ocular
