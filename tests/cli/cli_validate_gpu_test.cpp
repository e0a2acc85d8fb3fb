// `ocular validate`: report.json schema and index.html on a small scene, the scene's
// bounds (exit 5, each violation named), the deliberately broken backends (camera shift,
// AO forced to 1) failing them, structure files in place of scenes, and bad input.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <string>

#include <nlohmann/json.hpp>

#include "tests/support/rt_test_support.h"
#include "tests/support/test_paths.h"

namespace ocular::test {
namespace {

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// Bounds measured on this scene at this size (rt object AO: ao_mae 0.10-0.13, Pearson
// 0.8-0.9; geometry agrees to 1e-5 A), with room for noise of the small reference.
std::string scene_json(const std::string& name, const std::string& object_expect) {
  return R"({"structures": [")" + scenes_dir() + R"(/structures/1crn.pdb"],
  "image": {"width": 96, "height": 72},
  "validate": {"name": ")" + name + R"(", "ao_methods": ["object", "none"],
    "reference": {"target_error": 0.04, "max_spp": 64, "ao_rays_per_sample": 8},
    "expect": {"all": {"coverage_iou": {"min": 0.999}, "depth_mae_A": {"max": 0.001},
                       "normal_mean_deg": {"max": 0.05}},
               "object": )" + object_expect + R"(,
               "none": {"ao_mae": {"min": 0.15, "max": 0.4}}}}})";
}

class CliValidate : public ::testing::Test {
 protected:
  void SetUp() override {
    REQUIRE_GL();
    dir_ = make_temp_dir("cli_validate");
    write_file(dir_ + "/ok.json", scene_json("small", R"({"ao_mae": {"max": 0.2}, "ao_pearson": {"min": 0.6}})"));
    write_file(dir_ + "/tight.json", scene_json("tight", R"({"ao_mae": {"max": 0.001}})"));
  }
  std::string dir_;
};

TEST_F(CliValidate, ReportSchemaAndPage) {
  CommandResult r = run_ocular("validate ok.json --report out", dir_);
  ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
  EXPECT_NE(r.out.find("small"), std::string::npos);
  const nlohmann::json rep = nlohmann::json::parse(read_text(dir_ + "/out/report.json"));
  EXPECT_TRUE(rep["pass"].get<bool>());
  ASSERT_EQ(rep["scenes"].size(), 1u);
  const nlohmann::json& sc = rep["scenes"][0];
  EXPECT_EQ(sc["name"], "small");
  EXPECT_TRUE(sc["pass"].get<bool>());
  EXPECT_EQ(sc["image"]["width"], 96);
  EXPECT_LE(sc["reference"]["max_spp_taken"].get<int>(), 64);
  ASSERT_EQ(sc["methods"].size(), 2u);
  EXPECT_EQ(sc["methods"][0]["ao_method"], "object");
  EXPECT_EQ(sc["methods"][1]["ao_method"], "none");
  // The keys the issue spells out, and every other metric name, are all there.
  for (const auto& m : sc["methods"]) {
    EXPECT_TRUE(m["pass"].get<bool>());
    EXPECT_TRUE(m["violations"].empty());
    for (const char* k : {"coverage_iou", "depth_mae_A", "depth_max_A", "normal_mean_deg", "normal_p99_deg", "ao_mae",
                          "ao_rmse", "ao_bias", "ao_pearson", "ao_z_reject_fraction", "psnr_db", "ssim", "flip_mean",
                          "time_ref_s", "time_rt_s", "time_ratio", "only_in_ref_px", "only_in_test_px"})
      EXPECT_TRUE(m["metrics"].contains(k)) << k;
    EXPECT_GT(m["metrics"]["time_rt_s"].get<double>(), 0.0);
    EXPECT_EQ(m["metrics"]["coverage_iou"].get<double>(), 1.0);
  }
  EXPECT_TRUE(sc["methods"][1]["metrics"]["ao_pearson"].is_null());  // AO = 1: no variance
  EXPECT_EQ(sc["methods"][0]["bounds"]["ao_mae"]["max"], 0.2);
  ASSERT_EQ(sc["areas"].size(), 1u);  // one spacefill representation: its exact van der Waals area
  EXPECT_EQ(sc["areas"][0]["surface"], "vdw");
  EXPECT_EQ(sc["areas"][0]["atoms"], 327);
  EXPECT_GT(sc["areas"][0]["exact_A2"].get<double>(), 4000.0);
  EXPECT_FALSE(sc["reference"]["cached"].get<bool>());
  const std::string html = read_text(dir_ + "/out/index.html");
  EXPECT_NE(html.find("data:image/png;base64,"), std::string::npos);
  EXPECT_EQ(html.find("http://"), std::string::npos);
  EXPECT_EQ(html.find("https://"), std::string::npos);
  EXPECT_NE(html.find("AO error"), std::string::npos);
  EXPECT_NE(html.find("<svg class=\"hist\""), std::string::npos);
  EXPECT_NE(html.find("Surface areas"), std::string::npos);
}

