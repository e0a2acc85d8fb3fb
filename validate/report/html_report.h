// The HTML page of a validation run (DIR/index.html): one self-contained file, viewable
// offline (images are PNG data URIs, charts inline SVG, no scripts, nothing fetched).
// Per scene: the metric table with the bounds and their verdict; the AOVs side by side
// (a row per AOV: color, AO, depth, normals; the reference, then every AO method); per
// method the difference heat maps with color bars (AO signed error, |depth| error,
// normal angle, coverage, ꟻLIP) and the AO error histogram; the parameters of the runs.
// The numbers come from report.json, which this page only presents.
#pragma once
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace ocular::validate {

// A color bar under a heat map: the colormap over [lo, hi] with `unit`.
struct ColorBar {
  enum Kind { None, Sequential, Diverging } kind = None;
  double lo = 0, hi = 1;
  std::string unit;
};

struct HtmlFigure {
  std::string caption;
  std::string data_uri;  // validate/report/png_data_uri.h
  ColorBar bar;
};

// Counts of the AO error d = AO_rt − AO_ref over the compared pixels: `counts` equal
// bins over [lo, hi), `below` / `above` outside it.
struct Histogram {
  double lo = -0.5, hi = 0.5;
  std::vector<size_t> counts;
  size_t below = 0, above = 0;
};

struct HtmlMethod {
  std::vector<HtmlFigure> images;     // in the order of HtmlScene::reference
  std::vector<HtmlFigure> heat_maps;  // differences
  Histogram ao_error;
};

struct HtmlScene {
  std::vector<HtmlFigure> reference;  // the reference's AOVs, in the order of HtmlMethod::images
  std::vector<HtmlMethod> methods;    // in the order of report["scenes"][i]["methods"]
};

// `report`: the report.json document (docs/report-format.md); `scenes` parallel to
// report["scenes"]. Throws InputError when they do not match.
std::string html_report(const nlohmann::json& report, const std::vector<HtmlScene>& scenes);

// Histogram of the finite values of `v` (NaN = not compared).
Histogram histogram(const std::vector<float>& v, double lo, double hi, int bins);

// "&<>\"'" escaped for HTML text and attribute values.
std::string html_escape(const std::string& s);

// `v` printed with a printf format ("%.4g"), for the page's tables and plots.
std::string html_number(double v, const char* format = "%.4g");

}  // namespace ocular::validate
