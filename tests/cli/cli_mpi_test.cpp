// Frames over MPI ranks (cli/frame_distributor.h): `mpirun -np 2 ocular render|area ...` on
// loopback gives the same bytes as one process (SOURCE_DATE_EPOCH fixes the EXR's date), the
// area series comes back in frame order, and a rank's bad frame is named while the other
// frames are written and the run exits non-zero with no partial file. Skipped where Open
// MPI (mpirun) or the MPI module is absent.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "tests/support/test_paths.h"

namespace ocular::test {
namespace {

namespace fs = std::filesystem;

std::string traj(const std::string& f) { return "'" + scenes_dir() + "/trajectories/" + f + "'"; }

bool mpi_available(std::string* why) {
  if (std::system("command -v mpirun > /dev/null 2>&1") != 0) {
    *why = "mpirun (Debian openmpi-bin) is not installed";
    return false;
  }
  if (!fs::exists(fs::path(ocular_binary()).parent_path() / "ocular-mpi.so")) {
    *why = "ocular-mpi.so was not built (libopenmpi-dev missing at configure time)";
    return false;
  }
  return true;
}

// 2 ranks on loopback (TCP over lo, shared memory off: containers often have a tiny
// /dev/shm), as root where CI runs, oversubscribed on a 2-core machine.
CommandResult run_mpi(const std::string& args, const std::string& cwd) {
  const std::string cmd = "env OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_btl=self,tcp "
                          "OMPI_MCA_btl_tcp_if_include=lo OMPI_MCA_oob_tcp_if_include=lo SOURCE_DATE_EPOCH=1700000000 "
                          "mpirun --oversubscribe -np 2 " + ocular_binary() + " " + args + " > out.txt 2> err.txt";
  CommandResult r;
  const int status = std::system(("cd '" + cwd + "' && " + cmd).c_str());
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream out(cwd + "/out.txt"), err(cwd + "/err.txt");
  r.out.assign(std::istreambuf_iterator<char>(out), {});
  r.err.assign(std::istreambuf_iterator<char>(err), {});
  fs::remove(cwd + "/out.txt");
  fs::remove(cwd + "/err.txt");
  return r;
}

std::string bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

TEST(CliMpi, TwoRanksRenderTheSameBytesAsOneProcess) {
  std::string why;
  if (!mpi_available(&why)) GTEST_SKIP() << why;
  const std::string one = make_temp_dir("cli_mpi_one"), two = make_temp_dir("cli_mpi_two");
  const std::string args = "render " + traj("sampletrajectory.pdb") + " " + traj("sampletrajectory.xtc") +
                           " --frames 0:7 --size 48x36 --spp 2 --ao-rays 2 -q --fit 'name CA' -o f_%03d.exr";
  ASSERT_EQ(std::system(("cd '" + one + "' && SOURCE_DATE_EPOCH=1700000000 " + ocular_binary() + " " + args +
                         " > /dev/null 2>&1").c_str()),
            0);
  const CommandResult r2 = run_mpi(args, two);
  ASSERT_EQ(r2.exit_code, 0) << r2.err;
  size_t compared = 0;
  for (const auto& e : fs::directory_iterator(one)) {
    const std::string name = e.path().filename().string();
    ASSERT_TRUE(fs::exists(two + "/" + name)) << name;
    EXPECT_TRUE(bytes(e.path().string()) == bytes(two + "/" + name)) << name << " differs between 1 and 2 ranks";
    ++compared;
  }
  EXPECT_EQ(compared, 14u);  // 7 frames, EXR + PNG
  size_t files = 0;
  for (const auto& e : fs::directory_iterator(two)) files += e.is_regular_file();
  EXPECT_EQ(files, 14u);
  fs::remove_all(one);
  fs::remove_all(two);
}

TEST(CliMpi, TwoRanksGiveTheAreaSeriesInFrameOrder) {
  std::string why;
  if (!mpi_available(&why)) GTEST_SKIP() << why;
  const std::string dir = make_temp_dir("cli_mpi_area");
  const std::string args = "area " + traj("sampletrajectory.pdb") + " " + traj("sampletrajectory.dcd") + " --json";
  const CommandResult single = run_ocular(args);
  ASSERT_EQ(single.exit_code, 0) << single.err;
  const CommandResult r = run_mpi(args, dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json a = nlohmann::json::parse(single.out)["frames"], b = nlohmann::json::parse(r.out)["frames"];
  ASSERT_EQ(a.size(), 10u);
  ASSERT_EQ(b.size(), 10u);
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(b[i]["frame"], i);
    EXPECT_EQ(a[i]["total_area_A2"], b[i]["total_area_A2"]) << i;  // the same double, not just close
    EXPECT_EQ(a[i]["rmsd_A"], b[i]["rmsd_A"]) << i;
  }
  fs::remove_all(dir);
}

TEST(CliMpi, ABadFrameIsNamedTheOthersAreWrittenAndTheRunFails) {
  std::string why;
  if (!mpi_available(&why)) GTEST_SKIP() << why;
  // Four models; model 3 (frame 2) has a coordinate that is not a number.
  const std::string dir = make_temp_dir("cli_mpi_bad");
  std::string models, top;
  for (int m = 1; m <= 4; ++m) {
    models += "MODEL        " + std::to_string(m) + "\n";
    for (int a = 0; a < 3; ++a) {
      char line[96];
      std::snprintf(line, sizeof line, "ATOM  %5d  CA  ALA A%4d    %8.3f%8.3f%8.3f  1.00  0.00           C\n", a + 1,
                    a + 1, 3.8 * a + 0.1 * m, 0.0, 0.0);
      std::string l = line;
      if (m == 3 && a == 1) l.replace(30, 8, "     nan");
      models += l;
      if (m == 1) top += l;
    }
    models += "ENDMDL\n";
  }
  write_file(dir + "/t.pdb", models);
  write_file(dir + "/top.pdb", top);
  const CommandResult r = run_mpi("render top.pdb t.pdb --size 32x24 --spp 1 --ao-rays 1 -q -o f_%d.png", dir);
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("frame 2"), std::string::npos) << r.err;
  for (int k : {0, 1, 3}) EXPECT_TRUE(file_exists(dir + "/f_" + std::to_string(k) + ".png")) << k;
  EXPECT_FALSE(file_exists(dir + "/f_2.png"));
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    EXPECT_TRUE(name == "t.pdb" || name == "top.pdb" || name.rfind("f_", 0) == 0) << "left behind: " << name;
  }
  fs::remove_all(dir);
}

