// Linear RGB colors and the color schemes of representations.
#pragma once
#include <string>

namespace ocular {

struct Rgb {
  float r = 0, g = 0, b = 0;
  constexpr Rgb() = default;
  constexpr Rgb(float r_, float g_, float b_) : r(r_), g(g_), b(b_) {}
  constexpr bool operator==(const Rgb& o) const { return r == o.r && g == o.g && b == o.b; }
};

// sRGB transfer functions (IEC 61966-2-1), for PNG and for colors given by users as sRGB.
float srgb_to_linear(float c);
float linear_to_srgb(float c);
// "#rrggbb" (sRGB) -> linear; throws InputError naming `where` on a malformed string.
Rgb parse_hex_color(const std::string& hex, const std::string& where);

}  // namespace ocular
