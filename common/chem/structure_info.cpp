#include "common/chem/structure_info.h"

#include <cstdio>
#include <sstream>

namespace ocular {
namespace {

std::string vec3(const Vec3d& v) {
  char buf[128];
  std::snprintf(buf, sizeof(buf), "%.3f %.3f %.3f A", v.x, v.y, v.z);
  return buf;
}

}  // namespace

StructureSummary summarize_structure(const Structure& s, const std::vector<Bond>& bonds) {
  StructureSummary r;
  r.atoms = s.atom_count();
  for (uint8_t f : s.flags) {
    r.protein += (f & ATOM_PROTEIN) != 0;
    r.nucleic += (f & ATOM_NUCLEIC) != 0;
    r.water += (f & ATOM_WATER) != 0;
    r.other_hetero += (f & ATOM_HETERO) && !(f & ATOM_WATER);
    r.hydrogen += (f & ATOM_HYDROGEN) != 0;
  }
  for (const Chain& c : s.chains) {
    bool seen = false;
    for (const std::string& n : r.chain_names) seen = seen || n == c.name;
    if (!seen) r.chain_names.push_back(c.name);
  }
  r.residues = s.residues.size();
  r.segments = s.chains.size();
  r.bonds = bonds.size();
  r.bounds = s.bounds();
  return r;
}

std::string describe_structure(const Structure& s, const std::vector<Bond>& bonds) {
  const StructureSummary r = summarize_structure(s, bonds);
  const std::vector<std::string>& names = r.chain_names;
  std::ostringstream o;
  o << "file: " << s.source << "\n";
  o << "model: " << (s.model.empty() ? "1" : s.model) << "\n";
  o << "atoms: " << r.atoms << " (protein " << r.protein << ", nucleic " << r.nucleic << ", water " << r.water
    << ", other hetero " << r.other_hetero << ", hydrogen " << r.hydrogen << ")\n";
  o << "residues: " << r.residues << "\n";
  o << "chains: " << names.size();
  if (!names.empty()) {
    o << " (";
    for (size_t i = 0; i < names.size(); ++i) o << (i ? " " : "") << (names[i].empty() ? "''" : names[i]);
    o << ")";
  }
  if (r.segments != names.size()) o << " in " << r.segments << " segments";
  o << "\n";
  o << "bonds: " << r.bonds << "\n";
  const Bounds3d& b = r.bounds;
  if (b.empty()) {
    o << "bounding box: empty\n";
  } else {
    o << "bounding box min: " << vec3(b.lo) << "\n";
    o << "bounding box max: " << vec3(b.hi) << "\n";
    o << "bounding box size: " << vec3(b.extent()) << "\n";
  }
  return o.str();
}

}  // namespace ocular
