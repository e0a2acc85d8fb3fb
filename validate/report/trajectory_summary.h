// A trajectory validated frame by frame (`ocular validate TOPOLOGY TRAJECTORY --frames ...`)
// summarized for report.json's "trajectories" and the HTML page: for every AO method, each
// numeric metric of the frames' "methods" entries (docs/report-format.md, Metrics) with its
// mean, min and max over the frames and the frames where the extremes fall; the run passes
// when every frame does. The HTML section is a table of the main metrics and the AO error
// (and coverage IoU) of every method against the frame index (common/base/svg_line_plot.h).
#pragma once
#include <string>

#include <nlohmann/json.hpp>

namespace ocular::validate {

// `frames`: report.json scene entries, each with an integer "frame" (in increasing order).
// Returns {"frames": n, "pass": bool, "methods": {"<ao_method>": {"<metric>": {"frames",
// "mean", "min", "max", "frame_min", "frame_max"}}}}; a metric null in some frames is
// summarized over the others ("frames" counts them); one null everywhere is left out.
// InputError for an empty array or an entry without "frame".
nlohmann::json summarize_trajectory(const nlohmann::json& frames);

// One <section> for a "trajectories" element ({"name", "trajectory", "frames": [k...],
// "summary": summarize_trajectory(...)}) and its frames' scene entries.
std::string trajectory_html(const nlohmann::json& trajectory, const nlohmann::json& frames);

}  // namespace ocular::validate
