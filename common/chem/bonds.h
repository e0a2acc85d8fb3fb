// Covalent bonds from distances: atoms i, j are bonded when
//   0.4 A < |p_i - p_j| < cov_i + cov_j + 0.45 A
// (Cordero covalent radii, element_data.h), except: no hydrogen-hydrogen bonds; a water
// atom bonds only within its own residue and only O-H; atoms of different altlocs
// (both non-blank) are never bonded.
//
// A hashed uniform grid (cell = the largest bonding distance present) makes this O(n)
// in the number of atoms for any spread of coordinates: memory is proportional to the
// atom count, never to the bounding box. Atoms at identical positions are handled as
// one group, so even a million atoms at one point take linear time.
#pragma once
#include <vector>

#include "common/chem/structure.h"

namespace ocular {

constexpr float kBondToleranceA = 0.45f;    // added to the sum of covalent radii
constexpr float kMinBondDistanceA = 0.4f;   // closer atoms are coincident, not bonded

// Bonds sorted by (first, second), first < second. Atoms with non-finite positions
// get none.
std::vector<Bond> detect_bonds(const Structure& s);

}  // namespace ocular
