// The summary `ocular info` prints for a loaded structure.
#pragma once
#include <string>
#include <vector>

#include "common/chem/structure.h"

namespace ocular {

// Plain lines, always in this order:
//   file: <source>
//   model: <name>
//   atoms: N (protein N, nucleic N, water N, other hetero N, hydrogen N)
//   residues: N
//   chains: N (A B C)            distinct names in file order; "+ segments" if split
//   bonds: N
//   bounding box min: x y z A
//   bounding box max: x y z A
//   bounding box size: x y z A
// "other hetero" counts HETATM/non-polymer atoms that are not water.
std::string describe_structure(const Structure& s, const std::vector<Bond>& bonds);

// The same facts as numbers (`ocular info --json`).
struct StructureSummary {
  size_t atoms = 0, protein = 0, nucleic = 0, water = 0, other_hetero = 0, hydrogen = 0;
  size_t residues = 0, bonds = 0, segments = 0;  // segments: chain runs in the file
  std::vector<std::string> chain_names;          // distinct, in file order
  Bounds3d bounds;                               // empty for no atoms
};
StructureSummary summarize_structure(const Structure& s, const std::vector<Bond>& bonds);

}  // namespace ocular
