// The coarse particle density volume of object-space ambient occlusion (Grottel,
// Krone, Scharnowski, Ertl, PacificVis 2012): each primitive's volume is added to the
// voxel that holds its center, and divided by the voxel volume, so a voxel holds the
// fraction of it that is (approximately) filled. Computed in OpenCL (ao_volume_builder.h),
// sampled by the GLSL AO pass with trilinear filtering.
#pragma once
#include <cstdint>
#include <vector>

#include "common/base/vec3.h"

namespace ocular::rt {

struct AoVolume {
  int nx = 0, ny = 0, nz = 0;   // voxels per axis
  Vec3d origin;                 // world position of the grid's minimum corner
  double voxel_A = 1;           // edge of the cubic voxels
  std::vector<float> density;   // nx*ny*nz fill fractions, x fastest: index = x + nx*(y + ny*z)

  size_t voxel_count() const { return size_t(nx) * size_t(ny) * size_t(nz); }
  // Voxel holding world point p (clamped to the grid): floor((p - origin) / voxel_A) on
  // each axis, so a point exactly on a voxel boundary belongs to the voxel above it. The
  // OpenCL build applies the same rule in float voxel coordinates (they can differ only
  // for a point within float rounding, ~1e-7 voxel, of a boundary).
  void voxel_of(const Vec3d& p, int* ix, int* iy, int* iz) const;
};

struct AoVolumeParams {
  int resolution = 8;    // voxels along the longest axis of the primitives' bounds
};

// The grid layout for a set of primitives: bounds of all primitives (with radii) padded
// by one voxel on every side, cubic voxels of (longest extent / resolution).
// voxel_A = longest extent / resolution (1 A when the extent is 0); n = ceil(extent /
// voxel_A) + 2 per axis (exactly resolution + 2 on the longest); origin = bounds.lo -
// voxel_A. Empty bounds give one voxel (1x1x1 at the world origin, voxel 1 A). density is
// left empty (AoVolumeBuilder fills it). InputError for resolution < 1, non-finite
// bounds, or more than 512^3 voxels (the message names the dimensions).
AoVolume ao_volume_layout(const Bounds3d& primitive_bounds, const AoVolumeParams& params);

}  // namespace ocular::rt