TEST_F(CliValidate, ReferenceCacheReusesTheSameReference) {
  ASSERT_EQ(run_ocular("validate ok.json --reference-cache refs --report a -q --no-peer", dir_).exit_code, 0);
  ASSERT_EQ(run_ocular("validate ok.json --reference-cache refs --report b -q --no-peer", dir_).exit_code, 0);
  const nlohmann::json a = nlohmann::json::parse(read_text(dir_ + "/a/report.json"));
  const nlohmann::json b = nlohmann::json::parse(read_text(dir_ + "/b/report.json"));
  EXPECT_FALSE(a["scenes"][0]["reference"]["cached"].get<bool>());
  EXPECT_TRUE(b["scenes"][0]["reference"]["cached"].get<bool>());
  // The same reference: the same metrics, bit for bit (timings aside).
  for (const char* k : {"ao_mae", "ao_bias", "depth_mae_A", "ssim", "flip_mean"})
    EXPECT_EQ(a["scenes"][0]["methods"][0]["metrics"][k], b["scenes"][0]["methods"][0]["metrics"][k]) << k;
  // A different reference setting is a different entry.
  ASSERT_EQ(run_ocular("validate ok.json --reference-cache refs --seed 9 --report c -q --no-peer", dir_).exit_code, 0);
  const nlohmann::json c = nlohmann::json::parse(read_text(dir_ + "/c/report.json"));
  EXPECT_FALSE(c["scenes"][0]["reference"]["cached"].get<bool>());
}

