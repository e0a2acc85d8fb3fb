// `ocular compare A.exr B.exr [--report DIR] [--json]`.
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <string>

#include <nlohmann/json.hpp>

#include "tests/support/test_paths.h"

namespace ocular::test {
namespace {

nlohmann::json metrics_of(const CommandResult& r) {
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return nlohmann::json::parse(r.out);
}

class CliCompare : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = make_temp_dir("cli_compare");
    const std::string common = " --size 96x72 --spp 16 --ao-rays 4 -q";
    ASSERT_EQ(run_ocular("render" + common + " --seed 1 -o a.exr", dir_).exit_code, 0);
    ASSERT_EQ(run_ocular("render" + common + " --seed 2 -o b.exr", dir_).exit_code, 0);
    ASSERT_EQ(run_ocular("render" + common + " --ao none -o noao.exr", dir_).exit_code, 0);
    ASSERT_EQ(run_ocular("render --size 48x36 --spp 1 -q -o small.exr", dir_).exit_code, 0);
  }
  static std::string dir_;
};
std::string CliCompare::dir_;

TEST_F(CliCompare, IndependentSeedsAgree) {
  nlohmann::json m = metrics_of(run_ocular("compare a.exr b.exr --json", dir_));
  EXPECT_DOUBLE_EQ(m["coverage_iou"].get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(m["depth_max_A"].get<double>(), 0.0);  // center rays: no noise
  EXPECT_LT(m["ao_z_reject_fraction"].get<double>(), 0.01);
  EXPECT_LT(std::abs(m["ao_bias"].get<double>()), 0.01);
  EXPECT_GT(m["psnr_db"].get<double>(), 25.0);
  EXPECT_TRUE(m["flip_mean"].is_number());
  EXPECT_GT(m["compared_px"].get<double>(), 1000);
}

TEST_F(CliCompare, AoForcedToOneIsCaught) {
  // A "broken backend" with AO = 1 everywhere: strongly biased and rejected.
  nlohmann::json m = metrics_of(run_ocular("compare a.exr noao.exr --json", dir_));
  EXPECT_GT(m["ao_bias"].get<double>(), 0.1);
  EXPECT_GT(m["ao_z_reject_fraction"].get<double>(), 0.3);
  EXPECT_DOUBLE_EQ(m["coverage_iou"].get<double>(), 1.0);
}

TEST_F(CliCompare, ReportFileAndTable) {
  CommandResult r = run_ocular("compare a.exr b.exr --report .", dir_);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("coverage_iou"), std::string::npos);
  std::ifstream in(dir_ + "/report.json");
  nlohmann::json rep = nlohmann::json::parse(std::string(std::istreambuf_iterator<char>(in), {}));
  EXPECT_EQ(rep["reference"], "a.exr");
  EXPECT_TRUE(rep["metrics"].contains("ssim"));
  // Pixel counts are integers, as compared_px always was.
  for (const char* k : {"compared_px", "shared_px", "holes_px", "speckles_px", "nonfinite_px"})
    EXPECT_TRUE(rep["metrics"][k].is_number_integer()) << k << " " << rep["metrics"][k];

  // A missing report folder is created (as validate does); one whose comparison fails is
  // removed again.
  r = run_ocular("compare a.exr b.exr --report new/deeper", dir_);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(file_exists(dir_ + "/new/deeper/report.json"));
  r = run_ocular("compare a.exr small.exr --report failed", dir_);
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir_ + "/failed"));
}

TEST_F(CliCompare, Errors) {
  CommandResult r = run_ocular("compare a.exr small.exr --json", dir_);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("96x72"), std::string::npos) << r.err;
  r = run_ocular("compare a.exr missing.exr", dir_);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("missing.exr"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace ocular::test
