// Ray-triangle intersection in double precision (Moeller-Trumbore, both faces): the
// reference's exact re-hit of a triangle that Embree's float traversal reported.
#pragma once
#include "common/base/vec3.h"

namespace ocular {

struct TriangleHit {
  double t = 0;
  double u = 0, v = 0;  // barycentrics of b and c (a has 1 - u - v)
};

// The hit of origin + t dir with triangle (a, b, c) for t in (tmin, tmax); false when
// there is none, or the ray is parallel to the triangle's plane (|det| below 1e-300 of
// the scale).
bool intersect_triangle(const Vec3d& origin, const Vec3d& dir, const Vec3d& a, const Vec3d& b, const Vec3d& c,
                        double tmin, double tmax, TriangleHit* hit);

}  // namespace ocular
