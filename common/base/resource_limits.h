// Process-wide limits on what one run may spend, checked *before* the memory is taken:
// every large allocation is estimated from the inputs and refused in one line when it
// exceeds the memory limit, and every input file (after decompression) is bounded.
//   memory: default 3/4 of the physical memory (or of the cgroup's limit, if lower);
//           `--max-memory SIZE` changes it.
//   input:  default 1 GiB per file after decompression; `--max-input-size SIZE`.
// SIZE: a number of bytes with an optional K, M, G or T suffix (powers of 1024), e.g. 8G.
#pragma once
#include <cstdint>
#include <string>

namespace ocular {

struct ResourceLimits {
  uint64_t max_memory_bytes = 0;  // 0 until first used: then the default
  uint64_t max_input_bytes = uint64_t(1) << 30;
};

// The physical memory, or the cgroup v2/v1 limit when that is lower (0 if unknown).
uint64_t physical_memory_bytes();

// The limits in force (defaults filled in on first use).
const ResourceLimits& resource_limits();
void set_max_memory_bytes(uint64_t bytes);
void set_max_input_bytes(uint64_t bytes);

// "8G", "512M", "1.5G", "100000" -> bytes; InputError naming `what` otherwise.
uint64_t parse_byte_size(const std::string& text, const std::string& what);

// "1.5 GiB", "12 MiB", "800 B".
std::string format_bytes(double bytes);

// Throws InputError "<what>: would need about X, more than the memory limit Y (...)"
// when `bytes` exceeds the memory limit. `bytes` may be an overestimate; never NaN.
void check_memory(double bytes, const std::string& what);

// The InputError for an input (file) larger than the input limit.
[[noreturn]] void fail_input_too_large(const std::string& what, double bytes_at_least);

}  // namespace ocular
