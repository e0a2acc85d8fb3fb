// 8-bit pictures of a Frame's AOVs and of the differences between two frames, for the
// HTML report (validate/report/html_report.h): what a person looks at next to the numbers.
// Uncovered pixels are drawn in a fixed neutral color (NO_DATA) so that they are never
// mistaken for a value of the scale.
#pragma once
#include <cstdint>
#include <vector>

#include "common/render/frame.h"
#include "validate/metrics/image_metrics.h"

namespace ocular::validate {

struct Rgb8Image {
  int width = 0, height = 0;
  std::vector<uint8_t> rgb;  // 3 bytes a pixel, sRGB, row-major from the top
};

constexpr uint8_t NO_DATA[3] = {40, 44, 56};

// Colormaps, t clamped to their domain; sRGB bytes.
//  sequential: t in [0, 1], dark blue -> purple -> orange -> light yellow (monotonic
//              lightness, like "inferno"), for magnitudes;
//  diverging:  t in [-1, 1], blue (-1) -> white (0) -> red (+1), for signed errors.
void sequential_color(double t, uint8_t out[3]);
void diverging_color(double t, uint8_t out[3]);

Rgb8Image color_image(const Frame& f);              // the color, sRGB-encoded
Rgb8Image ao_image(const Frame& f);                 // AO as gray byte round(255·AO), no transfer curve; needs AO
Rgb8Image normal_image(const Frame& f);             // (n + 1) / 2 as RGB; needs N
Rgb8Image depth_image(const Frame& f, double z_near_A, double z_far_A);  // near light, far dark; needs Z
// Covered in both: gray; only in the reference: red; only in the test: blue; neither: white.
Rgb8Image coverage_image(const Frame& ref, const Frame& test);
// A per-pixel map (NaN = not compared) through a colormap: sequential over [0, max] or
// diverging over [-max, max].
Rgb8Image sequential_map(const std::vector<float>& v, int width, int height, double max);
Rgb8Image diverging_map(const std::vector<float>& v, int width, int height, double max);

}  // namespace ocular::validate
