// FrameOutput: an EXR and its PNG are replaced together or not at all, and no
// non-finite value is ever written; read_exr refuses truncated files and non-finite
// values as the file's fault.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>

#include "common/base/error.h"
#include "common/render/image_io.h"
#include "tests/support/test_paths.h"

namespace ocular {
namespace {

namespace fs = std::filesystem;

Frame small_frame(float value) {
  Frame f;
  f.allocate(4, 3, true, true, true, true, true);
  for (size_t p = 0; p < f.pixel_count(); ++p) {
    for (int c = 0; c < 4; ++c) f.rgba[4 * p + size_t(c)] = value;
    f.z[p] = p == 0 ? std::numeric_limits<float>::infinity() : 5.0f;  // +inf Z: the background, allowed
  }
  return f;
}

std::string read_all(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), {});
}

TEST(FrameOutput, WritesBothOrNeither) {
  const std::string dir = test::make_temp_dir("frame_output");
  const std::string exr = dir + "/a.exr", png = dir + "/a.png";
  FrameOutput(exr, png).write(small_frame(0.5f));
  const std::string old_exr = read_all(exr), old_png = read_all(png);
  ASSERT_FALSE(old_exr.empty());
  ASSERT_FALSE(old_png.empty());
  // A frame with a NaN fails the write: neither file changes and no temporary is left.
  Frame bad = small_frame(0.25f);
  bad.rgba[5] = std::nanf("");
  {
    FrameOutput out(exr, png);
    EXPECT_THROW(out.write(bad), std::runtime_error);
  }
  EXPECT_EQ(read_all(exr), old_exr);
  EXPECT_EQ(read_all(png), old_png);
  size_t n = 0;
  for (const auto& e : fs::directory_iterator(dir)) n += e.is_regular_file() ? 1 : 0;
  EXPECT_EQ(n, 2u);
  fs::remove_all(dir);
}

TEST(FrameOutput, NonFiniteValuesAreNeverWritten) {
  const std::string dir = test::make_temp_dir("frame_output_inf");
  Frame f = small_frame(0.5f);
  f.ao[3] = std::numeric_limits<float>::infinity();
  try {
    write_exr(f, dir + "/x.exr");
    ADD_FAILURE() << "an AO of inf was written";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("AO plane holds inf at pixel (3, 0)"), std::string::npos) << e.what();
  }
  Frame g = small_frame(0.5f);
  g.z[2] = -std::numeric_limits<float>::infinity();  // only +inf is the background
  EXPECT_THROW(write_png(g, dir + "/x.png"), std::runtime_error);
  EXPECT_FALSE(fs::exists(dir + "/x.exr"));
  EXPECT_FALSE(fs::exists(dir + "/x.png"));
  fs::remove_all(dir);
}

TEST(FrameOutput, UnwritableOutputsFailAtConstruction) {
  const std::string dir = test::make_temp_dir("frame_output_bad");
  fs::create_directory(dir + "/b.png");
  EXPECT_THROW(FrameOutput(dir + "/b.exr", dir + "/b.png"), InputError);
  EXPECT_THROW(FrameOutput(dir + "/no/c.exr", dir + "/no/c.png"), InputError);
  EXPECT_FALSE(fs::exists(dir + "/b.exr"));
  fs::remove_all(dir);
}

TEST(ReadExr, TruncatedFilesAreInputErrors) {
  const std::string dir = test::make_temp_dir("read_exr_trunc");
  write_exr(small_frame(0.5f), dir + "/a.exr");
  const std::string bytes = read_all(dir + "/a.exr");
  for (size_t keep : {bytes.size() / 2, size_t(40), size_t(0)}) {
    test::write_file(dir + "/t.exr", bytes.substr(0, keep));
    EXPECT_THROW(read_exr(dir + "/t.exr"), InputError) << keep;
  }
  EXPECT_THROW(read_exr(dir), InputError);
  EXPECT_THROW(read_exr(dir + "/none.exr"), InputError);
  fs::remove_all(dir);
}

TEST(ReadExr, AttributeSizesBeyondTheFileAreRefusedBeforeOpenExrAllocatesThem) {
  // Found by fuzzing: a 15-byte file declaring a 1.7 GB attribute made OpenEXR allocate it.
  const std::string dir = test::make_temp_dir("read_exr_header");
  const std::string tiny("\x76\x2f\x31\x01\x02\x00\x00\x00" "e\0\0" "\x00\x00\x6e\x67", 15);
  test::write_file(dir + "/t.exr", tiny);
  try {
    read_exr(dir + "/t.exr");
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("corrupt EXR header: attribute \"e\" claims 1735262208 bytes"),
              std::string::npos)
        << e.what();
  }
  write_exr(small_frame(0.5f), dir + "/a.exr");
  EXPECT_NO_THROW(read_exr(dir + "/a.exr"));  // a real header passes the walk
  fs::remove_all(dir);
}

}  // namespace
}  // namespace ocular
