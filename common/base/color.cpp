// sRGB transfer functions and "#rrggbb" parsing (see color.h).
#include "common/base/color.h"

#include <cmath>

#include "common/base/error.h"

namespace ocular {

float srgb_to_linear(float c) {
  const double v = c;
  if (v <= 0.04045) return float(v / 12.92);
  return float(std::pow((v + 0.055) / 1.055, 2.4));
}

float linear_to_srgb(float c) {
  const double v = c;
  if (v <= 0.0031308) return float(v * 12.92);
  return float(1.055 * std::pow(v, 1.0 / 2.4) - 0.055);
}

static int hex_digit(char ch) {
  if (ch >= '0' && ch <= '9') return ch - '0';
  if (ch >= 'a' && ch <= 'f') return ch - 'a' + 10;
  if (ch >= 'A' && ch <= 'F') return ch - 'A' + 10;
  return -1;
}

Rgb parse_hex_color(const std::string& hex, const std::string& where) {
  bool ok = hex.size() == 7 && hex[0] == '#';
  int channel[3] = {0, 0, 0};
  for (int i = 0; ok && i < 3; ++i) {
    const int hi = hex_digit(hex[1 + 2 * i]), lo = hex_digit(hex[2 + 2 * i]);
    ok = hi >= 0 && lo >= 0;
    channel[i] = hi * 16 + lo;
  }
  if (!ok) throw InputError(where + ": expected an sRGB color \"#rrggbb\", got \"" + hex + "\"");
  return Rgb(srgb_to_linear(channel[0] / 255.0f), srgb_to_linear(channel[1] / 255.0f),
             srgb_to_linear(channel[2] / 255.0f));
}

}  // namespace ocular
