// The validation suite (scenes/validation/*.json) at a quarter of its image size, as CI
// runs it: every real-time AO method stays within the bounds measured for it (a
// regression of either backend fails), and the deliberately broken backends fail them
// in every scene: a camera shifted by 2 px fails every method, AO forced to 1 fails every
// approximation. The references are rendered once and shared by the three runs (ctest
// runs each test in its own process): --reference-cache in the build folder, whose keys
// include the ocular binary's identity, so a rebuilt ocular renders them afresh.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "tests/support/rt_test_support.h"
#include "tests/support/test_paths.h"

namespace ocular::test {
namespace {

class ValidationSuite : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = make_temp_dir("validation_suite");
    std::vector<std::string> scenes;
    for (const auto& e : std::filesystem::directory_iterator(scenes_dir() + "/validation"))
      if (e.path().extension() == ".json") scenes.push_back(e.path().string());
    std::sort(scenes.begin(), scenes.end());
    for (const std::string& s : scenes) scenes_ += " " + s;
    scene_count_ = scenes.size();
  }

  // Runs the suite with `fault`, returns the report; the exit code in *code.
  nlohmann::json run(const std::string& fault, int* code) {
    const std::string report = dir_ + "/report-" + fault;
    const std::string cache =
        (std::filesystem::path(ocular_binary()).parent_path() / "validation-ref-cache").string();
    CommandResult r = run_ocular("validate" + scenes_ + " --scale 0.25 --reference-cache " + cache + " --report " +
                                 report + " --fault " + fault);
    *code = r.exit_code;
    std::printf("%s", r.out.c_str());  // the table, for the CI log
    if (r.exit_code != 0 && r.exit_code != 5) ADD_FAILURE() << r.err;
    std::ifstream in(report + "/report.json");
    return nlohmann::json::parse(std::string(std::istreambuf_iterator<char>(in), {}), nullptr, false);
  }

  static std::string dir_, scenes_;
  static size_t scene_count_;
};
std::string ValidationSuite::dir_, ValidationSuite::scenes_;
size_t ValidationSuite::scene_count_ = 0;

TEST_F(ValidationSuite, EveryMethodWithinItsBounds) {
  REQUIRE_GL();
  int code = -1;
  const nlohmann::json rep = run("none", &code);
  ASSERT_TRUE(rep.is_object());
  EXPECT_EQ(code, 0);
  ASSERT_GE(scene_count_, 6u);
  ASSERT_EQ(rep["scenes"].size(), scene_count_);
  for (const auto& sc : rep["scenes"]) {
    // The Gaussian surface's error is the mesh's: rt draws its own mesh exactly as the
    // reference ray-traces it (float rounding), and that mesh is 1e-2 A off the level set.
    if (sc.contains("mesh_decomposition")) {
      const auto& d = sc["mesh_decomposition"];
      EXPECT_LT(d["rt_vs_ref_mesh"]["depth_mae_A"].get<double>(), 1e-4) << sc["name"];
      EXPECT_LT(d["rt_vs_ref_mesh"]["normal_mean_deg"].get<double>(), 0.01) << sc["name"];
      EXPECT_GT(d["ref_mesh_vs_exact"]["depth_mae_A"].get<double>(), 1e-3) << sc["name"];
    }
    EXPECT_TRUE(sc["reference"]["converged"].get<bool>()) << sc["name"];
    for (const auto& m : sc["methods"]) {
      EXPECT_TRUE(m["pass"].get<bool>()) << sc["name"] << " " << m["ao_method"] << ": " << m["violations"].dump();
      EXPECT_FALSE(m["bounds"].empty()) << sc["name"] << " " << m["ao_method"];
    }
  }
}

TEST_F(ValidationSuite, ShiftedCameraFailsEveryMethod) {
  REQUIRE_GL();
  int code = -1;
  const nlohmann::json rep = run("camera-shift", &code);
  ASSERT_TRUE(rep.is_object());
  EXPECT_EQ(code, 5);
  ASSERT_EQ(rep["scenes"].size(), scene_count_);
  for (const auto& sc : rep["scenes"])
    for (const auto& m : sc["methods"]) {
      EXPECT_FALSE(m["pass"].get<bool>()) << sc["name"] << " " << m["ao_method"];
      bool geometry = false;
      for (const auto& v : m["violations"])
        geometry = geometry || v["metric"] == "depth_mae_A" || v["metric"] == "normal_mean_deg";
      EXPECT_TRUE(geometry) << sc["name"] << " " << m["ao_method"] << ": " << m["violations"].dump();
    }
}

TEST_F(ValidationSuite, AoForcedToOneFailsEveryApproximation) {
  REQUIRE_GL();
  int code = -1;
  const nlohmann::json rep = run("ao-one", &code);
  ASSERT_TRUE(rep.is_object());
  EXPECT_EQ(code, 5);
  ASSERT_EQ(rep["scenes"].size(), scene_count_);
  for (const auto& sc : rep["scenes"])
    for (const auto& m : sc["methods"]) {
      if (m["ao_method"] == "none") {
        EXPECT_TRUE(m["pass"].get<bool>()) << sc["name"];  // none is AO = 1: the fault changes nothing
        continue;
      }
      EXPECT_FALSE(m["pass"].get<bool>()) << sc["name"] << " " << m["ao_method"];
      bool ao = false;
      for (const auto& v : m["violations"]) ao = ao || v["metric"].get<std::string>().rfind("ao_", 0) == 0;
      EXPECT_TRUE(ao) << sc["name"] << " " << m["ao_method"] << ": " << m["violations"].dump();
    }
}

}  // namespace
}  // namespace ocular::test
