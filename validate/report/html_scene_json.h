// An HTML page's pictures (validate/report/html_report.h HtmlScene) as JSON and back, so that
// MPI ranks can send rank 0 the pages of the frames they validated
// (`mpirun -np N ocular validate TOPOLOGY TRAJECTORY`). Lossless: from_json(to_json(s)) == s.
#pragma once
#include <nlohmann/json.hpp>

#include "validate/report/html_report.h"

namespace ocular::validate {

nlohmann::json html_scene_to_json(const HtmlScene& scene);
// InputError for JSON not written by html_scene_to_json.
HtmlScene html_scene_from_json(const nlohmann::json& j);

}  // namespace ocular::validate
