// Small helpers shared by the subcommands.
#pragma once
#include <tbb/global_control.h>

#include <memory>
#include <string>

#include "common/base/error.h"

namespace ocular::cli {

inline bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// `--threads T`: T > 0 caps TBB's parallelism while the returned object lives; 0 = all
// cores; negative is an InputError.
inline std::unique_ptr<tbb::global_control> limit_threads(int threads) {
  if (threads < 0) throw InputError("--threads must be >= 0");
  if (threads == 0) return nullptr;
  return std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism, size_t(threads));
}

}  // namespace ocular::cli
