#include "gpu/compute/ao_volume_builder.h"
#include "common/base/timer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>

#include "common/base/error.h"
#include "gpu/compute/cl_program.h"
#include "gpu/layout/ao_volume_shared.h"

namespace ocular::rt {

// The layouts crossing to OpenCL: float4 per sphere, two per cylinder, int4 dims.
static_assert(sizeof(cl_float4) == 16, "float4 must be 16 bytes");
static_assert(sizeof(cl_int4) == 16, "int4 must be 16 bytes");
static_assert(sizeof(cl_uint) == 4 && sizeof(cl_float) == 4, "32-bit grid cells");
static_assert(OCULAR_AO_FIXED_SHIFT == 16, "the fixed-point scale is documented as 2^-16");

namespace {

constexpr size_t kMaxPrimitives = size_t(1) << 31;  // counts are passed as uint

cl_float4 f4(double x, double y, double z, double w) {
  cl_float4 v;
  v.s[0] = float(x);
  v.s[1] = float(y);
  v.s[2] = float(z);
  v.s[3] = float(w);
  return v;
}

double span_s(const cl::Event& first, const cl::Event& last) {
  cl_ulong a = first.getProfilingInfo<CL_PROFILING_COMMAND_START>();
  cl_ulong b = last.getProfilingInfo<CL_PROFILING_COMMAND_END>();
  return b > a ? double(b - a) * 1e-9 : 0.0;
}

}  // namespace

AoVolumeBuilder::AoVolumeBuilder(const ClContext& cl) : cl_(cl) {
  cl::Program program = build_program(cl_, "ao_volume.cl");
  splat_spheres_ = make_kernel(program, "ao_splat_spheres");
  splat_cylinders_ = make_kernel(program, "ao_splat_cylinders");
  resolve_ = make_kernel(program, "ao_resolve");
  // 256 amortises PoCL's per-work-group cost on CPUs and suits GPUs; less where the
  // device or the kernel allows less.
  size_t limit = cl_.max_work_group_size();
  for (const cl::Kernel* k : {&splat_spheres_, &splat_cylinders_, &resolve_})
    limit = std::min(limit, k->getWorkGroupInfo<CL_KERNEL_WORK_GROUP_SIZE>(cl_.device()));
  group_ = std::max<size_t>(1, std::min<size_t>(256, limit));
}

void AoVolumeBuilder::ensure_buffer(cl::Buffer& b, size_t& capacity, size_t bytes, bool zero) {
  if (bytes <= capacity) return;
  // Grow by at least half, so that slowly growing inputs do not reallocate every frame;
  // whole 64-byte blocks (a multiple of every fill pattern and vector size).
  size_t cap = (std::max(bytes, capacity + capacity / 2) + 63) / 64 * 64;
  b = cl::Buffer(cl_.context(), CL_MEM_READ_WRITE, cap);
  capacity = cap;
  ++buffer_allocations_;
  if (zero) grid_dirty_ = true;
}

AoVolume AoVolumeBuilder::build(const SceneGeometry& geometry, const AoVolumeParams& params, AoVolumeTimings* t) {
  AoVolume v;
  build(geometry, params, &v, t);
  return v;
}

void AoVolumeBuilder::build(const SceneGeometry& geometry, const AoVolumeParams& params, AoVolume* out,
                            AoVolumeTimings* t) {
  AoVolumeTimings timings;
  const auto t_pack = Clock::now();
  AoVolume layout = ao_volume_layout(geometry.bounds(), params);  // InputError for bad params
  out->nx = layout.nx;
  out->ny = layout.ny;
  out->nz = layout.nz;
  out->origin = layout.origin;
  out->voxel_A = layout.voxel_A;

  // Voxel-space float4s, relative to the origin, computed in double: the float math on
  // the device never sees large coordinates.
  const Vec3d o = layout.origin;
  const double inv = 1.0 / layout.voxel_A;
  spheres_host_.resize(geometry.spheres.size());
  for (size_t i = 0; i < geometry.spheres.size(); ++i) {
    const SpherePrim& s = geometry.spheres[i];
    spheres_host_[i] = f4((s.center.x - o.x) * inv, (s.center.y - o.y) * inv, (s.center.z - o.z) * inv, s.radius * inv);
  }
  cylinders_host_.resize(2 * geometry.cylinders.size());
  for (size_t i = 0; i < geometry.cylinders.size(); ++i) {
    const CylinderPrim& c = geometry.cylinders[i];
    cylinders_host_[2 * i] = f4((c.p0.x - o.x) * inv, (c.p0.y - o.y) * inv, (c.p0.z - o.z) * inv, c.radius * inv);
    cylinders_host_[2 * i + 1] = f4((c.p1.x - o.x) * inv, (c.p1.y - o.y) * inv, (c.p1.z - o.z) * inv, 0.0);
  }
  const double pack_s = seconds_since(t_pack);

  if (geometry.spheres.size() > kMaxPrimitives || geometry.cylinders.size() > kMaxPrimitives)
    throw InputError("AO volume: more than 2^31 spheres or cylinders");
  const size_t voxels = layout.voxel_count();
  const size_t mask_words = (voxels + 31) / 32;
  const cl_uint ns = cl_uint(geometry.spheres.size()), nc = cl_uint(geometry.cylinders.size());
  const cl_uint nv = cl_uint(voxels);
  cl_int4 dims;
  dims.s[0] = layout.nx;
  dims.s[1] = layout.ny;
  dims.s[2] = layout.nz;
  dims.s[3] = 0;
  out->density.resize(voxels);

  const char* step = "allocating buffers";
  try {
    cl::CommandQueue& q = cl_.queue();
    const bool prof = cl_.profiling();
    ensure_buffer(grid_, grid_cap_, voxels * sizeof(cl_uint), true);
    ensure_buffer(saturated_, saturated_cap_, mask_words * sizeof(cl_uint), false);
    ensure_buffer(density_, density_cap_, voxels * sizeof(cl_float), false);
    if (ns) ensure_buffer(spheres_, spheres_cap_, ns * sizeof(cl_float4), false);
    if (nc) ensure_buffer(cylinders_, cylinders_cap_, 2 * size_t(nc) * sizeof(cl_float4), false);

    // Upload (the staging vectors outlive the commands: they are members).
    step = "uploading primitives";
    auto t0 = Clock::now();
    std::vector<cl::Event> writes;
    if (ns) {
      writes.emplace_back();
      q.enqueueWriteBuffer(spheres_, CL_FALSE, 0, ns * sizeof(cl_float4), spheres_host_.data(), nullptr,
                           &writes.back());
    }
    if (nc) {
      writes.emplace_back();
      q.enqueueWriteBuffer(cylinders_, CL_FALSE, 0, 2 * size_t(nc) * sizeof(cl_float4), cylinders_host_.data(),
                           nullptr, &writes.back());
    }
    if (!prof) {
      q.finish();
      timings.upload_s = seconds_since(t0);
    }

    // Kernels: clear, splat, resolve (the resolve also re-zeroes the grid).
    step = "running the AO volume kernels";
    t0 = Clock::now();
    // A completed build leaves the whole grid zero (the resolve resets it); only a new
    // buffer or an interrupted build needs a clear.
    const bool needs_clear = grid_dirty_;
    grid_dirty_ = true;  // from here until the resolve has completed
    cl::Event first, last;
    const cl_uint zero = 0;
    q.enqueueFillBuffer(saturated_, zero, 0, mask_words * sizeof(cl_uint), nullptr, &first);
    if (needs_clear) q.enqueueFillBuffer(grid_, zero, 0, grid_cap_);
    if (ns) {
      set_args(splat_spheres_, spheres_, ns, dims, grid_, saturated_);
      q.enqueueNDRangeKernel(splat_spheres_, cl::NullRange, cl::NDRange(round_up(ns)), cl::NDRange(group_));
    }
    if (nc) {
      set_args(splat_cylinders_, cylinders_, nc, dims, grid_, saturated_);
      q.enqueueNDRangeKernel(splat_cylinders_, cl::NullRange, cl::NDRange(round_up(nc)), cl::NDRange(group_));
    }
    set_args(resolve_, grid_, saturated_, nv, density_);
    q.enqueueNDRangeKernel(resolve_, cl::NullRange, cl::NDRange(round_up((voxels + 3) / 4)), cl::NDRange(group_),
                           nullptr, &last);
    if (!prof) {
      q.finish();
      timings.kernel_s = seconds_since(t0);
    }

    step = "reading the AO volume back";
    t0 = Clock::now();
    cl::Event read;
    q.enqueueReadBuffer(density_, CL_TRUE, 0, voxels * sizeof(cl_float), out->density.data(), nullptr, &read);
    grid_dirty_ = false;
    if (!prof) {
      timings.readback_s = seconds_since(t0);
    } else {
      step = "reading profiling information";
      for (const auto& e : writes) timings.upload_s += span_s(e, e);
      timings.kernel_s = span_s(first, last);
      timings.readback_s = span_s(read, read);
    }
  } catch (const cl::Error& e) {
    // Commands already queued may still read the staging vectors: let them finish
    // before those can be resized by a later build.
    try {
      cl_.queue().finish();
    } catch (const cl::Error&) {
    }
    throw DeviceError(std::string("OpenCL: AO volume build failed while ") + step + " (" +
                      std::to_string(voxels) + " voxels, " + std::to_string(ns) + " spheres, " +
                      std::to_string(nc) + " cylinders): " + cl_error_name(e.err()));
  }
  timings.upload_s += pack_s;
  if (t) *t = timings;
}

}  // namespace ocular::rt
