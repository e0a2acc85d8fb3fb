// Small helpers shared by the subcommands.
#pragma once
#include <tbb/global_control.h>

#include <cstdint>
#include <memory>
#include <string>

#include "common/base/error.h"

namespace ocular::cli {

inline bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// A whole number in [lo, hi] written in decimal digits only (no sign, no exponent, no
// wrap-around: "4294967360", "-1" and "1e30" are refused); InputError `message` otherwise.
inline uint64_t parse_count(const std::string& text, const std::string& message, uint64_t lo, uint64_t hi) {
  if (text.empty() || text.size() > 20) throw InputError(message);
  uint64_t v = 0;
  for (char c : text) {
    if (c < '0' || c > '9') throw InputError(message);
    const uint64_t d = uint64_t(c - '0');
    if (v > (UINT64_MAX - d) / 10) throw InputError(message);
    v = v * 10 + d;
  }
  if (v < lo || v > hi) throw InputError(message);
  return v;
}

constexpr uint64_t kMaxSeed = UINT64_MAX;

// Flags that contradict each other (`--ao ray --backend rt`): exit 2 like CLI11's parse
// errors, with a pointer to the subcommand's help.
class UsageError : public InputError {
 public:
  UsageError(const std::string& subcommand, const std::string& msg)
      : InputError(msg + " (see 'ocular " + subcommand + " --help')") {}
};

// `--threads T`: T > 0 caps TBB's parallelism while the returned object lives; 0 = all
// cores; negative is an InputError.
inline std::unique_ptr<tbb::global_control> limit_threads(int threads) {
  if (threads < 0) throw InputError("--threads must be >= 0");
  if (threads == 0) return nullptr;
  return std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism, size_t(threads));
}

}  // namespace ocular::cli
