// Atom clusters shared by the SES tests of both backends (tests/exact, tests/rt).
#pragma once
#include <utility>
#include <vector>

#include "common/base/vec3.h"

namespace ocular::test {

// The 14-atom cluster (radii 1.2 - 2.0 A in a box of 8 A) that was refused at p = 3 as
// "entered by the probe rolling over atoms 8 and 12": atom 8 is buried from p = 1.934, and
// the union-of-caps routine read two caps larger than hemispheres with nearly opposite
// axes as disjoint, so that a phantom saddle 8-12 of 3.85 rad appeared (5.7 A^2, and a
// surface with a hole: volume 2.1 % off the grid integration).
inline const std::pair<Vec3d, double> kPhantomSaddleCluster[] = {
    {{0.420321, 3.621475, 3.875581}, 1.2011},   {{0.272887, -1.685262, 0.617253}, 1.4130},
    {{2.231103, 3.136511, -3.394545}, 1.8605},  {{-3.796025, 0.721850, 0.274026}, 1.6650},
    {{2.197734, 3.823295, 0.892796}, 1.9570},   {{-0.536828, 2.334611, -0.347980}, 1.8613},
    {{-0.466513, -0.063872, 1.852076}, 1.8611}, {{-3.431878, -2.202810, 1.437594}, 1.7701},
    {{1.230355, 2.715707, -2.877117}, 1.2122},  {{-1.315534, 2.378067, 2.900251}, 1.5230},
    {{2.913243, -3.475573, 3.001977}, 1.3678},  {{-3.925684, -0.476406, 0.937824}, 1.6358},
    {{-0.668129, 1.837224, -2.895422}, 1.9148}, {{-2.103925, -3.510650, 1.551760}, 1.6908},
};

inline void phantom_saddle_cluster(std::vector<Vec3d>& c, std::vector<double>& r) {
  c.clear();
  r.clear();
  for (const auto& a : kPhantomSaddleCluster) {
    c.push_back(a.first);
    r.push_back(a.second);
  }
}

}  // namespace ocular::test
