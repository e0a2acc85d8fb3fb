#include "gpu/layout/ao_volume.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "common/base/error.h"

namespace ocular::rt {

namespace {

constexpr double kMaxVoxels = 512.0 * 512.0 * 512.0;

int clamp_index(double g, int n) {
  if (!(g >= 0)) return 0;  // also NaN
  if (g >= double(n - 1)) return n - 1;
  return int(g);
}

// ceil(q) that does not round 3.0000000000004 (an exact 3 after a division) up to 4.
double ceil_tolerant(double q) { return std::ceil(q - 1e-9 * std::max(1.0, q)); }

}  // namespace

void AoVolume::voxel_of(const Vec3d& p, int* ix, int* iy, int* iz) const {
  const Vec3d g = (p - origin) / voxel_A;
  // floor: a point exactly on a voxel boundary belongs to the voxel above it.
  *ix = clamp_index(std::floor(g.x), nx);
  *iy = clamp_index(std::floor(g.y), ny);
  *iz = clamp_index(std::floor(g.z), nz);
}

AoVolume ao_volume_layout(const Bounds3d& b, const AoVolumeParams& params) {
  if (params.resolution < 1)
    throw InputError("AO volume resolution must be at least 1 (got " + std::to_string(params.resolution) + ")");
  AoVolume v;
  if (b.empty()) {  // no primitives: one empty voxel, so that a texture still exists
    v.nx = v.ny = v.nz = 1;
    v.voxel_A = 1;
    v.origin = Vec3d{0, 0, 0};
    return v;
  }
  if (!is_finite(b.lo) || !is_finite(b.hi)) throw InputError("AO volume: primitive bounds are not finite");
  const Vec3d e = b.extent();
  const double longest = std::max(e.x, std::max(e.y, e.z));
  // Degenerate bounds (points of radius 0): any voxel size works; take 1 A.
  v.voxel_A = longest > 0 ? longest / params.resolution : 1.0;
  double n[3];
  for (int a = 0; a < 3; ++a) n[a] = ceil_tolerant(e[a] / v.voxel_A) + 2;
  if (longest > 0) {  // the longest axis has exactly `resolution` voxels (+ padding)
    for (int a = 0; a < 3; ++a)
      if (e[a] == longest) n[a] = params.resolution + 2.0;
  }
  const double total = n[0] * n[1] * n[2];
  if (total > kMaxVoxels) {
    auto s = [](double x) { return std::to_string(static_cast<long long>(x)); };
    throw InputError("AO volume of " + s(n[0]) + "x" + s(n[1]) + "x" + s(n[2]) + " = " + s(total) +
                     " voxels exceeds the limit of 512^3 = 134217728 (lower the volume resolution, now " +
                     std::to_string(params.resolution) + ")");
  }
  v.nx = int(n[0]);
  v.ny = int(n[1]);
  v.nz = int(n[2]);
  v.origin = b.lo - Vec3d{v.voxel_A, v.voxel_A, v.voxel_A};
  return v;
}

}  // namespace ocular::rt
