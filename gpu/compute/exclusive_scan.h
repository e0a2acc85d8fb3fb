// Exclusive prefix sum of 32-bit unsigned counts in an OpenCL buffer, in place
// (gpu/compute/kernels/exclusive_scan.cl: chunked two-kernel scan, recursive over the chunk
// sums). Used by the marching cubes for cube compaction and vertex offsets.
// Keeps its level buffers between calls; not thread-safe.
#pragma once
#include <CL/opencl.hpp>

#include <cstdint>
#include <vector>

#include "gpu/compute/cl_context.h"

namespace ocular::rt {

class ExclusiveScan {
 public:
  explicit ExclusiveScan(const ClContext& cl);  // builds the kernels (cached per context)

  // data[0..n) := exclusive prefix sums; returns the total, read back (blocking). The
  // total must fit in 32 bits (the caller bounds it); n < 2^32. DeviceError on failure.
  uint32_t run(const cl::Buffer& data, size_t n);

  static constexpr uint32_t kChunk = 256;

 private:
  const ClContext& cl_;
  cl::Kernel scan_, add_;
  std::vector<cl::Buffer> levels_;
  std::vector<size_t> level_caps_;
};

}  // namespace ocular::rt
