#include "validate/metrics/expectations.h"

#include <cmath>
#include <cstdio>

namespace ocular::validate {

namespace {

bool applies(const MetricBound& b, AoMethod method) { return b.method == "all" || b.method == to_string(method); }

std::string fmt(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

}  // namespace

std::vector<Violation> check_expectations(const nlohmann::json& metrics, AoMethod method,
                                          const std::vector<MetricBound>& bounds) {
  std::vector<Violation> out;
  for (const MetricBound& b : bounds) {
    if (!applies(b, method)) continue;
    auto it = metrics.find(b.metric);
    if (it == metrics.end() || !it->is_number()) {
      out.push_back({b.metric, b.metric + " is not available (null) but " + b.where + " bounds it"});
      continue;
    }
    const double v = it->get<double>();
    if (!(v >= b.min))
      out.push_back({b.metric, b.metric + " = " + fmt(v) + " < min " + fmt(b.min) + " (" + b.where + ")"});
    else if (!(v <= b.max))
      out.push_back({b.metric, b.metric + " = " + fmt(v) + " > max " + fmt(b.max) + " (" + b.where + ")"});
  }
  return out;
}

nlohmann::json bounds_to_json(AoMethod method, const std::vector<MetricBound>& bounds) {
  nlohmann::json j = nlohmann::json::object();
  for (const MetricBound& b : bounds) {
    if (!applies(b, method)) continue;
    nlohmann::json one = nlohmann::json::object();
    if (std::isfinite(b.min)) one["min"] = b.min;
    if (std::isfinite(b.max)) one["max"] = b.max;
    one["from"] = b.where;
    if (!j.contains(b.metric)) {
      j[b.metric] = one;
    } else {
      if (!j[b.metric].is_array()) j[b.metric] = nlohmann::json::array({j[b.metric]});
      j[b.metric].push_back(one);
    }
  }
  return j;
}

}  // namespace ocular::validate
