// html_scene_to_json / html_scene_from_json (validate/report/html_scene_json.h): lossless
// both ways (what MPI ranks send rank 0), and JSON of another shape refused.
#include <gtest/gtest.h>

#include "common/base/error.h"
#include "validate/report/html_scene_json.h"

namespace ocular::validate {
namespace {

TEST(HtmlSceneJson, RoundTripIsLossless) {
  HtmlScene s;
  s.reference.push_back({"color", "data:image/png;base64,AAAA", {}});
  HtmlMethod m;
  m.images.push_back({"AO", "data:image/png;base64,BBBB", {ColorBar::Sequential, 0, 1, ""}});
  m.heat_maps.push_back({"AO error", "data:image/png;base64,CCCC", {ColorBar::Diverging, -0.5, 0.5, "AO"}});
  m.ao_error.counts = {1, 2, 3, 0, 7};
  m.ao_error.below = 4;
  m.ao_error.above = 5;
  m.ao_error.lo = -0.25;
  s.methods.push_back(m);
  s.methods.push_back(HtmlMethod{});
  const HtmlScene t = html_scene_from_json(nlohmann::json::parse(html_scene_to_json(s).dump()));
  ASSERT_EQ(t.reference.size(), 1u);
  EXPECT_EQ(t.reference[0].data_uri, "data:image/png;base64,AAAA");
  ASSERT_EQ(t.methods.size(), 2u);
  const HtmlMethod& u = t.methods[0];
  EXPECT_EQ(u.images[0].caption, "AO");
  EXPECT_EQ(u.heat_maps[0].bar.kind, ColorBar::Diverging);
  EXPECT_EQ(u.heat_maps[0].bar.lo, -0.5);
  EXPECT_EQ(u.heat_maps[0].bar.unit, "AO");
  EXPECT_EQ(u.ao_error.counts, (std::vector<size_t>{1, 2, 3, 0, 7}));
  EXPECT_EQ(u.ao_error.below, 4u);
  EXPECT_EQ(u.ao_error.above, 5u);
  EXPECT_EQ(u.ao_error.lo, -0.25);
  EXPECT_TRUE(t.methods[1].images.empty());
  EXPECT_EQ(html_scene_to_json(t), html_scene_to_json(s));
  EXPECT_THROW(html_scene_from_json(nlohmann::json{{"reference", 3}}), InputError);
  nlohmann::json bad = html_scene_to_json(s);
  bad["methods"][0]["heat_maps"][0]["bar"]["kind"] = 9;
  EXPECT_THROW(html_scene_from_json(bad), InputError);
}

}  // namespace
}  // namespace ocular::validate