// `mpirun -np 2 ocular validate TOPOLOGY TRAJECTORY`: rank 0 writes one report with every
// frame in frame order and the same metrics as one process (the timings aside), the
// summary over all frames, and the page with every frame's pictures.
TEST(CliMpi, TwoRanksValidateTheFramesAsOneProcessDoes) {
  std::string why;
  if (!mpi_available(&why)) GTEST_SKIP() << why;
  const std::string dir = make_temp_dir("cli_mpi_validate");
  const std::string args = "validate " + traj("sampletrajectory.pdb") + " " + traj("sampletrajectory.xtc") +
                           " --frames 0:10:3 --scale 0.25 --max-spp 8 --no-areas --methods object,none -q --report ";
  const CommandResult one = run_ocular(args + "one", dir);
  if (one.exit_code == 3) GTEST_SKIP() << "no OpenGL/OpenCL: " << one.err;
  ASSERT_EQ(one.exit_code, 0) << one.err;
  const CommandResult two = run_mpi(args + "two", dir);
  ASSERT_EQ(two.exit_code, 0) << two.err << two.out;
  auto load = [&](const std::string& f) {
    std::ifstream in(dir + "/" + f + "/report.json");
    return nlohmann::json::parse(std::string(std::istreambuf_iterator<char>(in), {}));
  };
  const nlohmann::json a = load("one"), b = load("two");
  ASSERT_EQ(b["scenes"].size(), 4u);
  ASSERT_EQ(a["scenes"].size(), 4u);
  for (size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(b["scenes"][i]["name"], a["scenes"][i]["name"]);
    EXPECT_EQ(b["scenes"][i]["frame"], a["scenes"][i]["frame"]);
    for (size_t m = 0; m < 2; ++m)
      for (const char* k : {"ao_mae", "ao_bias", "coverage_iou", "depth_mae_A", "flip_mean", "ssim"})
        EXPECT_EQ(b["scenes"][i]["methods"][m]["metrics"][k], a["scenes"][i]["methods"][m]["metrics"][k])
            << a["scenes"][i]["name"] << " " << k;
  }
  EXPECT_EQ(b["trajectories"][0]["summary"]["methods"]["object"]["ao_mae"],
            a["trajectories"][0]["summary"]["methods"]["object"]["ao_mae"]);
  std::ifstream page(dir + "/two/index.html");
  const std::string html((std::istreambuf_iterator<char>(page)), {});
  for (const char* f : {"sampletrajectory@0", "sampletrajectory@3", "sampletrajectory@6", "sampletrajectory@9"})
    EXPECT_NE(html.find(std::string("id=\"") + f + "\""), std::string::npos) << f;
  EXPECT_GT(html.size(), 100000u);  // the frames' pictures came along
  fs::remove_all(dir);
}

}  // namespace
}  // namespace ocular::test
