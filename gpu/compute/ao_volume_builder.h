// Builds the AO density volume (gpu/layout/ao_volume.h) with OpenCL: each sphere adds
// 4/3 pi r^3 at its center, each cylinder pi r^2 |p1 - p0| at its midpoint, to the voxel
// holding that point (floor rule, ao_volume.h); a voxel's value is the sum divided by
// the voxel volume. Deterministic: two builds of the same input are bit-identical
// (fixed-point integer accumulation; the scheme and its limits are described in
// gpu/compute/kernels/ao_volume.cl and gpu/layout/ao_volume_shared.h).
//
// The builder keeps its device buffers and kernels between builds: a rebuild with no
// more primitives and voxels than an earlier one allocates nothing on the device and
// compiles nothing (the per-frame steady state). Not thread-safe: one builder per thread.
#pragma once
#include <CL/opencl.hpp>

#include <vector>

#include "common/scene/geometry.h"
#include "gpu/layout/ao_volume.h"
#include "gpu/compute/cl_context.h"

namespace ocular::rt {

// Seconds spent in each phase of one build: from the queue's event profiling where the
// device supports it (plus host-side packing in upload_s), else host timers with
// clFinish after each phase.
struct AoVolumeTimings {
  double upload_s = 0;     // packing primitives to voxel-space float4 + host->device copy
  double kernel_s = 0;     // clear, splat and resolve kernels (first start to last end)
  double readback_s = 0;   // density device->host
};

class AoVolumeBuilder {
 public:
  // Builds the kernels (once per context: gpu/compute/cl_program.h). `cl` must outlive the builder.
  explicit AoVolumeBuilder(const ClContext& cl);

  // The volume of `geometry` on the layout ao_volume_layout(geometry.bounds(), params),
  // its density read back to the host. InputError for bad params (ao_volume_layout),
  // DeviceError for OpenCL failures.
  AoVolume build(const SceneGeometry& geometry, const AoVolumeParams& params, AoVolumeTimings* t = nullptr);
  // The same into `out`, reusing out->density's storage (no host allocation per frame).
  // (build(g, p, nullptr) is ambiguous between the two: leave the pointer out instead.)
  void build(const SceneGeometry& geometry, const AoVolumeParams& params, AoVolume* out,
             AoVolumeTimings* t = nullptr);

  // Device buffers (re)allocated since construction: constant in the steady state.
  int buffer_allocations() const { return buffer_allocations_; }
  const ClContext& context() const { return cl_; }

 private:
  void ensure_buffer(cl::Buffer& b, size_t& capacity, size_t bytes, bool zero);
  size_t round_up(size_t n) const { return (n + group_ - 1) / group_ * group_; }

  const ClContext& cl_;
  cl::Kernel splat_spheres_, splat_cylinders_, resolve_;
  size_t group_ = 64;   // work-group size of every launch

  cl::Buffer spheres_, cylinders_, grid_, saturated_, density_;
  size_t spheres_cap_ = 0, cylinders_cap_ = 0, grid_cap_ = 0, saturated_cap_ = 0, density_cap_ = 0;  // bytes
  bool grid_dirty_ = false;   // an interrupted build may leave the grid non-zero
  int buffer_allocations_ = 0;

  std::vector<cl_float4> spheres_host_, cylinders_host_;  // staging, kept for reuse
};

}  // namespace ocular::rt
