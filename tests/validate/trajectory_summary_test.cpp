// summarize_trajectory (validate/report/trajectory_summary.h) on hand-made frame entries:
// means, extremes and their frames per method and metric; nulls skipped and counted; a
// failing frame fails the run; bad input refused; the HTML section has its table and plot.
#include <gtest/gtest.h>

#include "common/base/error.h"
#include "validate/report/trajectory_summary.h"

namespace ocular::validate {
namespace {

using Json = nlohmann::json;

Json frame(int k, double mae, Json iou, bool pass = true) {
  return {{"frame", k},
          {"pass", pass},
          {"methods", {{{"ao_method", "object"}, {"metrics", {{"ao_mae", mae}, {"coverage_iou", iou}}}},
                       {{"ao_method", "none"}, {"metrics", {{"ao_mae", 2 * mae}, {"ao_pearson", nullptr}}}}}}};
}

TEST(TrajectorySummary, MeansExtremesAndTheirFrames) {
  const Json frames = {frame(0, 0.1, 1.0), frame(5, 0.3, nullptr), frame(10, 0.2, 0.98)};
  const Json s = summarize_trajectory(frames);
  EXPECT_EQ(s["frames"], 3);
  EXPECT_TRUE(s["pass"].get<bool>());
  const Json& mae = s["methods"]["object"]["ao_mae"];
  EXPECT_NEAR(mae["mean"].get<double>(), 0.2, 1e-15);
  EXPECT_EQ(mae["min"], 0.1);
  EXPECT_EQ(mae["frame_min"], 0);
  EXPECT_EQ(mae["max"], 0.3);
  EXPECT_EQ(mae["frame_max"], 5);
  const Json& iou = s["methods"]["object"]["coverage_iou"];
  EXPECT_EQ(iou["frames"], 2);  // null in frame 5
  EXPECT_NEAR(iou["mean"].get<double>(), 0.99, 1e-15);
  EXPECT_EQ(iou["frame_min"], 10);
  EXPECT_NEAR(s["methods"]["none"]["ao_mae"]["mean"].get<double>(), 0.4, 1e-15);
  EXPECT_FALSE(s["methods"]["none"].contains("ao_pearson"));  // null in every frame
  EXPECT_FALSE(summarize_trajectory(Json{frame(0, 0.1, 1.0), frame(1, 0.1, 1.0, false)})["pass"].get<bool>());
  EXPECT_THROW(summarize_trajectory(Json::array()), InputError);
  EXPECT_THROW(summarize_trajectory(Json{{{"pass", true}, {"methods", Json::array()}}}), InputError);

  const Json t = {{"name", "adk"}, {"trajectory", "adk.xtc"}, {"summary", s}};
  const std::string html = trajectory_html(t, frames);
  EXPECT_NE(html.find("adk: 3 frames of adk.xtc"), std::string::npos);
  EXPECT_NE(html.find("0.2 [0.1 @0, 0.3 @5]"), std::string::npos) << html;
  // Plotted: both methods' AO error (complete); object's IoU has a null, so it is not.
  EXPECT_NE(html.find("object ao_mae"), std::string::npos);
  EXPECT_NE(html.find("none ao_mae"), std::string::npos);
  EXPECT_EQ(html.find("object coverage_iou"), std::string::npos);
}

}  // namespace
}  // namespace ocular::validate
