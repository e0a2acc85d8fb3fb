// The speed/accuracy trade of a scene as an SVG scatter plot for the HTML report: frame
// time (s, log scale) against AO MAE (log scale), one color per method (the reference's
// growing sample counts joined as a curve), the Pareto front drawn through the points no
// other beats in both, each point's parameters in its tooltip; and the advice as sentences
// ("for AO MAE <= 0.05: rt object, volume_resolution 16, 0.012 s"). Input: report.json's
// "trade" (validate/trade_sweep.h).
#pragma once
#include <string>

#include <nlohmann/json.hpp>

namespace ocular::validate {

std::string trade_svg(const nlohmann::json& trade);
std::string trade_advice_html(const nlohmann::json& trade);

}  // namespace ocular::validate
