#include "validate/report/aov_images.h"

#include <algorithm>
#include <cmath>

#include "common/base/color.h"
#include "common/base/error.h"

namespace ocular::validate {

namespace {

uint8_t to_byte(double v) { return uint8_t(std::lround(std::clamp(v, 0.0, 1.0) * 255.0)); }

void srgb_bytes(double r, double g, double b, uint8_t* out) {
  out[0] = to_byte(linear_to_srgb(float(std::clamp(r, 0.0, 1.0))));
  out[1] = to_byte(linear_to_srgb(float(std::clamp(g, 0.0, 1.0))));
  out[2] = to_byte(linear_to_srgb(float(std::clamp(b, 0.0, 1.0))));
}

// Piecewise-linear interpolation between sRGB anchors at equal spacing.
template <size_t N>
void ramp(const uint8_t (&anchors)[N][3], double t, uint8_t out[3]) {
  t = std::clamp(std::isfinite(t) ? t : 0.0, 0.0, 1.0) * double(N - 1);
  const size_t i = std::min(size_t(t), N - 2);
  const double f = t - double(i);
  for (int c = 0; c < 3; ++c) out[c] = uint8_t(std::lround(anchors[i][c] * (1 - f) + anchors[i + 1][c] * f));
}

Rgb8Image blank(int w, int h) {
  Rgb8Image img;
  img.width = w;
  img.height = h;
  img.rgb.resize(size_t(w) * size_t(h) * 3);
  for (size_t p = 0; p < size_t(w) * size_t(h); ++p) std::copy(NO_DATA, NO_DATA + 3, &img.rgb[3 * p]);
  return img;
}

void need(bool present, const char* what) {
  if (!present) throw InputError(std::string("report image: the frame has no ") + what + " plane");
}

template <typename F>
Rgb8Image per_covered_pixel(const Frame& f, F&& paint) {
  Rgb8Image img = blank(f.width, f.height);
  const std::vector<uint8_t> cov = coverage(f);
  for (size_t p = 0; p < f.pixel_count(); ++p)
    if (cov[p]) paint(p, &img.rgb[3 * p]);
  return img;
}

Rgb8Image map_image(const std::vector<float>& v, int w, int h, double max, bool signed_map) {
  if (v.size() != size_t(w) * size_t(h)) throw InputError("report image: the map has the wrong size");
  Rgb8Image img = blank(w, h);
  const double scale = max > 0 ? 1.0 / max : 0.0;
  for (size_t p = 0; p < v.size(); ++p) {
    if (!std::isfinite(v[p])) continue;
    if (signed_map)
      diverging_color(v[p] * scale, &img.rgb[3 * p]);
    else
      sequential_color(v[p] * scale, &img.rgb[3 * p]);
  }
  return img;
}

}  // namespace

void sequential_color(double t, uint8_t out[3]) {
  static const uint8_t anchors[6][3] = {{0, 0, 4}, {66, 10, 104}, {147, 38, 103}, {221, 81, 58}, {252, 165, 10},
                                        {252, 255, 164}};
  ramp(anchors, t, out);
}

void diverging_color(double t, uint8_t out[3]) {
  static const uint8_t anchors[5][3] = {{33, 102, 172}, {146, 197, 222}, {247, 247, 247}, {244, 165, 130},
                                        {178, 24, 43}};
  ramp(anchors, (std::isfinite(t) ? t : 0.0) * 0.5 + 0.5, out);
}

Rgb8Image color_image(const Frame& f) {
  Rgb8Image img = blank(f.width, f.height);
  for (size_t p = 0; p < f.pixel_count(); ++p)
    srgb_bytes(f.rgba[4 * p], f.rgba[4 * p + 1], f.rgba[4 * p + 2], &img.rgb[3 * p]);
  return img;
}

Rgb8Image ao_image(const Frame& f) {
  need(!f.ao.empty(), "AO");
  return per_covered_pixel(f, [&](size_t p, uint8_t* o) {
    const uint8_t g = to_byte(f.ao[p]);
    o[0] = o[1] = o[2] = g;
  });
}

Rgb8Image normal_image(const Frame& f) {
  need(!f.normal.empty(), "N");
  return per_covered_pixel(f, [&](size_t p, uint8_t* o) {
    for (int c = 0; c < 3; ++c) o[c] = to_byte(0.5 * (double(f.normal[3 * p + size_t(c)]) + 1.0));
  });
}

Rgb8Image depth_image(const Frame& f, double z_near_A, double z_far_A) {
  need(!f.z.empty(), "Z");
  const double span = z_far_A > z_near_A ? z_far_A - z_near_A : 1.0;
  return per_covered_pixel(f, [&](size_t p, uint8_t* o) {
    if (!std::isfinite(f.z[p])) return;
    const uint8_t g = to_byte(0.9 - 0.8 * (double(f.z[p]) - z_near_A) / span);
    o[0] = o[1] = o[2] = g;
  });
}

Rgb8Image coverage_image(const Frame& ref, const Frame& test) {
  if (ref.width != test.width || ref.height != test.height) throw InputError("report image: frames differ in size");
  const std::vector<uint8_t> a = coverage(ref), b = coverage(test);
  Rgb8Image img = blank(ref.width, ref.height);
  for (size_t p = 0; p < a.size(); ++p) {
    uint8_t* o = &img.rgb[3 * p];
    const uint8_t both[3] = {150, 150, 150}, only_ref[3] = {220, 30, 30}, only_test[3] = {30, 80, 230},
                  none[3] = {255, 255, 255};
    const uint8_t* c = a[p] && b[p] ? both : a[p] ? only_ref : b[p] ? only_test : none;
    std::copy(c, c + 3, o);
  }
  return img;
}

Rgb8Image sequential_map(const std::vector<float>& v, int width, int height, double max) {
  return map_image(v, width, height, max, false);
}

Rgb8Image diverging_map(const std::vector<float>& v, int width, int height, double max) {
  return map_image(v, width, height, max, true);
}

}  // namespace ocular::validate
