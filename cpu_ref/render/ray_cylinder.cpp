#include "cpu_ref/render/ray_cylinder.h"

#include <cmath>

namespace ocular {
namespace {

// Keeps the nearest candidate in (tmin, tmax).
struct NearestHit {
  double tmin, tmax;
  bool found = false;
  CylinderHit hit{};

  void offer(double t, const Vec3d& normal, int part) {
    if (!(t > tmin && t < tmax)) return;  // also rejects NaN; tmax shrinks to the best so far
    found = true;
    hit = CylinderHit{t, normal, part};
    tmax = t;
  }
};

// Removes the component of v along the unit vector a.
Vec3d perpendicular(const Vec3d& v, const Vec3d& a) { return v - a * dot(v, a); }

// Ray against the flat disk of radius r at `center` in the plane with unit normal a.
// `rel` = o - center. Offers the hit with the given outward normal.
void intersect_cap(const Vec3d& rel, const Vec3d& d, const Vec3d& a, double r, double da,
                   const Vec3d& normal, int part, NearestHit* nearest) {
  if (da == 0.0) return;  // ray in (or parallel to) the cap plane: no transversal hit
  const double t = -dot(rel, a) / da;
  if (!(t > nearest->tmin && t < nearest->tmax)) return;
  const Vec3d radial = perpendicular(rel + d * t, a);
  if (dot(radial, radial) <= r * r) nearest->offer(t, normal, part);
}

}  // namespace

bool intersect_cylinder(const Vec3d& o, const Vec3d& d, const Vec3d& p0, const Vec3d& p1, double r,
                        bool cap0, bool cap1, double tmin, double tmax, CylinderHit* hit) {
  if (!(r > 0.0) || !std::isfinite(r) || !is_finite(o) || !is_finite(d) || !is_finite(p0) ||
      !is_finite(p1)) {
    return false;
  }
  const Vec3d axis = p1 - p0;
  const double len = length(axis);
  if (!(len > 0.0) || !std::isfinite(len)) return false;
  const Vec3d a = axis / len;
  const Vec3d rel0 = o - p0;  // everything below is relative to p0 (or p1 for its cap)
  const double da = dot(d, a);

  NearestHit nearest{tmin, tmax};

  // Side: |perp(rel0 + t d)|^2 = r^2, i.e. A t^2 + 2 B t + C = 0 with the perpendicular
  // parts op, dp of rel0 and d.
  const Vec3d op = perpendicular(rel0, a);
  const Vec3d dp = perpendicular(d, a);
  const double qa = dot(dp, dp);
  if (qa > 0.0) {
    const double qb = dot(op, dp);
    // Geometric discriminant (as for spheres, Ray Tracing Gems ch. 7): B^2 - A C equals
    // A (r^2 - |op - (B/A) dp|^2), the squared distance of the projected line to the axis.
    const Vec3d closest = op - dp * (qb / qa);
    const double disc = qa * (r * r - dot(closest, closest));
    if (disc >= 0.0) {
      const double qc = dot(op, op) - r * r;
      const double q = -qb - std::copysign(std::sqrt(disc), qb);
      double roots[2];
      if (q == 0.0) {
        roots[0] = roots[1] = 0.0;
      } else {
        roots[0] = q / qa;
        roots[1] = qc / q;
      }
      for (double t : roots) {
        if (!(t > nearest.tmin && t < nearest.tmax)) continue;
        const double s = dot(rel0, a) + t * da;  // axial coordinate of the hit
        if (!(s >= 0.0 && s <= len)) continue;
        Vec3d n = op + dp * t;
        n = perpendicular(n, a);
        const double nl = length(n);
        if (!(nl > 0.0)) continue;
        nearest.offer(t, n / nl, 0);
      }
    }
  }

  if (cap0) intersect_cap(rel0, d, a, r, da, -a, 1, &nearest);
  if (cap1) intersect_cap(o - p1, d, a, r, da, a, 2, &nearest);

  if (!nearest.found) return false;
  *hit = nearest.hit;
  return true;
}

Bounds3d cylinder_bounds(const Vec3d& p0, const Vec3d& p1, double r) {
  Bounds3d box;
  box.add(p0);
  box.add(p1);
  const Vec3d axis = p1 - p0;
  const double len = length(axis);
  if (!(r > 0.0) || !(len > 0.0)) return box;
  // sqrt(1 - a_i^2) = sqrt(a_j^2 + a_k^2), computed from the unnormalised axis so that it
  // stays accurate when the axis is nearly aligned with i.
  const Vec3d e{r * std::sqrt(axis.y * axis.y + axis.z * axis.z) / len,
                r * std::sqrt(axis.x * axis.x + axis.z * axis.z) / len,
                r * std::sqrt(axis.x * axis.x + axis.y * axis.y) / len};
  box.lo -= e;
  box.hi += e;
  return box;
}

}  // namespace ocular