TEST_F(CliValidate, ViolatedBoundIsNamedAndFails) {
  CommandResult r = run_ocular("validate tight.json ok.json --report out -q", dir_);
  EXPECT_EQ(r.exit_code, 5) << r.err;
  EXPECT_NE(r.err.find("ocular: validate: FAIL tight object: ao_mae = "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("> max 0.001 ($.validate.expect.object.ao_mae)"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("FAIL small"), std::string::npos) << r.err;
  const nlohmann::json rep = nlohmann::json::parse(read_text(dir_ + "/out/report.json"));
  EXPECT_FALSE(rep["pass"].get<bool>());
  EXPECT_FALSE(rep["scenes"][0]["pass"].get<bool>());
  EXPECT_TRUE(rep["scenes"][1]["pass"].get<bool>());
  EXPECT_EQ(rep["scenes"][0]["methods"][0]["violations"][0]["metric"], "ao_mae");
}

TEST_F(CliValidate, ShiftedCameraFails) {
  CommandResult r = run_ocular("validate ok.json --fault camera-shift -q", dir_);
  EXPECT_EQ(r.exit_code, 5) << r.err;
  // Both methods fail on geometry, which a shifted camera breaks.
  EXPECT_NE(r.err.find("FAIL small object: depth_mae_A"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("FAIL small none: depth_mae_A"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("normal_mean_deg"), std::string::npos) << r.err;
}

TEST_F(CliValidate, AoForcedToOneFails) {
  CommandResult r = run_ocular("validate ok.json --fault ao-one -q", dir_);
  EXPECT_EQ(r.exit_code, 5) << r.err;
  EXPECT_NE(r.err.find("FAIL small object: ao_mae"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("FAIL small object: ao_pearson is not available"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("FAIL small none"), std::string::npos) << r.err;  // none is AO = 1 anyway
}

TEST_F(CliValidate, StructureFileAndMethodFilter) {
  CommandResult r = run_ocular("validate " + scenes_dir() + "/structures/1crn.pdb --scale 0.1 --max-spp 4 "
                               "--methods none,screen --report s",
                               dir_);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json rep = nlohmann::json::parse(read_text(dir_ + "/s/report.json"));
  EXPECT_EQ(rep["scenes"][0]["name"], "1crn");
  ASSERT_EQ(rep["scenes"][0]["methods"].size(), 2u);
  EXPECT_EQ(rep["scenes"][0]["methods"][0]["ao_method"], "screen");  // the scene's order
  EXPECT_EQ(rep["scenes"][0]["image"]["width"], 80);                  // 800 x 0.1
}

TEST_F(CliValidate, BadInput) {
  CommandResult r = run_ocular("validate missing.json", dir_);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("missing.json"), std::string::npos) << r.err;
  r = run_ocular("validate ok.json --fault wobble", dir_);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("--fault 'wobble'"), std::string::npos) << r.err;
  r = run_ocular("validate ok.json --methods ray", dir_);
  EXPECT_EQ(r.exit_code, 1);
  r = run_ocular("validate ok.json --methods screen --report nothing", dir_);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("none of the requested AO methods"), std::string::npos) << r.err;
  EXPECT_FALSE(file_exists(dir_ + "/nothing/report.json"));  // no partial report
  write_file(dir_ + "/bad.json", R"({"structures": ["x.pdb"], "validate": {"expect": {"all": {"ao_mea": {"max": 1}}}}})");
  r = run_ocular("validate ok.json bad.json --report early", dir_);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("did you mean \"ao_mae\""), std::string::npos) << r.err;
  EXPECT_FALSE(file_exists(dir_ + "/early/report.json"));  // checked before rendering anything
  EXPECT_EQ(run_ocular("validate", dir_).exit_code, 2);
}

// --trade: every method across its parameters and the reference at growing spp, timed and
// compared with the converged reference; the Pareto front, the advice, the plot.
TEST_F(CliValidate, TradeMeasuresEveryParameterAndPlotsIt) {
  CommandResult r = run_ocular("validate ok.json --trade --no-areas --report out -q", dir_);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json rep = nlohmann::json::parse(read_text(dir_ + "/out/report.json"));
  const nlohmann::json& t = rep["scenes"][0]["trade"];
  size_t object = 0, none = 0, ref = 0, front = 0;
  int last_spp = 0;
  double last_err = 1e9;
  for (const nlohmann::json& p : t["points"]) {
    EXPECT_GT(double(p["time_s"]), 0.0) << p;
    ASSERT_TRUE(p["ao_mae"].is_number()) << p;
    EXPECT_TRUE(p["flip_mean"].is_number()) << p;
    if (p["ao_method"] == "object") ++object;
    if (p["ao_method"] == "none") ++none;
    if (p["backend"] == "ref") {
      ++ref;
      const int spp = p["params"]["spp"];
      EXPECT_EQ(spp, last_spp ? 2 * last_spp : 1);
      EXPECT_LT(double(p["ao_mae"]), last_err * 1.2) << "the reference converges";
      last_spp = spp, last_err = p["ao_mae"];
    }
    front += p["pareto"].get<bool>();
  }
  EXPECT_EQ(object, 5u);  // volume_resolution 4 .. 64
  EXPECT_EQ(none, 1u);
  EXPECT_GE(ref, 3u);
  EXPECT_GE(front, 1u);
  ASSERT_EQ(t["advice"].size(), 4u);
  // Fastest within each budget: no measured point is faster and within it.
  for (const nlohmann::json& a : t["advice"]) {
    if (a["use"].is_null()) continue;
    for (const nlohmann::json& p : t["points"]) {
      if (double(p["ao_mae"]) <= double(a["ao_mae_budget"])) {
        EXPECT_GE(double(p["time_s"]), double(a["use"]["time_s"]));
      }
    }
  }
  const std::string html = read_text(dir_ + "/out/index.html");
  EXPECT_NE(html.find("<svg class=\"trade\""), std::string::npos);
  EXPECT_NE(html.find("Pareto front"), std::string::npos);
  EXPECT_NE(html.find("for AO MAE &le; 0.05"), std::string::npos);
}

}  // namespace
}  // namespace ocular::test

