// The "expect" bounds of a scene checked against a method's metrics.
#include "validate/metrics/expectations.h"

#include <gtest/gtest.h>

#include <cmath>

namespace ocular::validate {
namespace {

MetricBound bound(const std::string& method, const std::string& metric, double lo, double hi) {
  MetricBound b;
  b.method = method;
  b.metric = metric;
  b.min = lo;
  b.max = hi;
  b.where = "$.validate.expect." + method + "." + metric;
  return b;
}

TEST(Expectations, HoldAndViolate) {
  const nlohmann::json m = {{"ao_mae", 0.12}, {"coverage_iou", 0.999}, {"ao_pearson", nullptr}};
  const std::vector<MetricBound> bounds = {bound("all", "coverage_iou", 0.99, HUGE_VAL),
                                           bound("object", "ao_mae", -HUGE_VAL, 0.13),
                                           bound("screen", "ao_mae", -HUGE_VAL, 0.10)};
  EXPECT_TRUE(check_expectations(m, AoMethod::Object, bounds).empty());
  const auto v = check_expectations(m, AoMethod::Screen, bounds);
  ASSERT_EQ(v.size(), 1u);
  EXPECT_EQ(v[0].metric, "ao_mae");
  EXPECT_EQ(v[0].message, "ao_mae = 0.12 > max 0.1 ($.validate.expect.screen.ao_mae)");
  // "all" applies to every method; a min bound.
  const auto w = check_expectations(m, AoMethod::None, {bound("all", "coverage_iou", 0.9995, HUGE_VAL)});
  ASSERT_EQ(w.size(), 1u);
  EXPECT_EQ(w[0].message, "coverage_iou = 0.999 < min 0.9995 ($.validate.expect.all.coverage_iou)");
  // Bounds are inclusive.
  EXPECT_TRUE(check_expectations(m, AoMethod::Object, {bound("all", "ao_mae", 0.12, 0.12)}).empty());
}

TEST(Expectations, NullOrMissingMetricViolates) {
  const nlohmann::json m = {{"ao_pearson", nullptr}};
  for (const char* metric : {"ao_pearson", "ssim"}) {
    const auto v = check_expectations(m, AoMethod::Object, {bound("all", metric, 0.5, HUGE_VAL)});
    ASSERT_EQ(v.size(), 1u) << metric;
    EXPECT_NE(v[0].message.find("not available"), std::string::npos) << v[0].message;
  }
  // A NaN never passes a bound either (metrics_to_json writes null, but be safe).
  const nlohmann::json n = {{"ao_mae", std::nan("")}};
  EXPECT_EQ(check_expectations(n, AoMethod::Object, {bound("all", "ao_mae", -HUGE_VAL, 1)}).size(), 1u);
}

TEST(Expectations, BoundsJson) {
  const std::vector<MetricBound> bounds = {bound("all", "ao_mae", -HUGE_VAL, 0.2), bound("object", "ao_mae", 0.0, 0.1),
                                           bound("screen", "ssim", 0.9, HUGE_VAL)};
  const nlohmann::json j = bounds_to_json(AoMethod::Object, bounds);
  ASSERT_TRUE(j["ao_mae"].is_array());
  EXPECT_EQ(j["ao_mae"][0]["max"], 0.2);
  EXPECT_FALSE(j["ao_mae"][0].contains("min"));
  EXPECT_EQ(j["ao_mae"][1]["min"], 0.0);
  EXPECT_EQ(j["ao_mae"][1]["from"], "$.validate.expect.object.ao_mae");
  EXPECT_FALSE(j.contains("ssim"));
  EXPECT_EQ(bounds_to_json(AoMethod::Screen, bounds)["ssim"]["min"], 0.9);
}

}  // namespace
}  // namespace ocular::validate
