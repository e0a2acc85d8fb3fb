// `ocular render TOPOLOGY TRAJECTORY -o out_%05d.png --movie m.mp4` (cli/movie_encoder.h): the
// movie holds the images in their order (each decoded movie frame is nearest its own image),
// at the asked rate; a bad movie name fails before any frame; without ffmpeg the images are
// the output with a warning; a failing ffmpeg fails the run with its own message and leaves
// no movie. Needs Debian's ffmpeg (scripts/install-deps.sh installs it); skips without it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "tests/support/test_paths.h"

namespace ocular::test {
namespace {

bool have_ffmpeg() { return std::system("command -v ffmpeg >/dev/null 2>&1") == 0; }

std::string traj(const std::string& f) { return "'" + scenes_dir() + "/trajectories/" + f + "'"; }

// Every frame of a video or image file as packed RGB bytes (ffmpeg's decoder).
std::vector<unsigned char> decode_rgb(const std::string& file, const std::string& dir) {
  const std::string raw = dir + "/decoded.rgb";
  const std::string cmd = "ffmpeg -nostdin -v error -y -i '" + file + "' -f rawvideo -pix_fmt rgb24 '" + raw + "'";
  if (std::system(cmd.c_str()) != 0) return {};
  std::ifstream in(raw, std::ios::binary);
  return std::vector<unsigned char>(std::istreambuf_iterator<char>(in), {});
}

std::string probe(const std::string& file, const std::string& entries) {
  const std::string out = file + ".probe";
  const std::string cmd = "ffprobe -v error -select_streams v:0 -show_entries stream=" + entries +
                          " -of default=noprint_wrappers=1:nokey=1 '" + file + "' > '" + out + "'";
  if (std::system(cmd.c_str()) != 0) return "";
  std::ifstream in(out);
  std::string s((std::istreambuf_iterator<char>(in)), {});
  std::filesystem::remove(out);
  return s;
}

struct PathOverride {  // PATH for the commands this test runs, restored after
  explicit PathOverride(const std::string& path) : old(std::getenv("PATH") ? std::getenv("PATH") : "") {
    setenv("PATH", path.c_str(), 1);
  }
  ~PathOverride() { setenv("PATH", old.c_str(), 1); }
  std::string old;
};

TEST(CliMovie, TheMovieHoldsTheImagesInOrder) {
  if (!have_ffmpeg()) GTEST_SKIP() << "ffmpeg is not installed (Debian package ffmpeg)";
  const std::string dir = make_temp_dir("cli_movie");
  // 81 x 61: an odd size, padded to 82 x 62 for yuv420p.
  const CommandResult r = run_ocular("render " + traj("sampletrajectory.pdb") + " " + traj("sampletrajectory.xtc") +
                                     " --frames 0:10:3 --size 81x61 --spp 1 --ao-rays 1 -o '" + dir +
                                     "/f_%05d.png' --movie '" + dir + "/m.mp4' --fps 12");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("m.mp4 (4 images at 12 fps"), std::string::npos) << r.err;
  EXPECT_EQ(probe(dir + "/m.mp4", "codec_name"), "h264\n");
  EXPECT_EQ(probe(dir + "/m.mp4", "width,height"), "82\n62\n");
  EXPECT_EQ(probe(dir + "/m.mp4", "r_frame_rate"), "12/1\n");
  const std::vector<unsigned char> movie = decode_rgb(dir + "/m.mp4", dir);
  const size_t W = 82, H = 62, w = 81, h = 61;
  ASSERT_EQ(movie.size(), 4 * W * H * 3);
  const int frames[] = {0, 3, 6, 9};
  for (int i = 0; i < 4; ++i) {
    char name[32];
    std::snprintf(name, sizeof name, "/f_%05d.png", frames[i]);
    const std::vector<unsigned char> png = decode_rgb(dir + name, dir);
    ASSERT_EQ(png.size(), w * h * 3) << name;
    double mae[4];
    for (int j = 0; j < 4; ++j) {
      double sum = 0;
      for (size_t y = 0; y < h; ++y)
        for (size_t x = 0; x < w * 3; ++x) sum += std::fabs(double(movie[(j * H + y) * W * 3 + x]) - png[y * w * 3 + x]);
      mae[j] = sum / double(w * h * 3);
    }
    // H.264 at this size: a few levels of 255 from its own image, tens from the others.
    EXPECT_LT(mae[i], 12.0) << name;
    for (int j = 0; j < 4; ++j) {
      if (j != i) {
        EXPECT_GT(mae[j], 2 * mae[i]) << name << " vs movie frame " << j;
      }
    }
  }
  std::filesystem::remove_all(dir);
}

TEST(CliMovie, BadNamesFailBeforeAnyFrameAndNoFfmpegLeavesTheImages) {
  const std::string dir = make_temp_dir("cli_movie_bad");
  const std::string base = "render " + traj("sampletrajectory.pdb") + " " + traj("sampletrajectory.xtc") +
                           " --frames 0:2 --size 40x30 --spp 1 --ao-rays 1 -q -o '" + dir + "/f_%02d.png'";
  CommandResult r = run_ocular(base + " --movie '" + dir + "/m.avi'");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("must be an .mp4 file"), std::string::npos) << r.err;
  r = run_ocular(base + " --movie '" + dir + "/m.mp4' --fps 0");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("--fps"), std::string::npos) << r.err;
  r = run_ocular(base + " --movie '" + dir + "/missing/m.mp4'");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_TRUE(std::filesystem::is_empty(dir));  // nothing rendered
  r = run_ocular("render " + traj("sampletrajectory.pdb") + " --movie '" + dir + "/m.mp4'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--movie needs a TRAJECTORY"), std::string::npos) << r.err;

  {
    // No ffmpeg on PATH: a warning, the images, exit 0.
    const std::string empty = make_temp_dir("cli_movie_nopath");
    PathOverride p(empty);
    r = run_ocular(base + " --movie '" + dir + "/m.mp4'");
    std::filesystem::remove_all(empty);
  }
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("ffmpeg is not installed"), std::string::npos) << r.err;
  EXPECT_TRUE(file_exists(dir + "/f_00.png"));
  EXPECT_TRUE(file_exists(dir + "/f_01.png"));
  EXPECT_FALSE(file_exists(dir + "/m.mp4"));

  {
    // An ffmpeg that fails: its message in the one error line, no movie and no temporary.
    const std::string bin = make_temp_dir("cli_movie_fakebin");
    write_file(bin + "/ffmpeg", "#!/bin/sh\necho 'Unknown encoder libx264' >&2\nexit 1\n");
    std::filesystem::permissions(bin + "/ffmpeg", std::filesystem::perms::owner_all);
    const char* path = std::getenv("PATH");
    PathOverride p(bin + ":" + std::string(path ? path : "/usr/bin:/bin"));
    std::filesystem::remove(dir + "/f_00.png");
    std::filesystem::remove(dir + "/f_01.png");
    r = run_ocular(base + " --movie '" + dir + "/m.mp4'");
    std::filesystem::remove_all(bin);
  }
  EXPECT_NE(r.exit_code, 0);
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(r.err.find("ffmpeg failed: Unknown encoder libx264"), std::string::npos) << r.err;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    EXPECT_EQ(e.path().extension(), ".png") << e.path();  // the images only
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace ocular::test
