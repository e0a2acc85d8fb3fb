// Hostile scene text: recursion bounded by the input's depth, messages that never echo
// a whole value, a "did you mean" that costs O(length), directions of any magnitude.
#include <gtest/gtest.h>

#include <string>

#include "common/base/error.h"
#include "common/scene/scene_json.h"
#include "common/scene/strict_json.h"

namespace ocular {
namespace {

std::string error_of(const std::string& text) {
  try {
    parse_scene_json(text, "scene.json", "/tmp");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

const std::string kStructures = R"({"structures": ["a.pdb"])";  // no closing brace

TEST(HostileJson, NestingIsRefusedWhileParsing) {
  // 70,000 levels used to crash (a recursive dump in the message) with nothing printed.
  for (const std::string& open : {std::string("["), std::string(R"({"a":)")}) {
    const std::string close = open == "[" ? "]" : "}";
    std::string text = R"({"structures": ["a.pdb"], "camera": )";
    for (int i = 0; i < 70000; ++i) text += open;
    text += "1";
    for (int i = 0; i < 70000; ++i) text += close;
    text += "}";
    const std::string e = error_of(text);
    EXPECT_NE(e.find("scene.json: $.camera"), std::string::npos) << e.substr(0, 200);
    EXPECT_NE(e.find("nested deeper than 64 levels"), std::string::npos) << e.substr(0, 200);
    EXPECT_LT(e.size(), 200u);
  }
  // 64 levels are fine (then the schema speaks).
  std::string ok = R"({"structures": ["a.pdb"], "camera": )";
  for (int i = 0; i < 62; ++i) ok += "[";
  for (int i = 0; i < 62; ++i) ok += "]";
  EXPECT_NE(error_of(ok + "}").find("$.camera: expected an object, got an array of 1 value"), std::string::npos)
      << error_of(ok + "}");
}

TEST(HostileJson, DescribeNeverDumpsAContainer) {
  strict_json::Json big = strict_json::Json::array();
  for (int i = 0; i < 100000; ++i) big.push_back(i);
  EXPECT_EQ(strict_json::describe(big), "an array of 100000 values");
  EXPECT_EQ(strict_json::describe(strict_json::Json::parse("[1,2]")), "[1,2]");
  EXPECT_EQ(strict_json::describe(strict_json::Json::parse(R"({"a": [1]})")), "an object of 1 key");
  EXPECT_EQ(strict_json::describe(std::string(1000, 'x')), "\"" + std::string(34, 'x') + "...\"");
}

TEST(HostileJson, AHugeUnknownKeyIsNeitherEchoedNorCompared) {
  // A 20 MB key used to make the suggester allocate ~160 bytes per byte (gigabytes).
  const std::string key(20'000'000, 'k');
  const std::string e = error_of(kStructures + R"(, ")" + key + R"(": 1})");
  EXPECT_NE(e.find("unknown key"), std::string::npos);
  EXPECT_LT(e.size(), 400u);
  EXPECT_EQ(strict_json::nearest(key, {"structures", "camera"}), "");
  EXPECT_EQ(strict_json::nearest("camrea", {"structures", "camera"}), "camera");
  EXPECT_EQ(strict_json::edit_distance("camrea", "camera"), 1u);
  EXPECT_EQ(strict_json::edit_distance("kitten", "sitting"), 3u);
}

TEST(HostileJson, HugeDirectionsAreDirections) {
  // Perpendicular vectors of 1e308 used to be called parallel (their length overflowed).
  Scene s = parse_scene_json(R"({"structures": ["a.pdb"], "camera": {"view_direction": [1e308, 0, 0],
                                 "up": [0, 1e308, 0]}, "lights": [{"direction": [1e308, 1e308, 1e308]}]})",
                             "scene.json", "/tmp");
  EXPECT_TRUE(std::isfinite(length(s.lights[0].direction)));
  EXPECT_NEAR(length(s.lights[0].direction), 1.0, 1e-12);
  EXPECT_NE(error_of(R"({"structures": ["a.pdb"], "camera": {"view_direction": [0, 0, 1e308], "up": [0, 0, -1e300]}})")
                .find("$.camera.up: \"up\" is parallel"),
            std::string::npos);
}

TEST(HostileJson, NumbersThatUsedToGiveSilentlyWrongImagesHaveRanges) {
  const std::pair<const char*, const char*> cases[] = {
      {R"(, "lights": [{"intensity": 1e308}])", "$.lights[0].intensity: must be in [0, 1000]"},
      {R"(, "representations": [{"type": "sticks", "stick_radius_A": 1e30}])", "stick_radius_A: must be in (0, 10] A"},
      {R"(, "representations": [{"type": "gaussian", "isovalue": 1e6}])", "isovalue: must be at most 100"},
      {R"(, "representations": [{"type": "gaussian", "grid_spacing_A": 1e300}])", "grid_spacing_A: must be in (0, 10]"},
      {R"(, "representations": [{"type": "spacefill", "radius_scale": 1e300}])", "radius_scale: must be in (0, 10]"},
      {R"(, "camera": {"fov_deg": 1e-300})", "$.camera.fov_deg: must be in [0.01, 179] degrees"},
      {R"(, "camera": {"margin": 1e300})", "$.camera.margin: must be in [0.01, 100]"},
      {R"(, "ao": {"volume_resolution": 1024})", "$.ao.volume_resolution: must be an integer in 1..512"},
      {R"(, "ao": {"ssao_blur_px": 64})", "$.ao.ssao_blur_px: must be an integer in 0..32"},
      {R"(, "camera": {"auto_frame": false, "eye": [1e300, 0, 0]})", "$.camera.eye[0]: must be within"},
      {R"(, "representations": [{"type": "spacefill", "selection": "(protein"}])",
       "$.representations[0].selection: selection \"(protein\""},
  };
  for (const auto& [extra, words] : cases) {
    const std::string e = error_of(kStructures + extra + "}");
    EXPECT_NE(e.find(words), std::string::npos) << extra << " -> " << e;
    EXPECT_EQ(e.rfind("scene.json: $.", 0), 0u) << e;
  }
}

}  // namespace
}  // namespace ocular
