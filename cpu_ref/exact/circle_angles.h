// Angles about a circle's axis as "diamond" pseudo-angles in [0, 4): monotonic in the true
// angle, exact at the quadrant boundaries (0, 1, 2, 3 = 0, pi/2, pi, 3 pi/2), and cheap;
// the true angle (atan2) is computed only where it is needed (the ends of exposed arcs).
// Shared by the exact union-of-spheres area and the SES Contour-Buildup.
#pragma once
#include "common/base/math.h"
#include <cmath>

namespace ocular::circle_angles {

constexpr double kTwoPi = 2 * kPi;

// An interval of a circle: pseudo-angles start in [0, 4), end <= start + 4, and the
// in-plane coordinates of its start and end points.
struct Interval {
  double start, end;
  double sx, sy, ex, ey;
};

// t = y / (|x| + |y|) in [-1, 1]; the right half is t (+4 below the axis), the left 2 - t.
// One division and selects, no unpredictable branch (the hot loop of the exact areas).
inline double pseudo_angle(double x, double y) {
  const double t = y / (std::fabs(x) + std::fabs(y));
  const double p = x < 0 ? 2 - t : t;
  return p < 0 ? p + 4 : p;
}

// True angle in [0, 2 pi] of the point (x, y) whose pseudo-angle is p (p = 4 is 2 pi),
// consistent with p where rounding puts the two on different sides of 0.
inline double true_angle(double p, double x, double y) {
  if (p >= 4) return kTwoPi;
  if (p <= 0) return 0;
  double t = std::atan2(y, x);
  if (t < 0) t += kTwoPi;
  if (p > 3 && t < 0.5 * kPi) t += kTwoPi;
  if (p < 1 && t > 1.5 * kPi) t -= kTwoPi;
  return t;
}

}  // namespace ocular::circle_angles
