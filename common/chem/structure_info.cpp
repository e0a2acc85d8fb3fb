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

std::string describe_structure(const Structure& s, const std::vector<Bond>& bonds) {
  size_t protein = 0, nucleic = 0, water = 0, hetero = 0, hydrogen = 0;
  for (uint8_t f : s.flags) {
    protein += (f & ATOM_PROTEIN) != 0;
    nucleic += (f & ATOM_NUCLEIC) != 0;
    water += (f & ATOM_WATER) != 0;
    hetero += (f & ATOM_HETERO) && !(f & ATOM_WATER);
    hydrogen += (f & ATOM_HYDROGEN) != 0;
  }
  std::vector<std::string> names;  // distinct, first-appearance order
  for (const Chain& c : s.chains) {
    bool seen = false;
    for (const std::string& n : names) seen = seen || n == c.name;
    if (!seen) names.push_back(c.name);
  }

  std::ostringstream o;
  o << "file: " << s.source << "\n";
  o << "model: " << (s.model.empty() ? "1" : s.model) << "\n";
  o << "atoms: " << s.atom_count() << " (protein " << protein << ", nucleic " << nucleic
    << ", water " << water << ", other hetero " << hetero << ", hydrogen " << hydrogen << ")\n";
  o << "residues: " << s.residues.size() << "\n";
  o << "chains: " << names.size();
  if (!names.empty()) {
    o << " (";
    for (size_t i = 0; i < names.size(); ++i) o << (i ? " " : "") << (names[i].empty() ? "''" : names[i]);
    o << ")";
  }
  if (s.chains.size() != names.size()) o << " in " << s.chains.size() << " segments";
  o << "\n";
  o << "bonds: " << bonds.size() << "\n";
  Bounds3d b = s.bounds();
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
