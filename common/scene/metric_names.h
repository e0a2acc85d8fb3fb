// The names of the validation metrics: the keys of a method's "metrics" object in
// report.json (docs/report-format.md), which an "expect" bound of a scene may name.
// They are a contract with users' scripts: never rename one.
#pragma once
#include <string>
#include <vector>

namespace ocular {

const std::vector<std::string>& validation_metric_names();

}  // namespace ocular
