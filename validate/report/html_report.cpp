#include "validate/report/html_report.h"
#include "validate/report/trajectory_summary.h"
#include "validate/report/trade_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "common/base/error.h"
#include "validate/report/aov_images.h"

namespace ocular::validate {

namespace {

using Json = nlohmann::json;

std::string fmt(double v, const char* f = "%.4g") { return html_number(v, f); }

std::string css_color(const uint8_t c[3]) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", c[0], c[1], c[2]);
  return buf;
}

std::string colorbar_svg(const ColorBar& bar) {
  if (bar.kind == ColorBar::None) return "";
  static int id = 0;
  const std::string gid = "g" + std::to_string(++id);
  std::ostringstream s;
  s << "<svg class=\"bar\" width=\"240\" height=\"34\" viewBox=\"0 0 240 34\"><defs><linearGradient id=\"" << gid
    << "\">";
  for (int i = 0; i <= 10; ++i) {
    const double t = i / 10.0;
    uint8_t c[3];
    if (bar.kind == ColorBar::Sequential)
      sequential_color(t, c);
    else
      diverging_color(2 * t - 1, c);
    s << "<stop offset=\"" << t << "\" stop-color=\"" << css_color(c) << "\"/>";
  }
  s << "</linearGradient></defs><rect x=\"10\" y=\"2\" width=\"220\" height=\"14\" fill=\"url(#" << gid
    << ")\" stroke=\"#888\"/>";
  const double mid = 0.5 * (bar.lo + bar.hi);
  s << "<text x=\"10\" y=\"30\" font-size=\"11\">" << fmt(bar.lo) << "</text>"
    << "<text x=\"120\" y=\"30\" font-size=\"11\" text-anchor=\"middle\">" << fmt(mid) << "</text>"
    << "<text x=\"230\" y=\"30\" font-size=\"11\" text-anchor=\"end\">" << fmt(bar.hi) << " "
    << html_escape(bar.unit) << "</text></svg>";
  return s.str();
}

std::string figure(const HtmlFigure& f) {
  std::ostringstream s;
  // Clickable: the full-size image in a new tab.
  s << "<figure><a href=\"" << f.data_uri << "\" target=\"_blank\"><img src=\"" << f.data_uri << "\" alt=\""
    << html_escape(f.caption) << "\"></a><figcaption>"
    << html_escape(f.caption) << "</figcaption>" << colorbar_svg(f.bar) << "</figure>";
  return s.str();
}

std::string histogram_svg(const Histogram& h) {
  const size_t peak = h.counts.empty() ? 1 : std::max<size_t>(1, *std::max_element(h.counts.begin(), h.counts.end()));
  const double W = 480, H = 160, x0 = 40, y0 = 10, pw = W - x0 - 10, ph = H - y0 - 30;
  std::ostringstream s;
  s << "<svg class=\"hist\" width=\"" << W << "\" height=\"" << H << "\" viewBox=\"0 0 " << W << " " << H << "\">";
  s << "<rect x=\"" << x0 << "\" y=\"" << y0 << "\" width=\"" << pw << "\" height=\"" << ph
    << "\" fill=\"none\" stroke=\"#aaa\"/>";
  const double bw = h.counts.empty() ? 0 : pw / double(h.counts.size());
  for (size_t i = 0; i < h.counts.size(); ++i) {
    const double bh = ph * double(h.counts[i]) / double(peak);
    const double centre = h.lo + (h.hi - h.lo) * (double(i) + 0.5) / double(h.counts.size());
    uint8_t c[3];
    diverging_color(centre / std::max(std::abs(h.lo), std::abs(h.hi)), c);
    s << "<rect x=\"" << x0 + bw * double(i) << "\" y=\"" << y0 + ph - bh << "\" width=\"" << bw
      << "\" height=\"" << bh << "\" fill=\"" << css_color(c) << "\" stroke=\"#555\" stroke-width=\"0.3\"><title>["
      << fmt(h.lo + (h.hi - h.lo) * double(i) / double(h.counts.size())) << ", "
      << fmt(h.lo + (h.hi - h.lo) * double(i + 1) / double(h.counts.size())) << "): " << h.counts[i]
      << " px</title></rect>";
  }
  // Zero line and axis labels.
  const double zx = x0 + pw * (0 - h.lo) / (h.hi - h.lo);
  s << "<line x1=\"" << zx << "\" y1=\"" << y0 << "\" x2=\"" << zx << "\" y2=\"" << y0 + ph
    << "\" stroke=\"#000\" stroke-dasharray=\"3,2\"/>";
  s << "<text x=\"" << x0 << "\" y=\"" << H - 14 << "\" font-size=\"11\">" << fmt(h.lo) << "</text>";
  s << "<text x=\"" << x0 + pw << "\" y=\"" << H - 14 << "\" font-size=\"11\" text-anchor=\"end\">" << fmt(h.hi)
    << "</text>";
  s << "<text x=\"" << x0 + pw / 2 << "\" y=\"" << H - 2
    << "\" font-size=\"11\" text-anchor=\"middle\">AO error (rt − ref); outside: " << h.below << " below, " << h.above
    << " above</text>";
  s << "<text x=\"" << x0 - 4 << "\" y=\"" << y0 + 10 << "\" font-size=\"10\" text-anchor=\"end\">" << peak
    << "</text><text x=\"" << x0 - 4 << "\" y=\"" << y0 + ph << "\" font-size=\"10\" text-anchor=\"end\">0</text>";
  s << "</svg>";
  return s.str();
}

std::string value_text(const Json& v) {
  if (v.is_null()) return "null";
  if (v.is_number_integer() || v.is_number_unsigned()) return v.dump();
  if (v.is_number()) return fmt(v.get<double>(), "%.5g");
  return html_escape(v.dump());
}

std::string bound_text(const Json& b) {
  auto one = [](const Json& x) {
    std::string s;
    if (x.contains("min")) s += "≥ " + fmt(x["min"].get<double>(), "%.5g");
    if (x.contains("max")) s += std::string(s.empty() ? "" : ", ") + "≤ " + fmt(x["max"].get<double>(), "%.5g");
    return s;
  };
  if (!b.is_array()) return one(b);
  std::string s;
  for (const Json& x : b) s += (s.empty() ? "" : "; ") + one(x);
  return s;
}

// Metric rows × method columns; a bounded cell is green when it holds, red when not.
std::string metric_table(const Json& scene) {
  std::ostringstream s;
  const Json& methods = scene["methods"];
  s << "<table class=\"metrics\"><tr><th>metric</th>";
  for (const Json& m : methods)
    s << "<th>" << html_escape(m["ao_method"].get<std::string>()) << (m["pass"].get<bool>() ? " ✔" : " ✘")
      << "</th>";
  s << "</tr>";
  std::vector<std::string> keys;
  if (!methods.empty())
    for (auto it = methods[0]["metrics"].begin(); it != methods[0]["metrics"].end(); ++it) keys.push_back(it.key());
  for (const std::string& k : keys) {
    s << "<tr><td>" << html_escape(k) << "</td>";
    for (const Json& m : methods) {
      const Json& v = m["metrics"].contains(k) ? m["metrics"][k] : Json();
      std::string cls, bound;
      if (m.contains("bounds") && m["bounds"].contains(k)) {
        bound = bound_text(m["bounds"][k]);
        bool bad = false;
        for (const Json& viol : m["violations"])
          if (viol["metric"] == k) bad = true;
        cls = bad ? " class=\"fail\"" : " class=\"pass\"";
      }
      s << "<td" << cls << ">" << value_text(v);
      if (!bound.empty()) s << "<br><small>" << html_escape(bound) << "</small>";
      s << "</td>";
    }
    s << "</tr>";
  }
  s << "</table>";
  return s.str();
}

// Exact area of each union-of-spheres surface against the peer (FreeSASA).
std::string area_table(const Json& areas) {
  std::ostringstream s;
  s << "<table class=\"metrics\"><tr><th>representation</th><th>surface</th><th>atoms</th><th>probe Å</th>"
       "<th>exact Å²</th><th>exact, radii to 0.01 Å</th><th>peer</th><th>peer Å²</th><th>rel. diff</th>"
       "<th>exact s</th><th>peer s</th></tr>";
  for (const Json& a : areas) {
    if (a["surface"] == "gaussian") {
      s << "<tr><td>" << a["representation"]
        << " (gaussian)</td><td>gaussian (I = " << value_text(a.value("isovalue", Json()))
        << ", H = " << value_text(a.value("spacing_A", Json())) << " Å)</td><td>" << a["atoms"]
        << "</td><td></td><td colspan=\"2\">no exact area</td><td colspan=\"5\">";
      for (const Json& m : a["meshes"])
        s << html_escape(m["mesher"].get<std::string>()) << " mesh " << fmt(m["area_A2"].get<double>(), "%.4f")
          << " Å² (" << m["triangles"] << " triangles, " << fmt(m["time_s"].get<double>(), "%.3f") << " s); ";
      if (a.contains("rel_diff_rt_vs_vdb")) s << "rt vs vdb " << fmt(a["rel_diff_rt_vs_vdb"].get<double>(), "%+.2e");
      if (a.contains("note")) s << html_escape(a["note"].get<std::string>());
      s << "</td></tr>";
      continue;
    }
    if (a["surface"] == "ses") {
      s << "<tr><td>" << a["representation"] << " (ses)</td><td>ses (exact; volume "
        << value_text(a.value("volume_A3", Json())) << " Å³)</td><td>" << a["atoms"] << "</td><td>"
        << value_text(a.value("probe_A", Json())) << "</td><td>" << value_text(a.value("exact_A2", Json()))
        << "</td><td>level set: ";
      for (const Json& l : a.value("level_set", Json::array()))
        s << fmt(l["area_A2"].get<double>(), "%.2f") << " Å² at " << value_text(l["voxel_A"]) << " Å; ";
      if (a.contains("level_set_extrapolated_A2")) s << "extrapolated " << value_text(a["level_set_extrapolated_A2"]);
      s << "</td>";
      const Json& p = a.value("peer", Json());
      if (p.is_null()) {
        s << "<td colspan=\"3\">" << html_escape(a.value("peer_note", "")) << "</td><td>"
          << value_text(a.value("exact_time_s", Json())) << "</td><td></td>";
      } else {
        s << "<td>pymol " << html_escape(p.value("version", "")) << " " << html_escape(p["method"].get<std::string>())
          << "</td><td>" << fmt(p["area_A2"].get<double>(), "%.4f") << "</td><td>"
          << fmt(p.value("rel_diff", 0.0), "%+.2e") << "</td><td>" << value_text(a.value("exact_time_s", Json()))
          << "</td><td>" << value_text(p["time_s"]) << "</td>";
      }
      s << "</tr>";
      continue;
    }
    s << "<tr><td>" << a["representation"] << " (" << html_escape(a["type"].get<std::string>()) << ")</td><td>"
      << html_escape(a["surface"].get<std::string>()) << "</td><td>" << a["atoms"] << "</td><td>"
      << value_text(a["probe_A"]) << "</td><td>" << fmt(a["exact_A2"].get<double>(), "%.4f") << "</td><td>"
      << fmt(a["exact_rounded_A2"].get<double>(), "%.4f") << "</td>";
    const Json& p = a["peer"];
    if (p.is_null()) {
      s << "<td colspan=\"3\">" << html_escape(a.value("peer_note", "")) << "</td><td>" << value_text(a["exact_time_s"])
        << "</td><td></td>";
    } else {
      s << "<td>" << html_escape(p["name"].get<std::string>()) << " " << html_escape(p["method"].get<std::string>())
        << ", " << p["slices"] << " slices</td><td>" << fmt(p["area_A2"].get<double>(), "%.4f") << "</td><td>"
        << fmt(p.value("rel_diff", 0.0), "%+.2e") << "</td><td>" << value_text(a["exact_time_s"]) << "</td><td>"
        << value_text(p["time_s"]) << "</td>";
    }
    s << "</tr>";
  }
  s << "</table>";
  return s.str();
}

const char* STYLE = R"(body{font-family:sans-serif;margin:1.5em;color:#222}
h1{font-size:1.5em}h2{border-bottom:2px solid #ccc;padding-top:.6em}h3{margin-bottom:.3em}
.verdict{font-weight:bold;padding:.15em .5em;border-radius:4px}.ok{background:#c8eec8}.bad{background:#f6c4c4}
.row{display:flex;flex-wrap:wrap;gap:10px;align-items:flex-start}
figure{margin:0;text-align:center}figure img{max-width:480px;image-rendering:pixelated;border:1px solid #bbb;display:block}
figcaption{font-size:.8em;color:#444}svg.bar{display:block;margin:auto}
table.metrics{border-collapse:collapse;font-size:.85em;margin:.5em 0}
table.metrics td,table.metrics th{border:1px solid #ccc;padding:2px 8px;text-align:right}
table.metrics td:first-child{text-align:left;font-family:monospace}
td.pass{background:#e3f6e3}td.fail{background:#f9d6d6;font-weight:bold}
pre{background:#f6f6f6;padding:.6em;font-size:.75em;max-height:28em;overflow:auto}
ul.viol{color:#a00}table.grid td{vertical-align:top;padding:2px}table.grid th{font-size:.85em})";

}  // namespace

std::string html_number(double v, const char* format) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

std::string html_escape(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default: out += c;
    }
  }
  return out;
}

Histogram histogram(const std::vector<float>& v, double lo, double hi, int bins) {
  if (!(hi > lo) || bins < 1) throw InputError("histogram: needs lo < hi and at least one bin");
  Histogram h;
  h.lo = lo;
  h.hi = hi;
  h.counts.assign(size_t(bins), 0);
  for (float x : v) {
    if (!std::isfinite(x)) continue;
    if (x < lo) {
      ++h.below;
    } else if (x >= hi) {
      ++h.above;
    } else {
      size_t b = size_t((double(x) - lo) / (hi - lo) * bins);
      ++h.counts[std::min(b, size_t(bins - 1))];
    }
  }
  return h;
}

std::string html_report(const Json& report, const std::vector<HtmlScene>& scenes) {
  if (!report.contains("scenes") || report["scenes"].size() != scenes.size())
    throw InputError("html report: the report and the images disagree on the number of scenes");
  std::ostringstream s;
  const bool pass = report.value("pass", false);
  s << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>Ocular validation</title><style>"
    << STYLE << "</style></head><body>\n";
  s << "<h1>Ocular validation: rt against ref <span class=\"verdict " << (pass ? "ok\">PASS" : "bad\">FAIL")
    << "</span></h1>\n";
  s << "<p>Reference (<code>ref</code>, Embree, Monte-Carlo AO with standard error) against the real-time backend "
       "(<code>rt</code>) for every AO method of each scene. Metrics: <code>docs/report-format.md</code>; "
       "the same numbers are in <code>report.json</code>.</p>\n";
  s << "<table class=\"metrics\"><tr><th>scene</th><th>method</th><th>verdict</th><th>ao_mae (AO, 0..1)</th>"
       "<th>coverage_iou (0..1)</th><th>time_ref_s (s)</th><th>time_rt_s (s)</th></tr>";
  for (const Json& sc : report["scenes"])
    for (const Json& m : sc["methods"])
      s << "<tr><td><a href=\"#" << html_escape(sc["name"].get<std::string>()) << "\">"
        << html_escape(sc["name"].get<std::string>()) << "</a></td><td>"
        << html_escape(m["ao_method"].get<std::string>()) << "</td><td class=\""
        << (m["pass"].get<bool>() ? "pass\">pass" : "fail\">FAIL") << "</td><td>" << value_text(m["metrics"]["ao_mae"])
        << "</td><td>" << value_text(m["metrics"]["coverage_iou"]) << "</td><td>"
        << value_text(m["metrics"]["time_ref_s"]) << "</td><td>" << value_text(m["metrics"]["time_rt_s"])
        << "</td></tr>";
  s << "</table>\n";
  // Trajectories validated frame by frame: their summary first, the frames' pages below.
  if (report.contains("trajectories"))
    for (const Json& t : report["trajectories"]) {
      Json frames = Json::array();
      for (const Json& sc : report["scenes"])
        if (sc.value("trajectory_name", "") == t["name"]) frames.push_back(sc);
      s << trajectory_html(t, frames);
    }

  for (size_t i = 0; i < scenes.size(); ++i) {
    const Json& sc = report["scenes"][i];
    const HtmlScene& hs = scenes[i];
    if (hs.methods.size() != sc["methods"].size())
      throw InputError("html report: scene " + std::to_string(i) + " has images for a different number of methods");
    const std::string name = sc["name"].get<std::string>();
    s << "<h2 id=\"" << html_escape(name) << "\">" << html_escape(name) << " <span class=\"verdict "
      << (sc["pass"].get<bool>() ? "ok\">PASS" : "bad\">FAIL") << "</span></h2>\n";
    s << "<p>" << html_escape(sc.value("source", "")) << " · " << sc["image"]["width"] << "×" << sc["image"]["height"]
      << " px</p>\n";
    s << "<h3>Metrics</h3>" << metric_table(sc);
    if (sc.contains("areas") && !sc["areas"].empty()) s << "<h3>Surface areas</h3>" << area_table(sc["areas"]);
    if (sc.contains("mesh_decomposition")) {
      const Json& d = sc["mesh_decomposition"];
      s << "<h3>Gaussian surface: mesh error and rasterizer error</h3><p>The reference rendered rt's own "
           "marching-cubes mesh ("
        << d["triangles"] << " triangles) as Embree triangles: rt against it is the rasterizer's error alone, "
                             "it against the exact level set the mesh's.</p><table class=\"metrics\"><tr><th></th>";
      const char* keys[] = {"coverage_iou", "only_in_ref_px", "only_in_test_px", "depth_mae_A", "depth_p99_A",
                            "normal_mean_deg", "normal_p99_deg"};
      for (const char* k : keys) s << "<th>" << k << "</th>";
      s << "</tr>";
      for (const char* part : {"rt_vs_ref_mesh", "ref_mesh_vs_exact"}) {
        s << "<tr><td>" << part << "</td>";
        for (const char* k : keys) s << "<td>" << value_text(d[part][k]) << "</td>";
        s << "</tr>";
      }
      s << "</table>";
    }
    if (sc.contains("trade")) {
      s << "<h3>Speed/accuracy trade</h3><p>Every real-time method across its parameters and the reference at "
           "growing sample counts, each timed and compared with the converged reference (hover a point for its "
           "parameters). The fastest measured configuration for each AO error:</p>"
        << trade_advice_html(sc["trade"]) << trade_svg(sc["trade"]) << "\n";
    }
    // Side by side: one row per AOV, the reference first, then every method.
    s << "<h3>Images</h3><table class=\"grid\"><tr><th>ref</th>";
    for (const Json& m : sc["methods"]) s << "<th>rt " << html_escape(m["ao_method"].get<std::string>()) << "</th>";
    s << "</tr>";
    for (size_t f = 0; f < hs.reference.size(); ++f) {
      s << "<tr><td>" << figure(hs.reference[f]) << "</td>";
      for (const HtmlMethod& hm : hs.methods)
        s << "<td>" << (f < hm.images.size() ? figure(hm.images[f]) : "") << "</td>";
      s << "</tr>";
    }
    s << "</table>\n";
    for (size_t k = 0; k < hs.methods.size(); ++k) {
      const Json& m = sc["methods"][k];
      const HtmlMethod& hm = hs.methods[k];
      s << "<h3>Differences, AO method <code>" << html_escape(m["ao_method"].get<std::string>()) << "</code> "
        << (m["pass"].get<bool>() ? "<span class=\"verdict ok\">pass</span>" : "<span class=\"verdict "
                                                                               "bad\">FAIL</span>")
        << "</h3>\n";
      if (!m["violations"].empty()) {
        s << "<ul class=\"viol\">";
        for (const Json& v : m["violations"]) s << "<li>" << html_escape(v["message"].get<std::string>()) << "</li>";
        s << "</ul>";
      }
      s << "<div class=\"row\">";
      for (const HtmlFigure& f : hm.heat_maps) s << figure(f);
      s << histogram_svg(hm.ao_error) << "</div>\n";
    }
    Json rt_runs = Json::object();
    for (const Json& m : sc["methods"]) rt_runs[m["ao_method"].get<std::string>()] = m.value("rt", Json());
    s << "<details><summary>Parameters of the runs</summary><pre>"
      << html_escape(Json{{"reference", sc["reference"]}, {"rt", rt_runs}, {"scene", sc["parameters"]}}.dump(2))
      << "</pre></details>\n";
  }
  s << "<details><summary>Options of this run</summary><pre>" << html_escape(report.value("options", Json()).dump(2))
    << "</pre></details>\n</body></html>\n";
  return s.str();
}

}  // namespace ocular::validate
