// The Pareto front and the advice of the speed/accuracy trade, and its SVG plot.
#include <gtest/gtest.h>

#include <string>

#include <nlohmann/json.hpp>

#include "validate/report/trade_plot.h"
#include "validate/trade_sweep.h"

namespace ocular::validate {
namespace {

using Json = nlohmann::json;

Json point(const char* backend, const char* method, double t, double e) {
  return {{"backend", backend}, {"ao_method", method}, {"params", {{"k", t}}}, {"time_s", t}, {"ao_mae", e}};
}

TEST(Trade, ParetoFrontAndFastestWithinEachBudget) {
  Json pts = Json::array({point("rt", "object", 0.01, 0.12), point("rt", "object", 0.02, 0.08),
                          point("rt", "screen", 0.03, 0.10),  // dominated by the 0.02 s / 0.08 point
                          point("ref", "ray", 0.5, 0.03), point("ref", "ray", 1.0, 0.015),
                          point("rt", "none", 0.005, 0.3)});
  pts.push_back({{"backend", "rt"}, {"ao_method", "x"}, {"params", Json::object()}, {"time_s", 0.001}, {"ao_mae", nullptr}});
  const Json advice = pareto_and_advice(pts, {0.1, 0.05, 0.02, 0.01});
  const bool expected[] = {true, true, false, true, true, true, false};
  for (size_t i = 0; i < pts.size(); ++i) EXPECT_EQ(pts[i]["pareto"].get<bool>(), expected[i]) << i;
  ASSERT_EQ(advice.size(), 4u);
  EXPECT_EQ(advice[0]["use"]["time_s"], 0.02);  // <= 0.1: the 0.08 object setting
  EXPECT_EQ(advice[1]["use"]["time_s"], 0.5);   // <= 0.05: the reference at 0.5 s
  EXPECT_EQ(advice[2]["use"]["time_s"], 1.0);
  EXPECT_TRUE(advice[3]["use"].is_null());      // nothing reaches 0.01

  const Json trade = {{"points", pts}, {"advice", advice}};
  const std::string svg = trade_svg(trade);
  EXPECT_EQ(svg.rfind("<svg class=\"trade\"", 0), 0u);
  size_t circles = 0;
  for (size_t at = svg.find("<circle"); at != std::string::npos; at = svg.find("<circle", at + 1)) ++circles;
  EXPECT_EQ(circles, 6u + 4u);  // the usable points and one legend mark per method
  EXPECT_NE(svg.find("Pareto front"), std::string::npos);
  EXPECT_NE(svg.find("frame time (s"), std::string::npos);
  const std::string html = trade_advice_html(trade);
  EXPECT_NE(html.find("for AO MAE &le; 0.05: <b>ref ray</b>"), std::string::npos) << html;
  EXPECT_NE(html.find("no configuration measured reaches it"), std::string::npos);
  EXPECT_EQ(trade_svg(Json::object()).find("<svg"), std::string::npos);
}

}  // namespace
}  // namespace ocular::validate
