// EXR/PNG output (docs/aovs.md): channel names, bit-exact values read back through
// OpenImageIO directly, the PNG sRGB encoding, metadata, and atomic writes.
#include "common/render/image_io.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <OpenImageIO/imageio.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>

#include "common/base/color.h"
#include "common/base/error.h"
#include "tests/support/test_paths.h"

namespace ocular {
namespace {

namespace fs = std::filesystem;

const float INF = std::numeric_limits<float>::infinity();

// A 3x2 frame with every plane; pixel (2, 1) is background.
Frame synthetic_frame() {
  Frame f;
  f.allocate(3, 2, true, true, true, true, true);
  for (size_t p = 0; p + 1 < f.pixel_count(); ++p) {
    const float v = float(p);
    for (int c = 0; c < 4; ++c) f.rgba[4 * p + size_t(c)] = 0.1f * v + 0.01f * float(c) + 1e-7f;
    f.z[p] = 10.0f + v / 3.0f;
    f.normal[3 * p + 0] = 0.6f;
    f.normal[3 * p + 1] = -0.8f;
    f.normal[3 * p + 2] = 0.0f;
    f.ao[p] = 1.0f / (v + 2.0f);
    f.ao_stderr[p] = 1e-3f * v;
    f.albedo[3 * p + 0] = 0.25f;
    f.albedo[3 * p + 1] = 0.5f + v / 7.0f;
    f.albedo[3 * p + 2] = 0.75f;
    f.atom_id[p] = int32_t(p == 0 ? 16777215 : 7 * p);
  }
  f.rgba[4 * 5 + 0] = f.rgba[4 * 5 + 1] = f.rgba[4 * 5 + 2] = 1.0f;  // composited background
  f.metadata["ocular:backend"] = "ref";
  f.metadata["ocular:scene"] = "crambin \"quoted\" \xc3\xa5";
  return f;
}

bool same_bits(float a, float b) { return std::memcmp(&a, &b, sizeof a) == 0; }

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::set<std::string> listing(const std::string& dir) {
  std::set<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.insert(e.path().filename().string());
  return names;
}

template <typename Fn>
std::string error_of(Fn fn) {
  try {
    fn();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "(no error)";
}

const std::vector<std::string> ALL_CHANNELS = {"R",        "G",        "B",        "A",      "Z",
                                               "N.X",      "N.Y",      "N.Z",      "AO",     "AO_stderr",
                                               "albedo.R", "albedo.G", "albedo.B", "atom_id"};

TEST(ImageIo, ChannelNamesAndOrderGivenToTheWriter) {
  Frame f = synthetic_frame();
  EXPECT_EQ(exr_channel_names(f), ALL_CHANNELS);
  Frame g;
  g.allocate(2, 2, false, false, false, false, true);
  EXPECT_EQ(exr_channel_names(g), (std::vector<std::string>{"R", "G", "B", "A", "atom_id"}));
  g.allocate(2, 2, false, true, true, false, false);
  EXPECT_EQ(exr_channel_names(g),
            (std::vector<std::string>{"R", "G", "B", "A", "N.X", "N.Y", "N.Z", "AO", "AO_stderr"}));
}

TEST(ImageIo, ExrReadBackThroughOiioIsBitExact) {
  const std::string dir = test::make_temp_dir("image_io");
  const std::string path = dir + "/frame.exr";
  const Frame f = synthetic_frame();
  write_exr(f, path);
  EXPECT_EQ(listing(dir), (std::set<std::string>{"frame.exr"}));

  auto in = OIIO::ImageInput::open(path);
  ASSERT_TRUE(in) << OIIO::geterror();
  const OIIO::ImageSpec spec = in->spec();
  EXPECT_STREQ(in->format_name(), "openexr");
  EXPECT_EQ(spec.width, 3);
  EXPECT_EQ(spec.height, 2);
  EXPECT_EQ(spec.nchannels, 14);
  EXPECT_EQ(in->current_subimage(), 0);
  EXPECT_FALSE(in->seek_subimage(1, 0));  // one part
  // Exactly these names. OpenEXR stores channels sorted by name and OIIO presents them
  // as R G B A, then Z, then the others: the names are what a reader relies on.
  EXPECT_EQ(std::set<std::string>(spec.channelnames.begin(), spec.channelnames.end()),
            std::set<std::string>(ALL_CHANNELS.begin(), ALL_CHANNELS.end()));
  ASSERT_GE(spec.channelnames.size(), 5u);
  EXPECT_EQ(std::vector<std::string>(spec.channelnames.begin(), spec.channelnames.begin() + 5),
            (std::vector<std::string>{"R", "G", "B", "A", "Z"}));
  EXPECT_EQ(spec.alpha_channel, 3);
  EXPECT_EQ(spec.z_channel, 4);
  EXPECT_EQ(spec.format, OIIO::TypeDesc::FLOAT);
  for (int c = 0; c < spec.nchannels; ++c) EXPECT_EQ(spec.channelformat(c), OIIO::TypeDesc::FLOAT) << c;
  EXPECT_EQ(spec.get_string_attribute("compression"), "zip");
  EXPECT_EQ(spec.get_string_attribute("ocular:backend"), "ref");
  EXPECT_EQ(spec.get_string_attribute("ocular:scene"), f.metadata.at("ocular:scene"));

  std::vector<float> px(6 * 14);
  ASSERT_TRUE(in->read_image(0, 0, 0, 14, OIIO::TypeDesc::FLOAT, px.data())) << in->geterror();
  auto at = [&](size_t p, const std::string& name) {
    for (size_t c = 0; c < spec.channelnames.size(); ++c)
      if (spec.channelnames[c] == name) return px[p * 14 + c];
    ADD_FAILURE() << "no channel " << name;
    return 0.0f;
  };
  const char* rgba[] = {"R", "G", "B", "A"};
  const char* xyz[] = {"N.X", "N.Y", "N.Z"};
  const char* alb[] = {"albedo.R", "albedo.G", "albedo.B"};
  for (size_t p = 0; p < 6; ++p) {
    // RGB premultiplied over no background: the Frame's white background taken out.
    const float a = f.rgba[4 * p + 3];
    for (size_t c = 0; c < 3; ++c)
      EXPECT_TRUE(same_bits(at(p, rgba[c]), f.rgba[4 * p + c] - (1.0f - a) * 1.0f)) << p << rgba[c];
    EXPECT_TRUE(same_bits(at(p, "A"), a)) << p;
    for (size_t c = 0; c < 3; ++c) EXPECT_TRUE(same_bits(at(p, xyz[c]), f.normal[3 * p + c])) << p << xyz[c];
    for (size_t c = 0; c < 3; ++c) EXPECT_TRUE(same_bits(at(p, alb[c]), f.albedo[3 * p + c])) << p << alb[c];
    EXPECT_TRUE(same_bits(at(p, "Z"), f.z[p])) << p;
    EXPECT_TRUE(same_bits(at(p, "AO"), f.ao[p])) << p;
    EXPECT_TRUE(same_bits(at(p, "AO_stderr"), f.ao_stderr[p])) << p;
    EXPECT_TRUE(same_bits(at(p, "atom_id"), float(f.atom_id[p]))) << p;
  }
  // Background pixel (2, 1) and the largest exact id.
  EXPECT_EQ(at(5, "Z"), INF);
  EXPECT_EQ(at(5, "atom_id"), -1.0f);
  EXPECT_EQ(at(5, "A"), 0.0f);
  for (const char* c : {"R", "G", "B"}) EXPECT_EQ(at(5, c), 0.0f) << c;  // not (1, 1, 1, 0): composites cleanly
  EXPECT_EQ(spec.get_string_attribute("ocular:background"), "1 1 1");
  EXPECT_EQ(at(5, "AO"), 1.0f);
  EXPECT_EQ(at(0, "atom_id"), 16777215.0f);
  in->close();
  fs::remove_all(dir);
}

TEST(ImageIo, ReadExrRoundTripsEveryPlaneAndTheMetadata) {
  const std::string dir = test::make_temp_dir("image_io");
  const Frame f = synthetic_frame();
  write_exr(f, dir + "/a.exr");
  Frame g = read_exr(dir + "/a.exr");
  EXPECT_EQ(g.width, 3);
  EXPECT_EQ(g.height, 2);
  auto bits_equal = [](const std::vector<float>& a, const std::vector<float>& b) {
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0;
  };
  // RGB composited again over the background the file names: equal to float rounding.
  ASSERT_EQ(g.rgba.size(), f.rgba.size());
  for (size_t k = 0; k < f.rgba.size(); ++k) EXPECT_NEAR(g.rgba[k], f.rgba[k], 1e-6) << k;
  EXPECT_EQ(g.background, f.background);
  EXPECT_FALSE(g.transparent);
  EXPECT_TRUE(bits_equal(g.z, f.z));
  EXPECT_TRUE(bits_equal(g.normal, f.normal));
  EXPECT_TRUE(bits_equal(g.ao, f.ao));
  EXPECT_TRUE(bits_equal(g.ao_stderr, f.ao_stderr));
  EXPECT_TRUE(bits_equal(g.albedo, f.albedo));
  EXPECT_EQ(g.atom_id, f.atom_id);
  EXPECT_EQ(g.metadata, f.metadata);

  // Only the planes that were written come back.
  Frame h;
  h.allocate(4, 1, true, false, false, false, false);
  write_exr(h, dir + "/b.exr");
  Frame k = read_exr(dir + "/b.exr");
  EXPECT_EQ(k.rgba, h.rgba);
  EXPECT_EQ(k.z, h.z);
  EXPECT_TRUE(k.normal.empty() && k.ao.empty() && k.ao_stderr.empty() && k.albedo.empty() &&
              k.atom_id.empty());
  EXPECT_TRUE(k.metadata.empty());
  auto in = OIIO::ImageInput::open(dir + "/b.exr");
  ASSERT_TRUE(in);
  EXPECT_EQ(in->spec().channelnames, (std::vector<std::string>{"R", "G", "B", "A", "Z"}));
  EXPECT_EQ(in->spec().z_channel, 4);
  in.reset();

  EXPECT_EQ(error_of([&] { read_exr(dir + "/none.exr"); }), dir + "/none.exr: no such file");
  write_png(f, dir + "/c.png");
  EXPECT_EQ(error_of([&] { read_exr(dir + "/c.png"); }), dir + "/c.png: not an OpenEXR file (png)");
  fs::remove_all(dir);
}

// Linear value whose sRGB encoding is exactly k / 255 (double-precision formula).
double linear_for_byte(int k) {
  const double s = k / 255.0;
  return s <= 0.04045 ? s / 12.92 : std::pow((s + 0.055) / 1.055, 2.4);
}

TEST(ImageIo, PngIsEightBitSrgbRgb) {
  const std::string dir = test::make_temp_dir("image_io");
  Frame f;
  f.allocate(256, 2, false, false, false, false, false);
  for (int k = 0; k < 256; ++k) {
    for (int c = 0; c < 3; ++c)
      f.rgba[4 * size_t(k) + size_t(c)] = float(linear_for_byte(c == 1 ? 255 - k : k));
    f.rgba[4 * size_t(k) + 3] = 0.5f;
  }
  // (NaN and inf are never written: FrameOutputTest.)
  const float row2[] = {-0.5f, 2.0f, 0.0f, 0.5f, 0.0031308f, 1e-4f, 1e6f, 0.2f};
  for (size_t i = 0; i < 8; ++i)
    for (size_t c = 0; c < 3; ++c) f.rgba[4 * (256 + i) + c] = row2[i];
  write_png(f, dir + "/p.png");
  auto in = OIIO::ImageInput::open(dir + "/p.png");
  ASSERT_TRUE(in) << OIIO::geterror();
  EXPECT_EQ(in->spec().nchannels, 3);
  EXPECT_EQ(in->spec().format, OIIO::TypeDesc::UINT8);
  std::vector<uint8_t> px(256 * 2 * 3);
  ASSERT_TRUE(in->read_image(0, 0, 0, 3, OIIO::TypeDesc::UINT8, px.data()));
  for (int k = 0; k < 256; ++k) {
    EXPECT_EQ(px[3 * size_t(k) + 0], k);
    EXPECT_EQ(px[3 * size_t(k) + 1], 255 - k);
    EXPECT_EQ(px[3 * size_t(k) + 2], k);
  }
  auto expected = [](double c) {
    if (!(c > 0)) return 0;
    double s = c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1 / 2.4) - 0.055;
    return int(std::lround(std::fmin(s, 1.0) * 255.0));
  };
  const int want[] = {0, 255, 0, 188, 10, 0, 255, 124};
  for (size_t i = 0; i < 8; ++i) {
    EXPECT_EQ(want[i], expected(row2[i])) << i;
    for (size_t c = 0; c < 3; ++c) EXPECT_EQ(px[3 * (256 + i) + c], want[i]) << i;
  }
  // The rest of row 1 is black (rgba 0).
  EXPECT_EQ(px[3 * (256 + 100)], 0);
  fs::remove_all(dir);
}

// A transparent Frame (RGB premultiplied, composited over black): the EXR holds it as is
// and says "transparent"; the PNG is RGBA with unassociated alpha (RGB / A), 8 or 16 bits,
// and both carry the resolution.
TEST(ImageIo, TransparentBackgroundPngHasStraightAlphaAndDepthAndDpi) {
  const std::string dir = test::make_temp_dir("image_io");
  Frame f;
  f.allocate(4, 1, false, false, false, false, false);
  f.transparent = true;
  f.background = Rgb(0, 0, 0);
  const float lin = float(linear_for_byte(200));
  const float alpha[] = {0.0f, 1.0f, 0.5f, 0.25f};
  for (size_t p = 0; p < 4; ++p) {
    for (size_t c = 0; c < 3; ++c) f.rgba[4 * p + c] = lin * alpha[p];  // premultiplied
    f.rgba[4 * p + 3] = alpha[p];
  }
  for (int bits : {8, 16}) {
    ImageOutputOptions opt;
    opt.png_bits = bits;
    opt.dpi = 300;
    const std::string base = dir + "/t" + std::to_string(bits);
    FrameOutput(base + ".exr", base + ".png", opt).write(f);
    OIIO::ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1);  // the file's values (OIIO premultiplies by default)
    auto in = OIIO::ImageInput::open(base + ".png", &config);
    ASSERT_TRUE(in) << OIIO::geterror();
    const OIIO::ImageSpec spec = in->spec();
    EXPECT_EQ(spec.nchannels, 4);
    EXPECT_EQ(spec.format, bits == 16 ? OIIO::TypeDesc::UINT16 : OIIO::TypeDesc::UINT8);
    EXPECT_NEAR(spec.get_float_attribute("XResolution"), 300.0f, 0.01f);
    std::vector<float> px(16);
    ASSERT_TRUE(in->read_image(0, 0, 0, 4, OIIO::TypeDesc::FLOAT, px.data()));
    const double step = bits == 16 ? 1.0 / 65535 : 1.0 / 255;
    EXPECT_EQ(px[0], 0.0f);  // nothing there: black, alpha 0
    EXPECT_EQ(px[3], 0.0f);
    for (size_t p = 1; p < 4; ++p) {
      for (size_t c = 0; c < 3; ++c) EXPECT_NEAR(px[4 * p + c], 200.0 / 255, step) << bits << " " << p;
      EXPECT_NEAR(px[4 * p + 3], alpha[p], step / 2 + 1e-7) << bits << " " << p;
    }
    in.reset();
    Frame g = read_exr(base + ".exr");
    EXPECT_TRUE(g.transparent);
    EXPECT_EQ(g.rgba, f.rgba);  // premultiplied in the file and in memory: bit for bit
  }
  EXPECT_THROW(FrameOutput(dir + "/x.exr", dir + "/x.png", ImageOutputOptions{12, 72}), InputError);
  fs::remove_all(dir);
}

// An opaque background: the file holds RGB - (1 - A) background, which a compositor's
// "over" turns back into the render over that background.
TEST(ImageIo, ExrOverItsBackgroundGivesTheRender) {
  const std::string dir = test::make_temp_dir("image_io");
  Frame f;
  f.allocate(3, 1, false, false, false, false, false);
  f.background = Rgb(0.2f, 0.4f, 0.9f);
  const float alpha[] = {0.0f, 1.0f, 0.375f};
  for (size_t p = 0; p < 3; ++p) {
    const float shade[] = {0.5f, 0.25f, 0.125f};
    for (size_t c = 0; c < 3; ++c) {
      const float bg = c == 0 ? 0.2f : c == 1 ? 0.4f : 0.9f;
      f.rgba[4 * p + c] = alpha[p] * shade[c] + (1 - alpha[p]) * bg;
    }
    f.rgba[4 * p + 3] = alpha[p];
  }
  write_exr(f, dir + "/o.exr");
  auto in = OIIO::ImageInput::open(dir + "/o.exr");
  ASSERT_TRUE(in);
  std::vector<float> px(12);
  ASSERT_TRUE(in->read_image(0, 0, 0, 4, OIIO::TypeDesc::FLOAT, px.data()));
  for (size_t c = 0; c < 4; ++c) EXPECT_EQ(px[c], 0.0f) << c;  // background pixel: (0, 0, 0, 0)
  const float shade[] = {0.5f, 0.25f, 0.125f};
  for (size_t p = 1; p < 3; ++p)
    for (size_t c = 0; c < 3; ++c) EXPECT_NEAR(px[4 * p + c], alpha[p] * shade[c], 1e-6) << p << c;
  in.reset();
  const Frame g = read_exr(dir + "/o.exr");
  EXPECT_EQ(g.background, f.background);
  for (size_t k = 0; k < 12; ++k) EXPECT_NEAR(g.rgba[k], f.rgba[k], 1e-6) << k;
  fs::remove_all(dir);
}

TEST(ImageIo, FailedWritesLeaveTheOldFileAndNoTemporary) {
  const std::string dir = test::make_temp_dir("image_io");
  const Frame good = synthetic_frame();
  write_exr(good, dir + "/out.exr");
  write_png(good, dir + "/out.png");
  const std::string old_exr = slurp(dir + "/out.exr"), old_png = slurp(dir + "/out.png");
  ASSERT_FALSE(old_exr.empty());

  Frame bad = good;
  bad.normal.resize(5);
  const std::string msg = "inconsistent Frame: normal has 5 values, expected 0 or 18 for 3x2";
  EXPECT_EQ(error_of([&] { write_exr(bad, dir + "/out.exr"); }), dir + "/out.exr: " + msg);
  EXPECT_EQ(error_of([&] { write_png(bad, dir + "/out.png"); }), dir + "/out.png: " + msg);
  Frame bad_id = good;
  bad_id.atom_id[1] = 16777216;
  EXPECT_EQ(error_of([&] { write_exr(bad_id, dir + "/out.exr"); }),
            dir +
                "/out.exr: inconsistent Frame: atom_id 16777216 is outside -1..2^24-1 (not exact as a float "
                "channel)");
  Frame bad_key = good;
  bad_key.metadata["compression"] = "none";
  EXPECT_EQ(error_of([&] { write_exr(bad_key, dir + "/out.exr"); }),
            dir +
                "/out.exr: inconsistent Frame: metadata key \"compression\" must look like "
                "\"namespace:name\" (not oiio: or openexr:)");
  Frame empty;
  EXPECT_EQ(error_of([&] { write_exr(empty, dir + "/out.exr"); }),
            dir + "/out.exr: inconsistent Frame: size 0x0 is empty");
  EXPECT_THROW(write_exr(bad, dir + "/out.exr"), InputError);
  EXPECT_EQ(slurp(dir + "/out.exr"), old_exr);
  EXPECT_EQ(slurp(dir + "/out.png"), old_png);
  EXPECT_EQ(listing(dir), (std::set<std::string>{"out.exr", "out.png"}));

  // The target is a folder: refused, nothing is created.
  fs::create_directory(dir + "/taken.exr");
  std::string e = error_of([&] { write_exr(good, dir + "/taken.exr"); });
  // (Refused before anything is written: the target is a folder.)
  EXPECT_EQ(e, dir + "/taken.exr: is a folder, not an output file name");
  EXPECT_THROW(write_exr(good, dir + "/taken.exr"), InputError);
  EXPECT_EQ(listing(dir), (std::set<std::string>{"out.exr", "out.png", "taken.exr"}));
  EXPECT_TRUE(fs::is_empty(dir + "/taken.exr"));

  // An unwritable folder (not testable as root, who may write anywhere).
  fs::create_directory(dir + "/ro");
  test::write_file(dir + "/ro/out.exr", "old");
  fs::permissions(dir + "/ro", fs::perms::owner_read | fs::perms::owner_exec);
  if (::access((dir + "/ro").c_str(), W_OK) != 0) {
    EXPECT_THROW(write_exr(good, dir + "/ro/out.exr"), InputError);
    EXPECT_EQ(slurp(dir + "/ro/out.exr"), "old");
    EXPECT_EQ(listing(dir + "/ro"), (std::set<std::string>{"out.exr"}));
  }
  fs::permissions(dir + "/ro", fs::perms::owner_all);

  // OpenImageIO cannot create the temporary (no files can be made in /proc, not even by root).
  if (fs::is_directory("/proc/self")) {
    e = error_of([&] { write_exr(good, "/proc/ocular_image_io_test.exr"); });
    EXPECT_EQ(e.rfind("/proc/ocular_image_io_test.exr: cannot create a file in /proc", 0), 0u) << e;
    EXPECT_THROW(write_png(good, "/proc/ocular_image_io_test.png"), InputError);
  }

  // A successful write replaces the old file.
  Frame other;
  other.allocate(1, 1, false, false, false, false, false);
  write_exr(other, dir + "/out.exr");
  EXPECT_NE(slurp(dir + "/out.exr"), old_exr);
  EXPECT_EQ(read_exr(dir + "/out.exr").width, 1);
  EXPECT_EQ(listing(dir), (std::set<std::string>{"out.exr", "out.png", "ro", "taken.exr"}));
  fs::remove_all(dir);
}

TEST(ImageIo, OutputPathErrors) {
  const std::string dir = test::make_temp_dir("image_io");
  const Frame f = synthetic_frame();
  EXPECT_EQ(error_of([&] { write_exr(f, dir + "/no/such/out.exr"); }),
            dir + "/no/such/out.exr: output folder \"" + dir + "/no/such\" does not exist");
  EXPECT_THROW(write_png(f, dir + "/missing/out.png"), InputError);
  EXPECT_EQ(error_of([&] { write_exr(f, dir + "/out.png"); }),
            dir + "/out.png: expected a file name ending in .exr");
  EXPECT_EQ(error_of([&] { write_png(f, dir + "/out"); }), dir + "/out: expected a file name ending in .png");
  write_exr(f, dir + "/UPPER.EXR");
  EXPECT_EQ(listing(dir), (std::set<std::string>{"UPPER.EXR"}));
  fs::remove_all(dir);
}

TEST(Frame, AllocateFillsTheBackground) {
  Frame f;
  f.allocate(4, 3, true, true, true, true, true);
  EXPECT_EQ(f.pixel_count(), 12u);
  EXPECT_EQ(f.rgba, std::vector<float>(48, 0.0f));
  EXPECT_EQ(f.z, std::vector<float>(12, INF));
  EXPECT_EQ(f.normal, std::vector<float>(36, 0.0f));
  EXPECT_EQ(f.ao, std::vector<float>(12, 1.0f));
  EXPECT_EQ(f.ao_stderr, std::vector<float>(12, 0.0f));
  EXPECT_EQ(f.albedo, std::vector<float>(36, 0.0f));
  EXPECT_EQ(f.atom_id, std::vector<int32_t>(12, -1));
  f.allocate(2, 2, false, false, true, false, false);
  EXPECT_EQ(f.width, 2);
  EXPECT_EQ(f.rgba.size(), 16u);
  EXPECT_TRUE(f.z.empty() && f.normal.empty() && f.albedo.empty() && f.atom_id.empty());
  EXPECT_EQ(f.ao.size(), 4u);
  EXPECT_EQ(f.ao_stderr.size(), 4u);
  EXPECT_THROW(f.allocate(-1, 2, false, false, false, false, false), InputError);
}

}  // namespace
}  // namespace ocular
