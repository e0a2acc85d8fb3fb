// Exact ray-sphere intersection in double precision for the reference backend.
#pragma once
#include "common/base/vec3.h"

namespace ocular {

// Ray o + t d (d unit length) against the sphere |p - c| = r. Returns the nearest root in
// the open interval (tmin, tmax) -- the far root when the near one lies outside it (for
// example a ray that starts inside the sphere) -- in *t_hit. A tangent ray (discriminant
// exactly 0) hits at its single root. r <= 0 or non-finite input: no hit.
//
// Geometric form of Haines, Guenther and Akenine-Moeller, "Precision Improvements for
// Ray/Sphere Intersection" (Ray Tracing Gems, ch. 7): the discriminant is computed as
// r^2 - |f - (f.d) d|^2 with f = o - c (no catastrophic cancellation for small or distant
// spheres), and the roots from the stable form q = -b - sign(b) sqrt(disc), t = {c/q, q}.
bool intersect_sphere(const Vec3d& o, const Vec3d& d, const Vec3d& c, double r, double tmin,
                      double tmax, double* t_hit);

}  // namespace ocular
