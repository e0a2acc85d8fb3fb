#include "cpu_ref/render/ray_sphere.h"

#include <cmath>

namespace ocular {

bool intersect_sphere(const Vec3d& o, const Vec3d& d, const Vec3d& c, double r, double tmin,
                      double tmax, double* t_hit) {
  if (!(r > 0.0) || !std::isfinite(r)) return false;
  const Vec3d f = o - c;
  const double b = dot(f, d);  // half of the usual b; a = |d|^2 = 1
  const Vec3d perp = f - d * b;  // f minus its projection on the ray: closest approach
  const double disc = r * r - dot(perp, perp);
  if (!(disc >= 0.0)) return false;  // also rejects NaN
  const double cc = dot(f, f) - r * r;
  const double q = -b - std::copysign(std::sqrt(disc), b);
  double t0, t1;
  if (q == 0.0) {
    // b == 0 and disc == 0: the ray origin is the tangent point, both roots are 0.
    t0 = t1 = 0.0;
  } else {
    t0 = cc / q;
    t1 = q;
    if (t0 > t1) {
      const double tmp = t0;
      t0 = t1;
      t1 = tmp;
    }
  }
  if (t0 > tmin && t0 < tmax) {
    *t_hit = t0;
    return true;
  }
  if (t1 > tmin && t1 < tmax) {
    *t_hit = t1;
    return true;
  }
  return false;
}

}  // namespace ocular
