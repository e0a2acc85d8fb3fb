// Wall-clock timing of stages: one clock and one "seconds since" for the whole tree.
#pragma once
#include <chrono>

namespace ocular {

using Clock = std::chrono::steady_clock;

inline double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

}  // namespace ocular
