// The report pictures and the HTML page: base64 (RFC 4648 vectors), PNG data URIs that
// decode back to the same pixels, colormaps, AOV pictures, histograms, and a page that
// is self-contained and shows what the report says.
#include "validate/report/html_report.h"

#include <gtest/gtest.h>
#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include <cmath>
#include <limits>
#include <regex>

#include "common/base/error.h"
#include "validate/report/aov_images.h"
#include "validate/report/png_data_uri.h"

namespace ocular::validate {
namespace {

std::string base64_decode(const std::string& s) {
  const std::string alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  uint32_t acc = 0;
  int bits = 0;
  for (char c : s) {
    if (c == '=') break;
    acc = acc << 6 | uint32_t(alphabet.find(c));
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out.push_back(char((acc >> bits) & 0xff));
    }
  }
  return out;
}

TEST(Base64, Rfc4648Vectors) {
  EXPECT_EQ(base64_encode(""), "");
  EXPECT_EQ(base64_encode("f"), "Zg==");
  EXPECT_EQ(base64_encode("fo"), "Zm8=");
  EXPECT_EQ(base64_encode("foo"), "Zm9v");
  EXPECT_EQ(base64_encode("foob"), "Zm9vYg==");
  EXPECT_EQ(base64_encode("fooba"), "Zm9vYmE=");
  EXPECT_EQ(base64_encode("foobar"), "Zm9vYmFy");
  std::string all;
  for (int i = 0; i < 256; ++i) all.push_back(char(i));
  EXPECT_EQ(base64_decode(base64_encode(all)), all);
}

TEST(PngDataUri, DecodesToTheSamePixels) {
  Rgb8Image img;
  img.width = 7;
  img.height = 5;
  for (int i = 0; i < 7 * 5 * 3; ++i) img.rgb.push_back(uint8_t(i * 37 % 256));
  const std::string uri = png_data_uri(img);
  const std::string prefix = "data:image/png;base64,";
  ASSERT_EQ(uri.rfind(prefix, 0), 0u);
  std::string bytes = base64_decode(uri.substr(prefix.size()));
  ASSERT_GT(bytes.size(), 8u);
  EXPECT_EQ(bytes.substr(1, 3), "PNG");
  OIIO::Filesystem::IOMemReader mem(bytes.data(), bytes.size());
  void* ptr = &mem;
  OIIO::ImageSpec config;
  config.attribute("oiio:ioproxy", OIIO::TypeDesc::PTR, &ptr);
  auto in = OIIO::ImageInput::open("x.png", &config);
  ASSERT_TRUE(in) << OIIO::geterror();
  EXPECT_EQ(in->spec().width, 7);
  EXPECT_EQ(in->spec().height, 5);
  ASSERT_EQ(in->spec().nchannels, 3);
  std::vector<uint8_t> back(img.rgb.size());
  ASSERT_TRUE(in->read_image(0, 0, 0, 3, OIIO::TypeDesc::UINT8, back.data()));
  EXPECT_EQ(back, img.rgb);
  Rgb8Image bad = img;
  bad.rgb.pop_back();
  EXPECT_THROW(png_data_uri(bad), InputError);
}

double lightness(const uint8_t c[3]) { return 0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2]; }

TEST(Colormaps, EndpointsAndMonotonicity) {
  uint8_t c[3], d[3];
  diverging_color(0.0, c);
  EXPECT_EQ(c[0], 247);
  EXPECT_EQ(c[1], 247);
  EXPECT_EQ(c[2], 247);
  diverging_color(-1.0, c);
  EXPECT_GT(c[2], c[0]);  // negative: blue
  diverging_color(1.0, c);
  EXPECT_GT(c[0], c[2]);  // positive: red
  diverging_color(5.0, d);  // clamped
  EXPECT_EQ(std::vector<uint8_t>(c, c + 3), std::vector<uint8_t>(d, d + 3));
  double last = -1;
  for (int i = 0; i <= 100; ++i) {  // sequential: lightness rises monotonically
    sequential_color(i / 100.0, c);
    EXPECT_GE(lightness(c), last) << i;
    last = lightness(c);
  }
  sequential_color(std::nan(""), c);  // NaN is the low end, not garbage
  sequential_color(0.0, d);
  EXPECT_EQ(std::vector<uint8_t>(c, c + 3), std::vector<uint8_t>(d, d + 3));
}

Frame two_pixel_frame() {
  Frame f;
  f.allocate(2, 1, true, true, true, false, true);
  f.rgba = {1, 0, 0, 1, 0.5f, 0.5f, 0.5f, 0};
  f.atom_id = {3, -1};
  f.ao = {0.25f, 1};
  f.z = {10, HUGE_VALF};
  f.normal = {0, 0, 1, 0, 0, 0};
  return f;
}

