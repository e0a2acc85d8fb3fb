#include "common/sphere_union_area.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>

#include "common/cap_region.h"
#include "common/error.h"

namespace ocular {

namespace {

constexpr double kPi = 3.14159265358979323846;

struct Scratch {
  std::vector<uint32_t> neighbors;
  std::vector<SphereCap> caps;
};

// Exposed area of sphere i on the unit sphere (multiply by r^2): the unit sphere minus
// the caps its neighbors cut (common/cap_region.h).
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
  return exposed_region(sc.caps).area;
}

// Uniform grid over the centers: atoms sorted by cell key.
struct Grid {
  Vec3d lo;
  double cell = 1;
  int64_t dim[3] = {1, 1, 1};
  std::vector<uint64_t> keys;     // sorted cell keys
  std::vector<uint32_t> atoms;    // atom of each sorted entry

  int64_t coord(double v, int axis) const {
    int64_t c = int64_t(std::floor((v - lo[axis]) / cell));
    return std::clamp<int64_t>(c, 0, dim[axis] - 1);
  }
  uint64_t key(int64_t x, int64_t y, int64_t z) const {
    return (uint64_t(z) * uint64_t(dim[1]) + uint64_t(y)) * uint64_t(dim[0]) + uint64_t(x);
  }
};

Grid build_grid(const std::vector<Vec3d>& centers, double r_max) {
  Grid g;
  Bounds3d b;
  for (const Vec3d& c : centers) b.add(c);
  g.lo = b.lo;
  Vec3d ext = b.extent();
  double ext_max = std::max({ext.x, ext.y, ext.z});
  // Cell >= 2 r_max: every overlapping pair is in the same or adjacent cells. At most 2^20
  // cells per axis (bigger cells are still correct, only slower).
  g.cell = std::max({2 * r_max, ext_max / double(1 << 20), 1e-300});
  for (int a = 0; a < 3; ++a) g.dim[a] = std::max<int64_t>(1, int64_t(std::floor(ext[a] / g.cell)) + 1);
  const size_t n = centers.size();
  std::vector<std::pair<uint64_t, uint32_t>> e(n);
  for (size_t i = 0; i < n; ++i) {
    const Vec3d& c = centers[i];
    e[i] = {g.key(g.coord(c.x, 0), g.coord(c.y, 1), g.coord(c.z, 2)), uint32_t(i)};
  }
  std::sort(e.begin(), e.end());
  g.keys.resize(n);
  g.atoms.resize(n);
  for (size_t i = 0; i < n; ++i) {
    g.keys[i] = e[i].first;
    g.atoms[i] = e[i].second;
  }
  return g;
}

void find_neighbors(const Grid& g, const Vec3d& c, std::vector<uint32_t>& out) {
  out.clear();
  int64_t cx = g.coord(c.x, 0), cy = g.coord(c.y, 1), cz = g.coord(c.z, 2);
  for (int64_t z = std::max<int64_t>(0, cz - 1); z <= std::min(g.dim[2] - 1, cz + 1); ++z)
    for (int64_t y = std::max<int64_t>(0, cy - 1); y <= std::min(g.dim[1] - 1, cy + 1); ++y) {
      // Cells x-1..x+1 of one row are consecutive keys.
      int64_t x0 = std::max<int64_t>(0, cx - 1), x1 = std::min(g.dim[0] - 1, cx + 1);
      auto lo = std::lower_bound(g.keys.begin(), g.keys.end(), g.key(x0, y, z));
      auto hi = std::upper_bound(lo, g.keys.end(), g.key(x1, y, z));
      for (auto it = lo; it != hi; ++it) out.push_back(g.atoms[size_t(it - g.keys.begin())]);
    }
  std::sort(out.begin(), out.end());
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
  const Grid grid = build_grid(centers, r_max);
  tbb::parallel_for(tbb::blocked_range<size_t>(0, n, 32), [&](const tbb::blocked_range<size_t>& range) {
    Scratch sc;
    for (size_t i = range.begin(); i != range.end(); ++i) {
      find_neighbors(grid, centers[i], sc.neighbors);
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
