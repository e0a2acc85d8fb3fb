// `ocular render --backend rt`: each AO approximation selectable, the same EXR layers as
// the reference, pixel-aligned with it, per-stage stats, and clear errors.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "common/render/image_io.h"
#include "gpu/compute/cl_context.h"
#include "gpu/raster/egl_context.h"
#include "tests/support/gpu_test_support.h"
#include "tests/support/test_paths.h"

namespace ocular::test {
namespace {

bool devices(std::string* why) {
  std::string a, b;
  bool ok = rt::EglContext::available(&a) && rt::ClContext::available(&b);
  *why = a + " / " + b;
  return ok;
}

double mean(const std::vector<float>& v) {
  double s = 0;
  for (float x : v) s += x;
  return v.empty() ? 0 : s / v.size();
}

TEST(CliRt, EveryAoMethodRendersAlignedWithTheReference) {
  std::string why;
  OCULAR_REQUIRE_DEVICE(devices(&why), why);
  const std::string dir = make_temp_dir("cli_rt");
  const std::string scene = "'" + scenes_dir() + "/crambin_spacefill.json' --size 160x120";
  CommandResult r = run_ocular("render " + scene + " --spp 2 --ao-rays 2 -q -o ref.exr", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  Frame ref = read_exr(dir + "/ref.exr");
  std::vector<double> means;
  for (const char* m : {"object", "screen", "darkening", "none"}) {
    r = run_ocular("render " + scene + " --backend rt --ao " + m + " --stats -o rt_" + m + ".exr", dir);
    ASSERT_EQ(r.exit_code, 0) << m << ": " << r.err;
    EXPECT_NE(r.err.find("geometry"), std::string::npos) << r.err;  // --stats per stage
    EXPECT_NE(r.err.find("readback"), std::string::npos) << r.err;
    ASSERT_TRUE(file_exists(dir + "/rt_" + m + ".png"));
    Frame f = read_exr(dir + "/rt_" + m + ".exr");
    ASSERT_EQ(f.width, ref.width);
    ASSERT_EQ(f.height, ref.height);
    ASSERT_EQ(f.atom_id.size(), ref.atom_id.size());
    ASSERT_FALSE(f.z.empty());
    ASSERT_FALSE(f.normal.empty());
    ASSERT_FALSE(f.albedo.empty());
    ASSERT_FALSE(f.ao.empty());
    EXPECT_EQ(f.metadata["ocular:backend"], "rt");
    EXPECT_EQ(f.metadata["ocular:ao_method"], m);
    // Pixel-aligned: the same atom at the same pixel almost everywhere.
    size_t same = 0, covered = 0;
    for (size_t p = 0; p < f.atom_id.size(); ++p) {
      if (ref.atom_id[p] < 0 && f.atom_id[p] < 0) continue;
      ++covered;
      same += ref.atom_id[p] == f.atom_id[p];
    }
    ASSERT_GT(covered, 1000u);
    EXPECT_GT(double(same) / covered, 0.98) << m;
    means.push_back(mean(f.ao));
  }
  // Each approximation shows: its AO plane differs from "none" (exactly 1) and from the others.
  EXPECT_EQ(means[3], 1.0);
  for (int i = 0; i < 3; ++i) {
    EXPECT_LT(means[size_t(i)], 1.0) << i;
    for (int j = 0; j < i; ++j) EXPECT_NE(means[size_t(i)], means[size_t(j)]);
  }
}

TEST(CliRt, MismatchedAoAndBackendAreErrors) {
  const std::string dir = make_temp_dir("cli_rt_err");
  // Contradicting flags are usage errors (exit 2) pointing to the subcommand's help.
  CommandResult r = run_ocular("render --ao screen -q", dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--backend rt"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("see 'ocular render --help'"), std::string::npos) << r.err;
  r = run_ocular("render --backend rt --ao ray -q", dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--ao ray"), std::string::npos) << r.err;
  r = run_ocular("render --backend rt --ao ssao -q", dir);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("ssao"), std::string::npos) << r.err;
}

TEST(CliRt, BadOpenClDeviceIsOneLine) {
  std::string why;
  OCULAR_REQUIRE_DEVICE(rt::EglContext::available(&why), why);
  const std::string dir = make_temp_dir("cli_rt_dev");
  CommandResult r = run_ocular("render --backend rt --ao object --size 32x24 -q", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // Run again with a selector that matches nothing: a device error, one line, no image.
  std::filesystem::remove(dir + "/ocular.exr");
  std::filesystem::remove(dir + "/ocular.png");
  const std::string cmd = "cd '" + dir + "' && OCULAR_CL_DEVICE=nosuchdevice '" + ocular_binary() +
                          "' render --backend rt --ao object --size 32x24 -q 2>err.txt";
  int status = std::system(cmd.c_str());
  EXPECT_NE(status, 0);
  std::ifstream in(dir + "/err.txt");
  std::string err((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(err.find("nosuchdevice"), std::string::npos) << err;
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  EXPECT_FALSE(file_exists(dir + "/ocular.exr"));
}

}  // namespace
}  // namespace ocular::test
