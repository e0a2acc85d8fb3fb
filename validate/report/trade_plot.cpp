#include "validate/report/trade_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>
#include <vector>

#include "validate/report/html_report.h"

namespace ocular::validate {

namespace {

using Json = nlohmann::json;

std::string num(double v, const char* f = "%.3g") { return html_number(v, f); }

std::string params_text(const Json& p) {
  std::string s;
  for (auto it = p.begin(); it != p.end(); ++it)
    s += (s.empty() ? "" : ", ") + it.key() + " " + (it->is_number() ? num(it->get<double>(), "%g") : it->dump());
  return s;
}

std::string label(const Json& p) { return p["backend"].get<std::string>() + " " + p["ao_method"].get<std::string>(); }

// Log-scale axis over [lo, hi] (positive), widened to whole decades' halves.
struct LogAxis {
  double lo, hi;
  double at(double v, double a, double b) const {
    return a + (std::log10(v) - std::log10(lo)) / (std::log10(hi) - std::log10(lo)) * (b - a);
  }
};

}  // namespace

std::string trade_svg(const Json& trade) {
  static const Json kNone = Json::array();
  const Json& all = trade.contains("points") ? trade["points"] : kNone;  // a reference: pts point into it
  std::vector<const Json*> pts;
  for (const Json& p : all)
    if (p["ao_mae"].is_number() && p["time_s"].is_number() && p["ao_mae"].get<double>() > 0 &&
        p["time_s"].get<double>() > 0)
      pts.push_back(&p);
  if (pts.empty()) return "<p>No trade points with a positive time and AO error.</p>";
  double t_lo = 1e300, t_hi = 0, e_lo = 1e300, e_hi = 0;
  for (const Json* p : pts) {
    t_lo = std::min(t_lo, p->at("time_s").get<double>()), t_hi = std::max(t_hi, p->at("time_s").get<double>());
    e_lo = std::min(e_lo, p->at("ao_mae").get<double>()), e_hi = std::max(e_hi, p->at("ao_mae").get<double>());
  }
  const LogAxis tx{std::pow(10, std::floor(std::log10(t_lo) * 2) / 2), std::pow(10, std::ceil(std::log10(t_hi) * 2 + 1e-9) / 2)};
  const LogAxis ey{std::pow(10, std::floor(std::log10(e_lo) * 2) / 2), std::pow(10, std::ceil(std::log10(e_hi) * 2 + 1e-9) / 2)};
  const double W = 640, H = 400, x0 = 70, x1 = W - 160, y0 = 20, y1 = H - 50;
  static const char* kColors[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b"};
  std::map<std::string, std::string> color;
  for (const Json* p : pts)
    if (!color.count(label(*p))) color[label(*p)] = kColors[color.size() % 6];
  std::ostringstream s;
  s << "<svg class=\"trade\" width=\"" << W << "\" height=\"" << H << "\" viewBox=\"0 0 " << W << " " << H
    << "\" xmlns=\"http://www.w3.org/2000/svg\" font-size=\"11\">";
  s << "<rect x=\"" << x0 << "\" y=\"" << y0 << "\" width=\"" << x1 - x0 << "\" height=\"" << y1 - y0
    << "\" fill=\"none\" stroke=\"#888\"/>";
  // Decade ticks with labels, units on both axes.
  for (double d = std::ceil(std::log10(tx.lo) - 1e-9); d <= std::log10(tx.hi) + 1e-9; d += 1) {
    const double x = tx.at(std::pow(10, d), x0, x1);
    s << "<line x1=\"" << x << "\" y1=\"" << y0 << "\" x2=\"" << x << "\" y2=\"" << y1 << "\" stroke=\"#eee\"/><text x=\"" << x
      << "\" y=\"" << y1 + 14 << "\" text-anchor=\"middle\">" << num(std::pow(10, d), "%g") << "</text>";
  }
  for (double d = std::ceil(std::log10(ey.lo) - 1e-9); d <= std::log10(ey.hi) + 1e-9; d += 1) {
    const double y = ey.at(std::pow(10, d), y1, y0);
    s << "<line x1=\"" << x0 << "\" y1=\"" << y << "\" x2=\"" << x1 << "\" y2=\"" << y << "\" stroke=\"#eee\"/><text x=\"" << x0 - 4
      << "\" y=\"" << y + 4 << "\" text-anchor=\"end\">" << num(std::pow(10, d), "%g") << "</text>";
  }
  s << "<text x=\"" << (x0 + x1) / 2 << "\" y=\"" << H - 12 << "\" text-anchor=\"middle\">frame time (s, log scale)</text>";
  s << "<text transform=\"translate(16," << (y0 + y1) / 2
    << ") rotate(-90)\" text-anchor=\"middle\">AO MAE vs converged reference (AO units 0..1, log)</text>";
  // The reference's curve, then the Pareto front, then the points.
  std::vector<const Json*> ref, front;
  for (const Json* p : pts) {
    if (p->at("backend") == "ref") ref.push_back(p);
    if (p->value("pareto", false)) front.push_back(p);
  }
  auto polyline = [&](std::vector<const Json*> v, const char* style) {
    std::sort(v.begin(), v.end(), [](const Json* a, const Json* b) { return a->at("time_s") < b->at("time_s"); });
    if (v.size() < 2) return;
    s << "<polyline fill=\"none\" " << style << " points=\"";
    for (const Json* p : v)
      s << tx.at(p->at("time_s").get<double>(), x0, x1) << "," << ey.at(p->at("ao_mae").get<double>(), y1, y0) << " ";
    s << "\"/>";
  };
  if (!ref.empty()) polyline(ref, ("stroke=\"" + color[label(*ref[0])] + "\" stroke-width=\"1\"").c_str());
  polyline(front, "stroke=\"#000\" stroke-width=\"1.5\" stroke-dasharray=\"4 3\"");
  for (const Json* p : pts) {
    const double x = tx.at(p->at("time_s").get<double>(), x0, x1), y = ey.at(p->at("ao_mae").get<double>(), y1, y0);
    s << "<circle cx=\"" << x << "\" cy=\"" << y << "\" r=\"" << (p->value("pareto", false) ? 5 : 3.5) << "\" fill=\""
      << color[label(*p)] << "\" stroke=\"#000\" stroke-width=\"" << (p->value("pareto", false) ? 1 : 0)
      << "\"><title>" << html_escape(label(*p) + " (" + params_text(p->at("params")) + "): " +
                                     num(p->at("time_s").get<double>()) + " s, AO MAE " +
                                     num(p->at("ao_mae").get<double>()))
      << "</title></circle>";
  }
  double ly = y0 + 10;
  for (const auto& [name, c] : color) {
    s << "<circle cx=\"" << x1 + 16 << "\" cy=\"" << ly - 4 << "\" r=\"4\" fill=\"" << c << "\"/><text x=\"" << x1 + 26
      << "\" y=\"" << ly << "\">" << html_escape(name) << "</text>";
    ly += 16;
  }
  s << "<line x1=\"" << x1 + 8 << "\" y1=\"" << ly - 4 << "\" x2=\"" << x1 + 24 << "\" y2=\"" << ly - 4
    << "\" stroke=\"#000\" stroke-dasharray=\"4 3\"/><text x=\"" << x1 + 26 << "\" y=\"" << ly << "\">Pareto front</text>";
  s << "</svg>";
  return s.str();
}

std::string trade_advice_html(const Json& trade) {
  std::ostringstream s;
  s << "<ul class=\"advice\">";
  for (const Json& a : trade.value("advice", Json::array())) {
    s << "<li>for AO MAE &le; " << num(a["ao_mae_budget"].get<double>(), "%g") << ": ";
    if (a["use"].is_null()) {
      s << "no configuration measured reaches it";
    } else {
      const Json& u = a["use"];
      const std::string params = params_text(u["params"]);
      s << "<b>" << html_escape(u["backend"].get<std::string>() + " " + u["ao_method"].get<std::string>()) << "</b>"
        << (params.empty() ? "" : " (" + html_escape(params) + ")") << ", " << num(u["time_s"].get<double>())
        << " s, AO MAE " << num(u["ao_mae"].get<double>());
    }
    s << "</li>";
  }
  s << "</ul>";
  return s.str();
}

}  // namespace ocular::validate
