// The unit sphere minus a union of open spherical caps, exactly: the exposed area (by
// Stokes with one global 1-form on the boundary arcs, pole chosen off every circle), its
// moment, and the exposed arcs of every cap's circle. The core of the exact van der Waals /
// SAS areas (cpu_ref/exact/sphere_union_area.h: the caps of a sphere's neighbors) and of the SES
// Contour-Buildup (cpu_ref/exact/ses_contour_buildup.h: the caps on each SAS sphere). Double
// precision, deterministic.
#pragma once
#include <utility>
#include <vector>

#include "common/base/vec3.h"

namespace ocular {

// Open cap {x : x.n > a} of the unit sphere, -1 < a < 1 (|n| = 1).
struct SphereCap {
  Vec3d n;
  double a = 0;
};

// The unit sphere minus the union of open caps: its area, its moment integral of x dA
// (the vector area, = 1/2 of the boundary integral of x cross dx) and, for each cap, the
// exposed arcs of its circle as angle intervals [t1, t2] (t1 < t2 <= t1 + 2 pi, t2 may
// exceed 2 pi) in the circle's frame x(t) = a n + sqrt(1 - a^2) (e1 cos t + e2 sin t),
// e1 = cap_frame_e1(n), e2 = n x e1. Deterministic; circles that coincide (same n and a
// to 1e-12) bound once (the lower position in the list).
struct CapRegion {
  double area = 0;
  Vec3d moment;
  std::vector<std::vector<std::pair<double, double>>> arcs;  // per cap
};
CapRegion exposed_region(const std::vector<SphereCap>& caps);
// The area alone (the same number as exposed_region(caps).area, without the arcs and the
// moment): the exact van der Waals / SAS areas.
double exposed_area(const std::vector<SphereCap>& caps);
Vec3d cap_frame_e1(const Vec3d& n);

}  // namespace ocular
