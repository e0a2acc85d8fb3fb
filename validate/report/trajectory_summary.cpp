#include "validate/report/trajectory_summary.h"

#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>
#include <vector>

#include "common/base/error.h"
#include "common/base/svg_line_plot.h"
#include "validate/report/html_report.h"

namespace ocular::validate {

using Json = nlohmann::json;

Json summarize_trajectory(const Json& frames) {
  if (!frames.is_array() || frames.empty()) throw InputError("trajectory summary: no frames");
  struct Acc {
    size_t n = 0;
    double sum = 0, lo = INFINITY, hi = -INFINITY;
    int64_t frame_lo = -1, frame_hi = -1;
  };
  std::map<std::string, std::map<std::string, Acc>> acc;  // method -> metric
  bool pass = true;
  for (const Json& f : frames) {
    if (!f.contains("frame") || !f["frame"].is_number_integer())
      throw InputError("trajectory summary: a frame entry has no \"frame\"");
    const int64_t k = f["frame"].get<int64_t>();
    pass = pass && f.value("pass", false);
    for (const Json& m : f.at("methods")) {
      auto& per = acc[m.at("ao_method").get<std::string>()];
      for (auto it = m.at("metrics").begin(); it != m.at("metrics").end(); ++it) {
        Acc& a = per[it.key()];
        if (!it->is_number()) continue;
        const double v = it->get<double>();
        if (!std::isfinite(v)) continue;
        ++a.n;
        a.sum += v;
        if (v < a.lo) a.lo = v, a.frame_lo = k;
        if (v > a.hi) a.hi = v, a.frame_hi = k;
      }
    }
  }
  Json methods = Json::object();
  for (const auto& [method, metrics] : acc) {
    Json out = Json::object();
    for (const auto& [name, a] : metrics) {
      if (a.n == 0) continue;
      out[name] = {{"frames", a.n}, {"mean", a.sum / double(a.n)}, {"min", a.lo}, {"max", a.hi},
                   {"frame_min", a.frame_lo}, {"frame_max", a.frame_hi}};
    }
    methods[method] = out;
  }
  return {{"frames", frames.size()}, {"pass", pass}, {"methods", methods}};
}

std::string trajectory_html(const Json& trajectory, const Json& frames) {
  std::ostringstream s;
  const Json& sum = trajectory.at("summary");
  const std::string name = trajectory.at("name").get<std::string>();
  s << "<section><h2 id=\"" << html_escape(name) << "\">" << html_escape(name) << ": " << sum["frames"]
    << " frames of " << html_escape(trajectory.value("trajectory", "")) << " <span class=\"verdict "
    << (sum.value("pass", false) ? "ok\">PASS" : "bad\">FAIL") << "</span></h2>\n";
  s << "<p>Each frame validated as a scene of its own (below, named <code>" << html_escape(name)
    << "@FRAME</code>); over the frames, per AO method: mean, and the extremes with the frame where they fall.</p>\n";
  const char* keys[] = {"ao_mae", "ao_bias", "coverage_iou", "depth_mae_A", "normal_mean_deg", "flip_mean",
                        "time_ref_s", "time_rt_s"};
  s << "<table class=\"metrics\"><tr><th>method</th>";
  for (const char* k : keys) s << "<th>" << k << "<br>mean [min, max]</th>";
  s << "</tr>";
  for (auto m = sum["methods"].begin(); m != sum["methods"].end(); ++m) {
    s << "<tr><td>" << html_escape(m.key()) << "</td>";
    for (const char* k : keys) {
      if (!m->contains(k)) {
        s << "<td>—</td>";
        continue;
      }
      const Json& v = (*m)[k];
      s << "<td>" << html_number(v["mean"].get<double>()) << " [" << html_number(v["min"].get<double>()) << " @"
        << v["frame_min"] << ", " << html_number(v["max"].get<double>()) << " @" << v["frame_max"] << "]</td>";
    }
    s << "</tr>";
  }
  s << "</table>\n";
  // The AO error and coverage of every method against the frame index: series complete over
  // the frames only (a metric null in a frame leaves its series out of the plot).
  std::vector<double> x;
  for (const Json& f : frames) x.push_back(f.at("frame").get<double>());
  std::vector<PlotSeries> series;
  for (const char* metric : {"ao_mae", "coverage_iou"})
    for (auto m = sum["methods"].begin(); m != sum["methods"].end(); ++m) {
      PlotSeries ps;
      ps.label = m.key() + " " + metric + (std::string(metric) == "ao_mae" ? " (AO, 0..1)" : " (0..1)");
      for (const Json& f : frames)
        for (const Json& fm : f.at("methods"))
          if (fm.at("ao_method") == m.key() && fm.at("metrics").contains(metric) && fm["metrics"][metric].is_number())
            ps.y.push_back(fm["metrics"][metric].get<double>());
      if (ps.y.size() == x.size()) series.push_back(std::move(ps));
    }
  if (x.size() >= 2 && !series.empty()) s << svg_line_plot(name + ": rt against ref per frame", "frame", x, series);
  s << "</section>\n";
  return s.str();
}

}  // namespace ocular::validate
