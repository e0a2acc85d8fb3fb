#include "gpu/compute/exclusive_scan.h"
#include "common/base/math.h"

#include "common/base/error.h"
#include "gpu/compute/cl_program.h"

namespace ocular::rt {

ExclusiveScan::ExclusiveScan(const ClContext& cl) : cl_(cl) {
  cl::Program p = build_program(cl_, "exclusive_scan.cl");
  scan_ = make_kernel(p, "scan_chunks");
  add_ = make_kernel(p, "add_offsets");
}

uint32_t ExclusiveScan::run(const cl::Buffer& data, size_t n) {
  if (n == 0) return 0;
  if (n >= (size_t(1) << 32)) throw DeviceError("exclusive scan: 2^32 or more elements");
  try {
    cl::CommandQueue& q = cl_.queue();
    // Level sizes: n, ceil(n / chunk), ... down to 1.
    std::vector<size_t> sizes{n};
    while (sizes.back() > 1) sizes.push_back((sizes.back() + kChunk - 1) / kChunk);
    const size_t nlevels = sizes.size() - 1;  // sum buffers needed
    if (levels_.size() < nlevels) {
      levels_.resize(nlevels);
      level_caps_.resize(nlevels, 0);
    }
    for (size_t l = 0; l < nlevels; ++l) {
      const size_t bytes = sizes[l + 1] * sizeof(cl_uint);
      if (bytes > level_caps_[l]) {
        levels_[l] = cl::Buffer(cl_.context(), CL_MEM_READ_WRITE, bytes);
        level_caps_[l] = bytes;
      }
    }
    // Down: scan every level's chunks, writing chunk totals to the next level.
    for (size_t l = 0; l < nlevels; ++l) {
      const cl::Buffer& in = l == 0 ? data : levels_[l - 1];
      const cl_uint chunks = cl_uint(sizes[l + 1]);
      set_args(scan_, in, cl_uint(sizes[l]), kChunk, chunks, levels_[l]);
      q.enqueueNDRangeKernel(scan_, cl::NullRange, cl::NDRange(round_up(chunks, 64)), cl::NDRange(64));
    }
    // The top level holds one value: the total. Scanning it would give 0; read it first.
    cl_uint total = 0;
    if (nlevels == 0) {
      // n == 1: data[0] is its own total; the exclusive scan of one element is 0.
      q.enqueueReadBuffer(data, CL_TRUE, 0, sizeof(cl_uint), &total);
      const cl_uint zero = 0;
      q.enqueueFillBuffer(data, zero, 0, sizeof(cl_uint));
      q.finish();
      return total;
    }
    q.enqueueReadBuffer(levels_[nlevels - 1], CL_TRUE, 0, sizeof(cl_uint), &total);
    // Up: level l (data for l = 0, levels_[l - 1] above) adds the scanned totals of its
    // chunks, levels_[l]. Level nlevels - 1 is a single chunk, final after its own scan;
    // so l runs from nlevels - 2 down to 0, each using the level above, already final.
    for (size_t l = nlevels - 1; l-- > 0;) {
      const cl::Buffer& target = l == 0 ? data : levels_[l - 1];
      set_args(add_, target, cl_uint(sizes[l]), kChunk, levels_[l]);
      q.enqueueNDRangeKernel(add_, cl::NullRange, cl::NDRange(round_up(sizes[l], 64)), cl::NDRange(64));
    }
    q.finish();
    return total;
  } catch (const cl::Error& e) {
    throw DeviceError("OpenCL: exclusive scan of " + std::to_string(n) + " counts failed: " + cl_error_name(e.err()));
  }
}

}  // namespace ocular::rt
