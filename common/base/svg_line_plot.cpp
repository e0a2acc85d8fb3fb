#include "common/base/svg_line_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "common/base/error.h"

namespace ocular {

namespace {

std::string escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else if (c == '&') out += "&amp;";
    else if (c == '"') out += "&quot;";
    else out += c;
  }
  return out;
}

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

// Ticks at 1, 2 or 5 times a power of ten, about `want` of them over [lo, hi].
std::vector<double> ticks(double lo, double hi, int want) {
  std::vector<double> out;
  const double span = hi - lo;
  if (!(span > 0)) return {lo};
  const double raw = span / want, p = std::pow(10.0, std::floor(std::log10(raw)));
  double step = p;
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * p >= raw) {
      step = m * p;
      break;
    }
  for (double t = std::ceil(lo / step) * step; t <= hi + 1e-9 * span; t += step) out.push_back(std::fabs(t) < 1e-12 * step ? 0 : t);
  return out;
}

void range_of(const std::vector<double>& v, double* lo, double* hi) {
  *lo = *std::min_element(v.begin(), v.end());
  *hi = *std::max_element(v.begin(), v.end());
  if (!(*hi > *lo)) {  // a flat series: a band around it
    const double pad = std::max(std::fabs(*lo) * 0.01, 1e-9);
    *lo -= pad;
    *hi += pad;
  } else {
    const double pad = 0.05 * (*hi - *lo);
    *lo -= pad;
    *hi += pad;
  }
}

}  // namespace

std::string svg_line_plot(const std::string& title, const std::string& x_label, const std::vector<double>& x,
                          const std::vector<PlotSeries>& series) {
  if (x.empty() || series.empty()) throw InputError("plot: no points to plot");
  for (double v : x)
    if (!std::isfinite(v)) throw InputError("plot: an x value is not finite");
  for (const PlotSeries& s : series) {
    if (s.y.size() != x.size()) throw InputError("plot: series '" + s.label + "' has not one value an x");
    for (double v : s.y)
      if (!std::isfinite(v)) throw InputError("plot: series '" + s.label + "' has a value that is not finite");
  }
  const double W = 720, panel_h = 180, left = 90, right = 20, top = 40, gap = 40, bottom = 50;
  const double H = top + double(series.size()) * (panel_h + gap) - gap + bottom;
  double x0, x1;
  range_of(x, &x0, &x1);
  if (x.size() == 1) {
    x0 = x[0] - 1;
    x1 = x[0] + 1;
  }
  auto X = [&](double v) { return left + (v - x0) / (x1 - x0) * (W - left - right); };
  std::string svg = "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + num(W) + "\" height=\"" + num(H) +
                    "\" viewBox=\"0 0 " + num(W) + " " + num(H) + "\" font-family=\"sans-serif\" font-size=\"12\">\n";
  svg += "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  svg += "<text x=\"" + num(W / 2) + "\" y=\"22\" text-anchor=\"middle\" font-size=\"15\">" + escape(title) + "</text>\n";
  static const char* const kColors[] = {"#4e79a7", "#e15759", "#59a14f", "#f28e2b", "#76b7b2", "#b07aa1"};
  for (size_t k = 0; k < series.size(); ++k) {
    const PlotSeries& s = series[k];
    const double py0 = top + double(k) * (panel_h + gap), py1 = py0 + panel_h;
    double y0, y1;
    range_of(s.y, &y0, &y1);
    auto Y = [&](double v) { return py1 - (v - y0) / (y1 - y0) * panel_h; };
    svg += "<rect x=\"" + num(left) + "\" y=\"" + num(py0) + "\" width=\"" + num(W - left - right) + "\" height=\"" +
           num(panel_h) + "\" fill=\"none\" stroke=\"#888\"/>\n";
    for (double t : ticks(y0, y1, 4)) {
      svg += "<line x1=\"" + num(left - 4) + "\" x2=\"" + num(W - right) + "\" y1=\"" + num(Y(t)) + "\" y2=\"" +
             num(Y(t)) + "\" stroke=\"#eee\"/>\n";
      svg += "<text x=\"" + num(left - 6) + "\" y=\"" + num(Y(t) + 4) + "\" text-anchor=\"end\">" + num(t) + "</text>\n";
    }
    for (double t : ticks(x0, x1, 8))
      svg += "<line x1=\"" + num(X(t)) + "\" x2=\"" + num(X(t)) + "\" y1=\"" + num(py1) + "\" y2=\"" + num(py1 + 4) +
             "\" stroke=\"#888\"/>\n";
    svg += "<text transform=\"translate(16," + num((py0 + py1) / 2) + ") rotate(-90)\" text-anchor=\"middle\">" +
           escape(s.label) + "</text>\n";
    const char* color = kColors[k % 6];
    svg += "<polyline fill=\"none\" stroke=\"" + std::string(color) + "\" stroke-width=\"1.5\" points=\"";
    for (size_t i = 0; i < x.size(); ++i) svg += (i ? " " : "") + num(X(x[i])) + "," + num(Y(s.y[i]));
    svg += "\"/>\n";
    for (size_t i = 0; i < x.size(); ++i)
      svg += "<circle cx=\"" + num(X(x[i])) + "\" cy=\"" + num(Y(s.y[i])) + "\" r=\"2.5\" fill=\"" + color +
             "\"><title>" + escape(x_label) + " " + num(x[i]) + ": " + num(s.y[i]) + "</title></circle>\n";
  }
  const double axis_y = top + double(series.size()) * (panel_h + gap) - gap;
  for (double t : ticks(x0, x1, 8))
    svg += "<text x=\"" + num(X(t)) + "\" y=\"" + num(axis_y + 18) + "\" text-anchor=\"middle\">" + num(t) + "</text>\n";
  svg += "<text x=\"" + num((left + W - right) / 2) + "\" y=\"" + num(axis_y + 38) + "\" text-anchor=\"middle\">" +
         escape(x_label) + "</text>\n";
  svg += "</svg>\n";
  return svg;
}

}  // namespace ocular