namespace ocular::test {
namespace {

// A structure followed by its trajectory: one report scene a frame (NAME@FRAME, with the
// frame, its time and the trajectory), the frames' summary in "trajectories" (means and
// extremes equal to the frames' own values), a per-frame plot in the page, and a reference
// cache keyed by the frame's coordinates (every frame its own reference; all reused the
// second time).
TEST(CliValidateTrajectory, FrameByFrameWithASummary) {
  REQUIRE_GL();
  const std::string dir = make_temp_dir("cli_validate_traj");
  const std::string t = "'" + scenes_dir() + "/trajectories/sampletrajectory";
  const std::string cmd = "validate " + t + ".pdb' " + t + ".xtc' --frames 0:10:3 --scale 0.25 --max-spp 8 "
                          "--no-peer --methods object,none --reference-cache refs -q --report ";
  CommandResult r = run_ocular(cmd + "a", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json rep = nlohmann::json::parse(read_text(dir + "/a/report.json"));
  ASSERT_EQ(rep["scenes"].size(), 4u);
  const int frames[] = {0, 3, 6, 9};
  std::set<std::string> distinct_mae;
  for (int i = 0; i < 4; ++i) {
    const nlohmann::json& sc = rep["scenes"][i];
    EXPECT_EQ(sc["name"], "sampletrajectory@" + std::to_string(frames[i]));
    EXPECT_EQ(sc["frame"], frames[i]);
    EXPECT_NEAR(sc["time_ps"].get<double>(), frames[i], 1e-4);  // 1 ps a frame
    EXPECT_EQ(sc["trajectory_name"], "sampletrajectory");
    EXPECT_FALSE(sc["reference"]["cached"].get<bool>()) << "frame " << frames[i] << " is not frame 0";
    distinct_mae.insert(sc["methods"][0]["metrics"]["ao_mae"].dump());
  }
  EXPECT_EQ(distinct_mae.size(), 4u);  // four frames, four images
  ASSERT_EQ(rep["trajectories"].size(), 1u);
  const nlohmann::json& tr = rep["trajectories"][0];
  EXPECT_EQ(tr["format"], "xtc");
  EXPECT_EQ(tr["frames"], nlohmann::json({0, 3, 6, 9}));
  EXPECT_TRUE(tr["summary"]["pass"].get<bool>());
  for (int mi = 0; mi < 2; ++mi) {
    const std::string method = mi == 0 ? "object" : "none";
    const nlohmann::json& s = tr["summary"]["methods"][method]["ao_mae"];
    double sum = 0, hi = -1;
    int at = -1;
    for (int i = 0; i < 4; ++i) {
      const double v = rep["scenes"][i]["methods"][mi]["metrics"]["ao_mae"];
      sum += v;
      if (v > hi) hi = v, at = frames[i];
    }
    EXPECT_EQ(s["frames"], 4);
    EXPECT_NEAR(s["mean"].get<double>(), sum / 4, 1e-12) << method;
    EXPECT_EQ(s["max"].get<double>(), hi) << method;
    EXPECT_EQ(s["frame_max"], at) << method;
  }
  const std::string html = read_text(dir + "/a/index.html");
  EXPECT_NE(html.find("sampletrajectory: 4 frames of"), std::string::npos);
  EXPECT_NE(html.find("rt against ref per frame"), std::string::npos);
  // Again with the cache: every frame's reference is reused.
  r = run_ocular(cmd + "b", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json again = nlohmann::json::parse(read_text(dir + "/b/report.json"));
  for (const nlohmann::json& sc : again["scenes"]) EXPECT_TRUE(sc["reference"]["cached"].get<bool>()) << sc["name"];
  std::filesystem::remove_all(dir);
}

TEST(CliValidateTrajectory, BadInputsGiveOneLine) {
  const std::string dir = make_temp_dir("cli_validate_traj_bad");
  const std::string t = "'" + scenes_dir() + "/trajectories/sampletrajectory";
  CommandResult r = run_ocular("validate " + t + ".xtc' --report x", dir);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("a trajectory must follow its topology"), std::string::npos) << r.err;
  r = run_ocular("validate " + t + ".pdb' --frames 0:2 --report x", dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--frames needs a TRAJECTORY"), std::string::npos) << r.err;
  r = run_ocular("validate '" + scenes_dir() + "/structures/1crn.pdb' " + t + ".xtc' --report x", dir);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("115 atoms a frame"), std::string::npos) << r.err;
  r = run_ocular("validate " + t + ".pdb' " + t + ".xtc' --frames 0:11 --report x", dir);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("has 10 frames"), std::string::npos) << r.err;
  EXPECT_TRUE(std::filesystem::is_empty(dir));  // no report folder left
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace ocular::test
