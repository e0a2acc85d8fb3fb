// Line plots as standalone SVG: one panel per series, stacked, sharing the x axis (e.g.
// a trajectory's area, volume and RMSD against time), with ticks at 1-2-5 steps, the
// units in the axis labels, and each point's value in a tooltip. Plain text, no library.
#pragma once
#include <string>
#include <vector>

namespace ocular {

struct PlotSeries {
  std::string label;        // "SES area (A^2)": the y axis label, units included
  std::vector<double> y;    // one per x; must be finite
};

// `x`: increasing values (e.g. time in ps); every series has x.size() values. InputError
// for empty or mismatched input or non-finite values.
std::string svg_line_plot(const std::string& title, const std::string& x_label, const std::vector<double>& x,
                          const std::vector<PlotSeries>& series);

}  // namespace ocular
