#include "cpu_ref/render/ray_triangle.h"

#include <cmath>

namespace ocular {

bool intersect_triangle(const Vec3d& o, const Vec3d& d, const Vec3d& a, const Vec3d& b, const Vec3d& c, double tmin,
                        double tmax, TriangleHit* hit) {
  const Vec3d e1 = b - a, e2 = c - a;
  const Vec3d p = cross(d, e2);
  const double det = dot(e1, p);
  const double scale = length(e1) * length(e2);
  if (!(std::fabs(det) > 1e-300 * (1 + scale)) || det == 0) return false;
  const double inv = 1.0 / det;
  const Vec3d s = o - a;
  const double u = dot(s, p) * inv;
  if (u < 0 || u > 1) return false;
  const Vec3d q = cross(s, e1);
  const double v = dot(d, q) * inv;
  if (v < 0 || u + v > 1) return false;
  const double t = dot(e2, q) * inv;
  if (!(t > tmin && t < tmax)) return false;
  hit->t = t;
  hit->u = u;
  hit->v = v;
  return true;
}

}  // namespace ocular
