#include "cpu_ref/exact/sphere_union_area.h"
#include "common/base/math.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>

#include "cpu_ref/exact/cap_region.h"
#include "common/base/error.h"
#include "cpu_ref/exact/point_grid.h"

namespace ocular {

namespace {


struct Scratch {
  std::vector<uint32_t> neighbors;
  std::vector<SphereCap> caps;
};

// Exposed area of sphere i on the unit sphere (multiply by r^2): the unit sphere minus
// the caps its neighbors cut (cpu_ref/exact/cap_region.h).
double unit_exposed_area(uint32_t i, const std::vector<Vec3d>& centers, const std::vector<double>& radii,
                         Scratch& sc) {
  const double r = radii[i];
  const Vec3d ci = centers[i];
  sc.caps.clear();
  for (uint32_t j : sc.neighbors) {
    if (j == i) continue;
    Vec3d D = centers[j] - ci;
    double rj = radii[j];
    double d2 = length2(D);
    if (!(d2 < (r + rj) * (r + rj))) continue;  // apart or externally tangent
    if (d2 == 0) {
      if (rj > r || (rj == r && j < i)) return 0;  // inside j, or the higher of two coincident
      continue;
    }
    double d = std::sqrt(d2);
    // r^2 - rj^2 + d^2, grouped so that the large terms cancel exactly (d - rj is exact
    // where a small sphere sits on a big one's surface).
    double num = rj > r ? r * r + (d - rj) * (d + rj) : (r - rj) * (r + rj) + d2;
    double a = num / (2 * r * d);
    if (a <= -1) return 0;  // sphere i inside sphere j
    if (a >= 1) continue;   // sphere j inside sphere i (or internally tangent): no cut
    sc.caps.push_back({D / d, a});
  }
  if (sc.caps.empty()) return 4 * kPi;
  return exposed_area(sc.caps);
}

}  // namespace

SphereUnionArea sphere_union_area(const std::vector<Vec3d>& centers, const std::vector<double>& radii) {
  if (centers.size() != radii.size())
    throw InputError("sphere_union_area: " + std::to_string(centers.size()) + " centers but " +
                     std::to_string(radii.size()) + " radii");
  if (centers.size() > size_t(UINT32_MAX)) throw InputError("sphere_union_area: too many spheres");
  const size_t n = centers.size();
  double r_max = 0;
  for (size_t i = 0; i < n; ++i) {
    if (!is_finite(centers[i]))
      throw InputError("sphere " + std::to_string(i) + ": center is not finite");
    if (!std::isfinite(radii[i]) || !(radii[i] > 0))
      throw InputError("sphere " + std::to_string(i) + ": radius must be finite and > 0 (got " +
                       std::to_string(radii[i]) + ")");
    r_max = std::max(r_max, radii[i]);
  }
  SphereUnionArea out;
  out.per_sphere_A2.assign(n, 0.0);
  if (n == 0) return out;
  PointGrid grid;
  grid.build(centers, 2 * r_max);
  tbb::parallel_for(tbb::blocked_range<size_t>(0, n, 32), [&](const tbb::blocked_range<size_t>& range) {
    Scratch sc;
    for (size_t i = range.begin(); i != range.end(); ++i) {
      grid.query(centers[i], radii[i] + r_max, sc.neighbors);  // every sphere that can cut i
      double unit = unit_exposed_area(uint32_t(i), centers, radii, sc);
      out.per_sphere_A2[i] = unit * radii[i] * radii[i];
    }
  });
  double total = 0;
  for (double a : out.per_sphere_A2) total += a;
  out.total_A2 = total;
  return out;
}

}  // namespace ocular
