// Grouping topology records into residues and chains (topology_builder.h).
#include "common/chem/topology_builder.h"

#include <cstring>

#include <gemmi/resinfo.hpp>

#include "common/base/text.h"
#include "common/chem/element_data.h"

namespace ocular {
namespace {

bool in_list(const std::string& s, const char* const* list) {
  for (; *list; ++list)
    if (s == *list) return true;
  return false;
}

bool has_name(const std::vector<std::string>& names, const char* want) {
  for (const std::string& n : names) {
    if (n == want) return true;
    // Old nucleotide names write ' as *: C1*.
    if (n.size() == std::strlen(want) && n.back() == '*' && want[n.size() - 1] == '\'' &&
        n.compare(0, n.size() - 1, want, n.size() - 1) == 0)
      return true;
  }
  return false;
}

}  // namespace

ResidueClass classify_residue(const std::string& name, const std::vector<std::string>& atom_names) {
  static const char* const kWater[] = {"SOL", "TIP3", "TIP4", "TIP5", "TIP", "TP3", "TP4", "TP5", "T3P", "T4P",
                                       "T5P", "SPC", "SPCE", "OPC", "OPC3", "SWM4", "HO4", "HO5", nullptr};
  static const char* const kAminoAcid[] = {"HSD", "HSE", "HSP", "HID", "HIE", "HIP", "HIN", "CYX", "CYM",
                                           "ASH", "ASPP", "GLH", "GLUP", "LYN", "LSN", "ARN", "TYM", nullptr};
  const std::string up = ascii_upper(name);
  const gemmi::ResidueInfo ri = gemmi::find_tabulated_residue(up);
  if (ri.is_water() || in_list(up, kWater)) return ResidueClass::Water;
  if (ri.is_amino_acid() || in_list(up, kAminoAcid) ||
      (!ri.found() && has_name(atom_names, "N") && has_name(atom_names, "CA") && has_name(atom_names, "C")))
    return ResidueClass::Protein;
  if (ri.is_nucleic_acid() || (!ri.found() && has_name(atom_names, "C1'") && has_name(atom_names, "C4'") &&
                               (has_name(atom_names, "P") || has_name(atom_names, "O3'"))))
    return ResidueClass::Nucleic;
  return ResidueClass::Other;
}

TopologyBuilder::TopologyBuilder(const std::string& source, const std::string& model, size_t expected_atoms) {
  s_.source = source;
  s_.model = model;
  s_.position.reserve(expected_atoms);
  s_.element.reserve(expected_atoms);
  s_.vdw_radius_A.reserve(expected_atoms);
  s_.b_factor.reserve(expected_atoms);
  s_.occupancy.reserve(expected_atoms);
  s_.residue.reserve(expected_atoms);
  s_.flags.reserve(expected_atoms);
  s_.atom_name.reserve(expected_atoms);
  s_.altloc.reserve(expected_atoms);
  s_.serial.reserve(expected_atoms);
}

void TopologyBuilder::add(TopologyAtom atom) {
  if (!residue_.empty()) {
    const TopologyAtom& r = residue_.front();
    if (r.chain != atom.chain || r.residue_number != atom.residue_number || r.icode != atom.icode ||
        r.residue_name != atom.residue_name)
      close_residue();
  }
  residue_.push_back(std::move(atom));
}

void TopologyBuilder::close_residue() {
  if (residue_.empty()) return;
  const TopologyAtom& first = residue_.front();
  if (s_.chains.empty() || s_.chains.back().name != first.chain) {
    Chain c;
    c.name = first.chain;
    c.first_residue = uint32_t(s_.residues.size());
    s_.chains.push_back(c);
  }
  std::vector<std::string> names;
  names.reserve(residue_.size());
  for (const TopologyAtom& a : residue_) names.push_back(a.name);
  const ResidueClass cls = classify_residue(first.residue_name, names);
  uint8_t rflags = 0;
  switch (cls) {
    case ResidueClass::Water: rflags = ATOM_WATER | ATOM_HETERO; break;
    case ResidueClass::Protein: rflags = ATOM_PROTEIN; break;
    case ResidueClass::Nucleic: rflags = ATOM_NUCLEIC; break;
    case ResidueClass::Other: rflags = ATOM_HETERO; break;
  }
  Residue res;
  res.name = first.residue_name;
  res.seq_num = first.residue_number;
  res.icode = first.icode;
  res.chain = int(s_.chains.size() - 1);
  res.first_atom = uint32_t(s_.position.size());
  res.atom_count = uint32_t(residue_.size());
  const uint32_t res_index = uint32_t(s_.residues.size());
  for (TopologyAtom& a : residue_) {
    int z = a.element >= 0 ? a.element : element_from_atom_name(a.name, a.residue_name, cls, residue_.size());
    if (z < 0 || z > kMaxAtomicNumber) z = 0;
    s_.position.push_back(a.position_A);
    s_.element.push_back(uint8_t(z));
    s_.vdw_radius_A.push_back(element_info(z).vdw_radius_A);
    s_.b_factor.push_back(0.0f);
    s_.occupancy.push_back(1.0f);
    s_.residue.push_back(res_index);
    s_.flags.push_back(uint8_t(rflags | (z == 1 ? ATOM_HYDROGEN : 0)));
    s_.atom_name.push_back(std::move(a.name));
    s_.altloc.push_back(' ');
    s_.serial.push_back(a.serial);
  }
  s_.residues.push_back(std::move(res));
  ++s_.chains.back().residue_count;
  residue_.clear();
}

Structure TopologyBuilder::finish() {
  close_residue();
  return std::move(s_);
}

}  // namespace ocular
