// The "expect" bounds of a scene (common/scene/scene.h MetricBound) checked against the
// metrics of one AO method (a JSON object of docs/report-format.md's "metrics").
#pragma once
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/scene/scene.h"

namespace ocular::validate {

struct Violation {
  std::string metric;
  std::string message;  // one line: "ao_mae = 0.142 > max 0.13 ($.validate.expect.object.ao_mae)"
};

// The bounds that apply to `method` (those of "all" and of the method itself), each
// checked against metrics[metric]. A bound on a metric that is null (a channel was
// missing, or nothing was compared) is violated: an expectation that cannot be checked
// must not pass silently.
std::vector<Violation> check_expectations(const nlohmann::json& metrics, AoMethod method,
                                          const std::vector<MetricBound>& bounds);

// The bounds that apply to `method` as a JSON object {metric: {"min", "max", "from"}}
// ("from": the JSON path of the bound). A metric bounded both under "all" and under the
// method has both checked, and is listed as an array of the two.
nlohmann::json bounds_to_json(AoMethod method, const std::vector<MetricBound>& bounds);

}  // namespace ocular::validate
