// Periodic-boundary unwrapping: molecules that the MD engine split across the box (each
// atom wrapped into the unit cell on its own) made whole again, in any triclinic box
// (GROMACS's convention: a along x, b in the xy plane; a rhombic dodecahedron included).
//
// Molecules are the connected parts of a bond graph found once from the topology: bonds
// within a residue and between consecutive residues of a chain (peptide and nucleic
// backbone links), by the covalent-radius rule of common/chem/bonds.h, with each distance
// taken as the minimum image in the first frame's box. Each frame then places every
// molecule's atoms by a breadth-first walk over its bonds, each atom at the image nearest
// its already placed neighbour; the first atom of a molecule stays where the file has it.
// O(atoms) a frame. Bonds longer than half the box's smallest width cannot be told from
// their images (no real molecule has one).
#pragma once
#include <cstdint>
#include <vector>

#include "common/chem/structure.h"
#include "common/traj/trajectory.h"

namespace ocular {

class PbcUnwrapper {
 public:
  // `topology`: the atoms (names, elements, residues); `box`: the first frame's box,
  // `positions`: its coordinates (for the minimum-image bond distances).
  PbcUnwrapper(const Structure& topology, const UnitCell& box, const std::vector<Vec3d>& positions);
  // Makes every molecule of `positions` whole in `box` (InputError for a degenerate box).
  void unwrap(const UnitCell& box, std::vector<Vec3d>* positions) const;
  size_t molecule_count() const { return molecule_start_.size(); }
  size_t bond_count() const { return bond_count_; }

 private:
  std::vector<uint32_t> order_;           // atoms molecule by molecule in walk order
  std::vector<uint32_t> parent_;          // per atom: its placed neighbour (itself for a root)
  std::vector<uint32_t> molecule_start_;  // index into order_ of each molecule's root
  size_t bond_count_ = 0;
};

// The minimum-image displacement of d in `box` (lower-triangular reduction, exact for
// |d| below half the box's smallest width).
Vec3d minimum_image(const Vec3d& d, const UnitCell& box);

}  // namespace ocular
