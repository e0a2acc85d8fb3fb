#include "common/base/resource_limits.h"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <mutex>

#include "common/base/error.h"
#include "common/base/text.h"

namespace ocular {

namespace {

ResourceLimits& limits_storage() {
  static ResourceLimits limits;
  return limits;
}

std::once_flag default_memory_once;

uint64_t read_cgroup_limit(const char* path) {
  std::ifstream in(path);
  std::string word;
  if (!(in >> word) || word == "max") return 0;
  char* end = nullptr;
  unsigned long long v = std::strtoull(word.c_str(), &end, 10);
  return (end && *end == '\0') ? uint64_t(v) : 0;
}

}  // namespace

uint64_t physical_memory_bytes() {
  const long pages = ::sysconf(_SC_PHYS_PAGES), page = ::sysconf(_SC_PAGESIZE);
  uint64_t phys = pages > 0 && page > 0 ? uint64_t(pages) * uint64_t(page) : 0;
  for (const char* p : {"/sys/fs/cgroup/memory.max", "/sys/fs/cgroup/memory/memory.limit_in_bytes"}) {
    const uint64_t c = read_cgroup_limit(p);
    if (c > 0 && (phys == 0 || c < phys)) phys = c;
  }
  return phys;
}

const ResourceLimits& resource_limits() {
  std::call_once(default_memory_once, [] {
    ResourceLimits& l = limits_storage();
    if (l.max_memory_bytes == 0) {
      const uint64_t phys = physical_memory_bytes();
      l.max_memory_bytes = phys > 0 ? phys / 4 * 3 : uint64_t(8) << 30;
    }
  });
  return limits_storage();
}

void set_max_memory_bytes(uint64_t bytes) {
  resource_limits();
  limits_storage().max_memory_bytes = bytes;
}

void set_max_input_bytes(uint64_t bytes) {
  resource_limits();
  limits_storage().max_input_bytes = bytes;
}

uint64_t parse_byte_size(const std::string& text, const std::string& what) {
  const std::string shown = shorten(text, 40);
  auto bad = [&]() -> uint64_t {
    throw InputError(what + " '" + shown + "': expected a size in bytes with an optional K, M, G or T suffix, e.g. 8G");
  };
  if (text.empty() || text.size() > 40) bad();
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (end == text.c_str() || !std::isfinite(v) || !(v > 0)) bad();
  double scale = 1;
  std::string suffix(end);
  if (suffix == "K" || suffix == "k" || suffix == "KiB") scale = 1024.0;
  else if (suffix == "M" || suffix == "MiB") scale = 1024.0 * 1024;
  else if (suffix == "G" || suffix == "GiB") scale = 1024.0 * 1024 * 1024;
  else if (suffix == "T" || suffix == "TiB") scale = 1024.0 * 1024 * 1024 * 1024;
  else if (!suffix.empty() && suffix != "B") bad();
  const double bytes = v * scale;
  if (bytes < 1 || bytes > 1.8e19) bad();
  return uint64_t(bytes);
}

std::string format_bytes(double bytes) {
  char buf[32];
  if (bytes >= 1024.0 * 1024 * 1024 * 1024)
    std::snprintf(buf, sizeof buf, "%.3g TiB", bytes / (1024.0 * 1024 * 1024 * 1024));
  else if (bytes >= 1024.0 * 1024 * 1024)
    std::snprintf(buf, sizeof buf, "%.3g GiB", bytes / (1024.0 * 1024 * 1024));
  else if (bytes >= 1024.0 * 1024)
    std::snprintf(buf, sizeof buf, "%.3g MiB", bytes / (1024.0 * 1024));
  else if (bytes >= 1024.0)
    std::snprintf(buf, sizeof buf, "%.3g KiB", bytes / 1024.0);
  else
    std::snprintf(buf, sizeof buf, "%.0f B", bytes);
  return buf;
}

void check_memory(double bytes, const std::string& what) {
  const double limit = double(resource_limits().max_memory_bytes);
  if (bytes <= limit) return;  // also false for NaN: refused
  throw InputError(what + ": would need about " + (std::isfinite(bytes) ? format_bytes(bytes) : std::string("inf")) +
                   " of memory, more than the limit of " + format_bytes(limit) + " (--max-memory)");
}

void fail_input_too_large(const std::string& what, double bytes_at_least) {
  throw InputError(what + ": larger than the input limit of " + format_bytes(double(resource_limits().max_input_bytes)) +
                   " (at least " + format_bytes(bytes_at_least) + "; --max-input-size raises it)");
}

}  // namespace ocular
