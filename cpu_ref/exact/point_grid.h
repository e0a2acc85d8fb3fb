// A uniform grid over points (sorted cell keys, positions stored contiguously) for
// neighbor queries: the union-of-spheres area (cpu_ref/exact/sphere_union_area.cpp) and the SES
// Contour-Buildup (cpu_ref/exact/ses_contour_buildup.cpp). Deterministic: queries return indices
// in increasing order.
#pragma once
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

#include "common/base/vec3.h"

namespace ocular {

struct PointGrid {
  Vec3d lo;
  double cell = 1;
  int64_t dim[3] = {1, 1, 1};
  std::vector<uint64_t> keys;
  std::vector<uint32_t> ids;
  std::vector<Vec3d> pos;  // pos[k] = point ids[k]: contiguous for the distance test

  int64_t coord(double v, int axis) const {
    double c = std::floor((v - lo[axis]) / cell);
    return int64_t(std::clamp(c, 0.0, double(dim[axis] - 1)));
  }
  uint64_t key(int64_t x, int64_t y, int64_t z) const {
    return (uint64_t(z) * uint64_t(dim[1]) + uint64_t(y)) * uint64_t(dim[0]) + uint64_t(x);
  }
  void build(const std::vector<Vec3d>& p, double cell_size) {
    Bounds3d b;
    for (const Vec3d& c : p) b.add(c);
    if (p.empty()) return;
    lo = b.lo;
    Vec3d ext = b.extent();
    double ext_max = std::max({ext.x, ext.y, ext.z});
    cell = std::max({cell_size, ext_max / double(1 << 20), 1e-300});
    for (int a = 0; a < 3; ++a) dim[a] = std::max<int64_t>(1, int64_t(std::floor(ext[a] / cell)) + 1);
    std::vector<std::pair<uint64_t, uint32_t>> e(p.size());
    for (size_t i = 0; i < p.size(); ++i)
      e[i] = {key(coord(p[i].x, 0), coord(p[i].y, 1), coord(p[i].z, 2)), uint32_t(i)};
    std::sort(e.begin(), e.end());
    keys.resize(e.size());
    ids.resize(e.size());
    pos.resize(e.size());
    for (size_t i = 0; i < e.size(); ++i) { keys[i] = e[i].first; ids[i] = e[i].second; pos[i] = p[e[i].second]; }
  }
  // The points within `radius` of c (and a few more within rounding), sorted by index.
  void query(const Vec3d& c, double radius, std::vector<uint32_t>& out) const {
    out.clear();
    if (keys.empty()) return;
    int64_t r = std::max<int64_t>(1, int64_t(std::ceil(radius / cell)));
    const double r2 = radius * radius * (1 + 1e-12);  // a superset of the callers' exact tests
    int64_t cc[3] = {coord(c.x, 0), coord(c.y, 1), coord(c.z, 2)};
    int64_t lo_[3], hi_[3];
    for (int a = 0; a < 3; ++a) { lo_[a] = std::max<int64_t>(0, cc[a] - r); hi_[a] = std::min(dim[a] - 1, cc[a] + r); }
    for (int64_t z = lo_[2]; z <= hi_[2]; ++z)
      for (int64_t y = lo_[1]; y <= hi_[1]; ++y) {
        auto b = std::lower_bound(keys.begin(), keys.end(), key(lo_[0], y, z));
        auto e = std::upper_bound(b, keys.end(), key(hi_[0], y, z));
        for (size_t k = size_t(b - keys.begin()), end = size_t(e - keys.begin()); k < end; ++k)
          if (length2(pos[k] - c) < r2) out.push_back(ids[k]);
      }
    std::sort(out.begin(), out.end());
  }
};

}  // namespace ocular
