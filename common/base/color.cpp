// sRGB transfer functions and "#rrggbb" parsing (see color.h).
#include "common/base/color.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>

#include "common/base/error.h"
#include "common/base/text.h"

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

namespace {

struct NamedColor {
  const char* name;  // normalized: lowercase, no blanks, '_' or '-'
  float r, g, b;     // sRGB 0..1
  const char* source;
};

const NamedColor kNamedColors[] = {
#include "common/base/named_colors_table.inc"
};

}  // namespace

bool named_color_srgb(const std::string& name, Rgb* srgb) {
  std::string key;
  for (char c : name) {
    if (std::isspace(static_cast<unsigned char>(c)) || c == '_' || c == '-') continue;
    key += char(std::tolower(static_cast<unsigned char>(c)));
    if (key.size() > 64) return false;
  }
  const NamedColor* end = std::end(kNamedColors);
  const NamedColor* it = std::lower_bound(std::begin(kNamedColors), end, key, [](const NamedColor& c, const std::string& k) {
    return std::strcmp(c.name, k.c_str()) < 0;
  });
  if (it == end || key != it->name) return false;
  *srgb = Rgb(it->r, it->g, it->b);
  return true;
}

Rgb parse_color(const std::string& text, const std::string& where) {
  if (!text.empty() && text[0] == '#') return parse_hex_color(text, where);
  Rgb c;
  if (!named_color_srgb(text, &c))
    throw InputError(where + ": unknown color \"" + shorten(text, 40) +
                     "\": expected an sRGB color \"#rrggbb\" or a PyMOL/X11 color name (docs/colors.md)");
  return Rgb(srgb_to_linear(c.r), srgb_to_linear(c.g), srgb_to_linear(c.b));
}

}  // namespace ocular