TEST(AovImages, PixelsAndNoData) {
  const Frame f = two_pixel_frame();
  const Rgb8Image col = color_image(f);
  EXPECT_EQ(col.rgb[0], 255);
  EXPECT_EQ(col.rgb[1], 0);
  EXPECT_EQ(col.rgb[3], 188);  // linear 0.5 -> sRGB 0.735
  const Rgb8Image ao = ao_image(f);
  EXPECT_EQ(ao.rgb[0], 64);  // AO is data: gray byte round(255 * AO), no transfer curve
  EXPECT_EQ(ao.rgb[3], NO_DATA[0]);
  const Rgb8Image n = normal_image(f);
  EXPECT_EQ(n.rgb[0], 128);
  EXPECT_EQ(n.rgb[2], 255);
  const Rgb8Image z = depth_image(f, 10, 20);
  EXPECT_EQ(z.rgb[0], 230);  // near: light
  Frame g = f;
  g.atom_id = {-1, 5};
  const Rgb8Image cov = coverage_image(f, g);
  EXPECT_EQ(cov.rgb[0], 220);  // reference only: red
  EXPECT_EQ(cov.rgb[5], 230);  // test only: blue
  Frame none = f;
  none.ao.clear();
  EXPECT_THROW(ao_image(none), InputError);
  const std::vector<float> v = {0.5f, std::numeric_limits<float>::quiet_NaN()};
  const Rgb8Image m = diverging_map(v, 2, 1, 0.5);
  uint8_t top[3];
  diverging_color(1.0, top);
  EXPECT_EQ(m.rgb[0], top[0]);
  EXPECT_EQ(m.rgb[3], NO_DATA[0]);
  EXPECT_THROW(sequential_map(v, 3, 1, 1.0), InputError);
}

TEST(Histogram, CountsBinsAndOutliers) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const Histogram h = histogram({-0.6f, -0.5f, -0.01f, 0.0f, 0.49f, 0.5f, nan}, -0.5, 0.5, 10);
  EXPECT_EQ(h.below, 1u);
  EXPECT_EQ(h.above, 1u);
  ASSERT_EQ(h.counts.size(), 10u);
  EXPECT_EQ(h.counts[0], 1u);
  EXPECT_EQ(h.counts[4], 1u);
  EXPECT_EQ(h.counts[5], 1u);
  EXPECT_EQ(h.counts[9], 1u);
  size_t total = 0;
  for (size_t c : h.counts) total += c;
  EXPECT_EQ(total, 4u);
  EXPECT_THROW(histogram({}, 1, 1, 10), InputError);
}

TEST(HtmlReport, SelfContainedAndComplete) {
  nlohmann::json report = {
      {"pass", false},
      {"options", {{"fault", "none"}}},
      {"scenes",
       {{{"name", "scene<1>"},
         {"source", "a.json"},
         {"pass", false},
         {"image", {{"width", 2}, {"height", 1}}},
         {"reference", {{"time_s", 1.0}}},
         {"parameters", {{"image", {{"width", 2}}}}},
         {"methods",
          {{{"ao_method", "object"},
            {"pass", false},
            {"metrics", {{"ao_mae", 0.2}, {"coverage_iou", 1.0}, {"time_ref_s", 1.0}, {"time_rt_s", 0.01}}},
            {"bounds", {{"ao_mae", {{"max", 0.1}, {"from", "$.validate.expect.object.ao_mae"}}}}},
            {"violations", {{{"metric", "ao_mae"}, {"message", "ao_mae = 0.2 > max 0.1 (x)"}}}},
            {"rt", {{"total_s", 0.01}}}}}}}}}};
  const Frame f = two_pixel_frame();
  HtmlScene sc;
  sc.reference.push_back({"ref color", png_data_uri(color_image(f)), {}});
  HtmlMethod m;
  m.images.push_back({"rt color", png_data_uri(color_image(f)), {}});
  m.heat_maps.push_back({"AO error", png_data_uri(diverging_map({0.1f, 0.f}, 2, 1, 0.5)),
                         {ColorBar::Diverging, -0.5, 0.5, ""}});
  m.ao_error = histogram({0.1f}, -0.5, 0.5, 50);
  sc.methods.push_back(m);
  const std::string html = html_report(report, {sc});
  EXPECT_EQ(html.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_EQ(html.find("http://"), std::string::npos);
  EXPECT_EQ(html.find("https://"), std::string::npos);
  EXPECT_EQ(html.find("<script"), std::string::npos);
  EXPECT_EQ(html.find("<link"), std::string::npos);
  // Every image is inline.
  std::regex img("<img src=\"([^\"]*)\"");
  int images = 0;
  for (auto it = std::sregex_iterator(html.begin(), html.end(), img); it != std::sregex_iterator(); ++it) {
    EXPECT_EQ((*it)[1].str().rfind("data:image/png;base64,", 0), 0u);
    ++images;
  }
  EXPECT_EQ(images, 3);
  EXPECT_NE(html.find("scene&lt;1&gt;"), std::string::npos);  // escaped
  EXPECT_EQ(html.find("scene<1>"), std::string::npos);
  EXPECT_NE(html.find("ao_mae = 0.2 &gt; max 0.1"), std::string::npos);
  EXPECT_NE(html.find("class=\"fail\">0.2"), std::string::npos);
  EXPECT_NE(html.find("<svg class=\"hist\""), std::string::npos);
  EXPECT_NE(html.find("<svg class=\"bar\""), std::string::npos);
  EXPECT_NE(html.find("FAIL"), std::string::npos);
  EXPECT_THROW(html_report(report, {}), InputError);
  EXPECT_EQ(html_escape("a&<>\"'"), "a&amp;&lt;&gt;&quot;&#39;");
}

}  // namespace
}  // namespace ocular::validate
