// Exclusive prefix sum of uints, work-efficient (O(n) additions), in two kernels applied
// recursively (gpu/compute/exclusive_scan.h):
//   scan_chunks: work-item g scans the chunk of elements g*chunk up to (g+1)*chunk - 1 sequentially in place
//                and writes the chunk's total to sums[g];
//   (the sums are scanned the same way, recursively, until one chunk remains)
//   add_offsets: every element adds the scanned sum of its chunk.
// Sequential chunks suit CPU devices (PoCL: one cache-friendly pass per core); on GPUs
// the reads are strided by the chunk, which costs bandwidth but keeps the code simple.
#include "ocl_common.h"

kernel void scan_chunks(global uint* data, uint n, uint chunk, uint chunks, global uint* sums) {
  OCULAR_GUARD(chunks);
  const uint g = (uint)get_global_id(0);
  const uint begin = g * chunk;
  const uint end = min(n, begin + chunk);
  uint s = 0u;
  for (uint i = begin; i < end; ++i) {
    const uint v = data[i];
    data[i] = s;
    s += v;
  }
  sums[g] = s;
}

kernel void add_offsets(global uint* data, uint n, uint chunk, global const uint* sums) {
  OCULAR_GUARD(n);
  const uint i = (uint)get_global_id(0);
  data[i] += sums[i / chunk];
}
