#include "common/scene/value_checks.h"

#include <cmath>
#include <cstdio>

#include "common/base/error.h"

namespace ocular {

namespace {

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

}  // namespace

std::optional<std::string> probe_radius_problem(double probe_A) {
  if (std::isfinite(probe_A) && probe_A >= 0 && probe_A <= kMaxProbeRadiusA) return std::nullopt;
  return "must be between 0 and " + number(kMaxProbeRadiusA) + " A, got " + number(probe_A);
}

void check_probe_radius_A(double probe_A, const std::string& where) {
  if (auto p = probe_radius_problem(probe_A)) throw InputError(where + ": " + *p);
}

}  // namespace ocular
