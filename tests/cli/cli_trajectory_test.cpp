// End-to-end tests of the commands over trajectories: `ocular area TOPOLOGY TRAJECTORY`
// (per-frame JSON with the single-structure keys, CSV, the RMSD of the fit, XTC and DCD of
// the same frames agreeing, a frame equal to the same coordinates as a structure file) and
// `ocular render TOPOLOGY TRAJECTORY -o out_%05d.exr` (one image a frame, named by the frame
// index), and one clear error line for each bad input.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "tests/support/test_paths.h"

namespace ocular::test {
namespace {

std::string traj(const std::string& f) { return "'" + scenes_dir() + "/trajectories/" + f + "'"; }

void expect_error(const CommandResult& r, int code, const std::string& needle) {
  EXPECT_EQ(r.exit_code, code) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(r.err.find(needle), std::string::npos) << "expected '" << needle << "' in: " << r.err;
}

TEST(CliTrajectory, AreaJsonHasOneObjectAFrameWithTheSingleStructureKeys) {
  const CommandResult r = run_ocular("area " + traj("sampletrajectory.pdb") + " " + traj("sampletrajectory.xtc") +
                                     " --frames 2:10:3 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json doc = nlohmann::json::parse(r.out);
  EXPECT_EQ(doc["format_version"], 1);
  EXPECT_EQ(doc["trajectory_format"], "xtc");
  ASSERT_EQ(doc["frames"].size(), 3u);
  const CommandResult single = run_ocular("area " + traj("sampletrajectory.pdb") + " --json");
  const nlohmann::json one = nlohmann::json::parse(single.out);
  std::vector<int> seen;
  for (const nlohmann::json& f : doc["frames"]) {
    for (auto it = one.begin(); it != one.end(); ++it) EXPECT_TRUE(f.contains(it.key())) << it.key();
    seen.push_back(f["frame"].get<int>());
    EXPECT_NEAR(f["time_ps"].get<double>(), f["frame"].get<double>(), 1e-4);  // XTC: 1 ps a frame
    EXPECT_GT(f["total_area_A2"].get<double>(), 1000);
    EXPECT_GT(f["rmsd_A"].get<double>(), 0.05);  // frames 2, 5, 8 moved from frame 0
  }
  EXPECT_EQ(seen, (std::vector<int>{2, 5, 8}));
}

TEST(CliTrajectory, XtcAndDcdOfTheSameFramesGiveTheSameAreas) {
  // The two files hold the same 10 frames (to 5e-7 nm): every area agrees to 1e-4 relative.
  for (const char* surface : {"sas", "ses"}) {
    const std::string common = " --surface " + std::string(surface) + " --json --frames 0:10:4";
    const CommandResult x = run_ocular("area " + traj("sampletrajectory.pdb") + " " + traj("sampletrajectory.xtc") + common);
    const CommandResult d = run_ocular("area " + traj("sampletrajectory.pdb") + " " + traj("sampletrajectory.dcd") + common);
    ASSERT_EQ(x.exit_code, 0) << x.err;
    ASSERT_EQ(d.exit_code, 0) << d.err;
    const nlohmann::json jx = nlohmann::json::parse(x.out)["frames"], jd = nlohmann::json::parse(d.out)["frames"];
    ASSERT_EQ(jx.size(), jd.size());
    for (size_t i = 0; i < jx.size(); ++i) {
      const double ax = jx[i]["total_area_A2"], ad = jd[i]["total_area_A2"];
      EXPECT_NEAR(ax, ad, 1e-4 * ax) << surface << " frame " << i;
    }
    // Different frames differ: the series is not one frame repeated.
    EXPECT_GT(std::fabs(jx[0]["total_area_A2"].get<double>() - jx[1]["total_area_A2"].get<double>()), 1.0);
  }
}

TEST(CliTrajectory, AStructureAsItsOwnOneFrameTrajectoryGivesTheSameArea) {
  // A PDB without MODEL records is a one-frame trajectory of its own coordinates: the frame's
  // area is the structure's, to the last digit (the coordinates go through the frame).
  const std::string pdb = traj("sampletrajectory.pdb");
  const CommandResult single = run_ocular("area " + pdb + " --surface ses --json");
  const CommandResult f0 = run_ocular("area " + pdb + " " + pdb + " --surface ses --json");
  ASSERT_EQ(f0.exit_code, 0) << f0.err;
  const nlohmann::json frames = nlohmann::json::parse(f0.out)["frames"];
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_EQ(nlohmann::json::parse(single.out)["total_area_A2"].get<double>(), frames[0]["total_area_A2"].get<double>());
  EXPECT_NEAR(frames[0]["rmsd_A"].get<double>(), 0.0, 1e-9);
  EXPECT_TRUE(frames[0]["time_ps"].is_null());
}

TEST(CliTrajectory, CsvIsTheSameSeriesAsATable) {
  const std::string dir = make_temp_dir("cli_traj_csv");
  const CommandResult r = run_ocular("area " + traj("sampletrajectory.gro") + " " + traj("sampletrajectory.xtc") +
                                     " --frames 0:4 --surface ses --csv '" + dir + "/a.csv' --plot '" + dir + "/a.svg'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // The plot: area, volume and RMSD panels against time, one marker a frame in each.
  std::ifstream svg_in(dir + "/a.svg");
  const std::string svg((std::istreambuf_iterator<char>(svg_in)), {});
  EXPECT_EQ(svg.rfind("<svg", 0), 0u) << svg.substr(0, 80);
  size_t markers = 0;
  for (size_t at = svg.find("<circle"); at != std::string::npos; at = svg.find("<circle", at + 1)) ++markers;
  EXPECT_EQ(markers, 12u);  // 4 frames x (area, volume, RMSD)
  EXPECT_NE(svg.find("time (ps)"), std::string::npos);
  EXPECT_NE(svg.find("ses volume (A^3)"), std::string::npos);
  EXPECT_EQ(svg.find("nan"), std::string::npos);
  expect_error(run_ocular("area " + traj("sampletrajectory.gro") + " " + traj("sampletrajectory.xtc") + " --plot '" +
                          dir + "/a.png'"),
               1, "must end in .svg");
  std::ifstream in(dir + "/a.csv");
  std::string header, line;
  ASSERT_TRUE(std::getline(in, header));
  EXPECT_NE(header.find("frame"), std::string::npos) << header;
  EXPECT_NE(header.find("total_area_A2"), std::string::npos) << header;
  int rows = 0;
  while (std::getline(in, line)) ++rows;
  EXPECT_EQ(rows, 4);
  EXPECT_NE(r.out.find("frame 3"), std::string::npos) << r.out;  // text: one line a frame
  std::filesystem::remove_all(dir);
}

TEST(CliTrajectory, BadInputsGiveOneLine) {
  const std::string pdb = traj("sampletrajectory.pdb"), xtc = traj("sampletrajectory.xtc");
  expect_error(run_ocular("area " + pdb + " " + xtc + " --frames 0:11"), 1, "has 10 frames");
  expect_error(run_ocular("area " + pdb + " " + xtc + " --frames 5:2"), 1, "--frames");
  expect_error(run_ocular("area '" + scenes_dir() + "/structures/1crn.pdb' " + xtc), 1, "115 atoms a frame");
  expect_error(run_ocular("area " + pdb + " --frames 0:2"), 2, "needs a TRAJECTORY");
  expect_error(run_ocular("area " + pdb + " " + pdb + ".missing"), 1, ".missing");
  const std::string dir = make_temp_dir("cli_traj_bad");
  expect_error(run_ocular("render " + pdb + " " + xtc + " --frames 0:2 -o '" + dir + "/one.exr'"), 1, "exactly one %d");
  expect_error(run_ocular("render " + pdb + " --fit 'name CA'"), 2, "needs a TRAJECTORY");
  EXPECT_TRUE(std::filesystem::is_empty(dir));
  std::filesystem::remove_all(dir);
}

TEST(CliTrajectory, RenderWritesOneImageAFrameNamedByItsIndex) {
  const std::string dir = make_temp_dir("cli_traj_render");
  const CommandResult r = run_ocular("render " + traj("sampletrajectory.pdb") + " " + traj("sampletrajectory.dcd") +
                                     " --frames 1:8:3 --size 48x36 --spp 1 --ao-rays 1 -q --fit 'name CA' -o '" + dir +
                                     "/f_%04d.exr'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* f : {"f_0001.exr", "f_0001.png", "f_0004.exr", "f_0004.png", "f_0007.exr", "f_0007.png"})
    EXPECT_TRUE(file_exists(dir + "/" + f)) << f;
  EXPECT_FALSE(file_exists(dir + "/f_0000.exr"));
  size_t files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) files += e.is_regular_file();
  EXPECT_EQ(files, 6u);
  std::filesystem::remove_all(dir);
}

TEST(CliTrajectory, ASceneWithATrajectoryKeyRendersItsFrames) {
  const std::string dir = make_temp_dir("cli_traj_scene");
  write_file(dir + "/s.json", "{\"structures\": [\"" + scenes_dir() + "/trajectories/sampletrajectory.pdb\"],"
                              " \"image\": {\"width\": 40, \"height\": 30},"
                              " \"render\": {\"spp\": 1, \"ao_rays_per_sample\": 1},"
                              " \"trajectory\": {\"path\": \"" + scenes_dir() +
                              "/trajectories/sampletrajectory.xtc\", \"frames\": \"2:6:2\"}}");
  CommandResult r = run_ocular("render '" + dir + "/s.json' -q -o '" + dir + "/f_%02d.png'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(file_exists(dir + "/f_02.png"));
  EXPECT_TRUE(file_exists(dir + "/f_04.png"));
  EXPECT_FALSE(file_exists(dir + "/f_06.png"));
  // --frames on the command line wins over the scene's.
  r = run_ocular("render '" + dir + "/s.json' -q --frames 7 -o '" + dir + "/g_%02d.png'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(file_exists(dir + "/g_07.png"));
  std::filesystem::remove_all(dir);
}

TEST(CliTrajectory, InterpolationAddsImagesBetweenFramesAndKeepsTheFramesThemselves) {
  const std::string dir = make_temp_dir("cli_traj_interp");
  const std::string base = "render " + traj("sampletrajectory.pdb") + " " + traj("sampletrajectory.xtc") +
                           " --frames 0:3 --size 40x30 --spp 1 --ao-rays 1 -q";
  ASSERT_EQ(run_ocular(base + " -o '" + dir + "/plain_%d.png'").exit_code, 0);
  const CommandResult r = run_ocular(base + " --interpolate 4 -o '" + dir + "/i_%02d.png'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto bytes = [](const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(in)), {});
  };
  for (int i = 0; i <= 8; ++i) EXPECT_TRUE(file_exists(dir + "/i_" + (i < 10 ? "0" : "") + std::to_string(i) + ".png")) << i;
  EXPECT_FALSE(file_exists(dir + "/i_09.png"));
  // Images 0, 4, 8 are frames 0, 1, 2 exactly (the same camera: framed on frame 0).
  EXPECT_EQ(bytes(dir + "/i_00.png"), bytes(dir + "/plain_0.png"));
  EXPECT_EQ(bytes(dir + "/i_04.png"), bytes(dir + "/plain_1.png"));
  EXPECT_EQ(bytes(dir + "/i_08.png"), bytes(dir + "/plain_2.png"));
  // An image in between is neither end.
  EXPECT_NE(bytes(dir + "/i_02.png"), bytes(dir + "/plain_0.png"));
  EXPECT_NE(bytes(dir + "/i_02.png"), bytes(dir + "/plain_1.png"));
  std::filesystem::remove_all(dir);
}

TEST(CliTrajectory, UnwrapMakesTheSolvatedProteinWholeAgain) {
  // adk_oplsaa: AdK in water in a rhombic dodecahedron, each atom wrapped into the box by
  // GROMACS, so the protein is split across the box. Unwrapped, its Calpha RMSD after the fit
  // stays that of a folded protein over 900 ps (MDAnalysis: about 1-2 A); wrapped it is not.
  const std::string shared = shared_data_dir();
  const std::string dir = shared + "/trajectories/mdanalysis_adk_oplsaa";
  if (shared.empty() || !file_exists(dir + "/adk_oplsaa.xtc")) GTEST_SKIP() << "../shared/data is absent";
  const std::string base = "area '" + dir + "/adk_oplsaa.gro' '" + dir + "/adk_oplsaa.xtc' --selection 'protein and "
                           "not hydrogen' --frames 1:10:4 --json";
  const CommandResult wrapped = run_ocular(base), whole = run_ocular(base + " --unwrap");
  ASSERT_EQ(wrapped.exit_code, 0) << wrapped.err;
  ASSERT_EQ(whole.exit_code, 0) << whole.err;
  const nlohmann::json w = nlohmann::json::parse(wrapped.out)["frames"], u = nlohmann::json::parse(whole.out)["frames"];
  ASSERT_EQ(u.size(), 3u);
  double max_wrapped = 0;
  for (size_t i = 0; i < u.size(); ++i) {
    EXPECT_LT(u[i]["rmsd_A"].get<double>(), 3.0) << i;
    max_wrapped = std::max(max_wrapped, w[i]["rmsd_A"].get<double>());
    EXPECT_LT(u[i]["total_area_A2"].get<double>(), w[i]["total_area_A2"].get<double>()) << i;  // cut faces gone
  }
  EXPECT_GT(max_wrapped, 5.0);
  // A trajectory without a box cannot be unwrapped: said in one line.
  expect_error(run_ocular("area " + traj("sampletrajectory.pdb") + " " + traj("sampletrajectory.pdb") + " --unwrap"), 1,
               "no periodic box");
}

TEST(CliTrajectory, SmoothingAveragesNeighbouringFrames) {
  // A window of 3 frames: each frame's RMSD to frame 0 shrinks (noise averages out) and the
  // area changes; a window of 1 is the frame itself.
  const std::string base = "area " + traj("sampletrajectory.pdb") + " " + traj("sampletrajectory.xtc") + " --json";
  const CommandResult raw = run_ocular(base), one = run_ocular(base + " --smooth 1"), three = run_ocular(base + " --smooth 3");
  ASSERT_EQ(three.exit_code, 0) << three.err;
  const nlohmann::json a = nlohmann::json::parse(raw.out)["frames"], b = nlohmann::json::parse(one.out)["frames"],
                       c = nlohmann::json::parse(three.out)["frames"];
  ASSERT_EQ(c.size(), 10u);
  double differ = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i]["total_area_A2"], b[i]["total_area_A2"]);
    differ = std::max(differ, std::fabs(a[i]["total_area_A2"].get<double>() - c[i]["total_area_A2"].get<double>()));
  }
  EXPECT_GT(differ, 1.0);
  expect_error(run_ocular(base + " --smooth 4"), 1, "odd");
}

}  // namespace
}  // namespace ocular::test
