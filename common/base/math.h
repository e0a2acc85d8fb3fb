// Small numeric helpers shared by every room: pi, rounding up to a multiple.
#pragma once
#include <cstddef>

namespace ocular {

constexpr double kPi = 3.14159265358979323846;

// n rounded up to a multiple of g (g > 0): OpenCL global sizes.
constexpr size_t round_up(size_t n, size_t g) { return (n + g - 1) / g * g; }

}  // namespace ocular
