// Exact ray-cylinder intersection in double precision for the stick representations.
#pragma once
#include "common/base/vec3.h"

namespace ocular {

struct CylinderHit {
  double t;       // ray parameter of the hit
  Vec3d normal;   // unit outward surface normal (not flipped towards the ray)
  int part;       // 0 side, 1 cap at p0, 2 cap at p1
};

// Ray o + t d (d unit length) against the finite cylinder of radius r between p0 and p1.
// An end with cap == true is closed by a flat disk (outward normal -axis at p0, +axis at
// p1); an open end is open, so a ray may enter through it and hit the inside of the wall
// (whose outward normal then points away from the ray). Returns the nearest hit with t in
// the open interval (tmin, tmax). Side hits are accepted for axial coordinates in [0, L]
// and cap hits for radial distances <= r (both closed). The work is done relative to p0
// (p1 for its cap) for precision. Degenerate cylinders (p0 == p1, r <= 0, non-finite
// input) and rays exactly parallel to the axis never hit the side; nothing returns NaN.
bool intersect_cylinder(const Vec3d& o, const Vec3d& d, const Vec3d& p0, const Vec3d& p1, double r,
                        bool cap0, bool cap1, double tmin, double tmax, CylinderHit* hit);

// Tight axis-aligned box of the cylinder (caps included, open or not): per axis i the end
// disks extend r * sqrt(1 - a_i^2) around the end points, a = unit axis. A degenerate
// cylinder (p0 == p1 or r <= 0) has no surface; its box is that of the two end points.
Bounds3d cylinder_bounds(const Vec3d& p0, const Vec3d& p1, double r);

}  // namespace ocular
