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

// A named color's sRGB components (0..1): PyMOL's and X11's names (docs/colors.md),
// matched case-insensitively with blanks, '_' and '-' ignored ("tv_red", "Alice Blue").
// False when the name is not known.
bool named_color_srgb(const std::string& name, Rgb* srgb);
// "#rrggbb" or a color name -> linear; throws InputError naming `where` otherwise.
Rgb parse_color(const std::string& text, const std::string& where);

}  // namespace ocular
