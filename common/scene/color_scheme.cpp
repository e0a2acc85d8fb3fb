#include "common/scene/color_scheme.h"

#include <algorithm>
#include <cmath>

#include "common/chem/element_data.h"

namespace ocular {

namespace {

Rgb from_srgb(const Rgb& c) { return Rgb(srgb_to_linear(c.r), srgb_to_linear(c.g), srgb_to_linear(c.b)); }

Rgb lerp(const Rgb& a, const Rgb& b, double t) {
  // (1-t)a + tb: exactly a at t = 0 and exactly b at t = 1.
  return Rgb(float((1 - t) * a.r + t * b.r), float((1 - t) * a.g + t * b.g), float((1 - t) * a.b + t * b.b));
}

// The first chains: a qualitative palette (Tableau 10, sRGB).
const Rgb kChainPalette[] = {
    {0.122f, 0.467f, 0.706f}, {1.000f, 0.498f, 0.055f}, {0.173f, 0.627f, 0.173f}, {0.839f, 0.153f, 0.157f},
    {0.580f, 0.404f, 0.741f}, {0.549f, 0.337f, 0.294f}, {0.890f, 0.467f, 0.761f}, {0.498f, 0.498f, 0.498f},
    {0.737f, 0.741f, 0.133f}, {0.090f, 0.745f, 0.812f},
};

// Linear sRGB of an OKLab color (B. Ottosson 2020), clamped to the gamut.
Rgb oklab_to_linear_srgb(double L, double a, double b) {
  const double l_ = L + 0.3963377774 * a + 0.2158037573 * b;
  const double m_ = L - 0.1055613458 * a - 0.0638541728 * b;
  const double s_ = L - 0.0894841775 * a - 1.2914855480 * b;
  const double l = l_ * l_ * l_, m = m_ * m_ * m_, s = s_ * s_ * s_;
  auto c = [](double v) { return float(std::clamp(v, 0.0, 1.0)); };
  return Rgb(c(4.0767416621 * l - 3.3077115913 * m + 0.2309699292 * s),
             c(-1.2684380046 * l + 2.6097574011 * m - 0.3413193965 * s),
             c(-0.0041960863 * l - 0.7034186147 * m + 1.7076147010 * s));
}

}  // namespace

Rgb chain_color(size_t chain_index) {
  const size_t k = sizeof(kChainPalette) / sizeof(kChainPalette[0]);
  if (chain_index < k) return from_srgb(kChainPalette[chain_index]);
  // Beyond the palette: hues a golden angle apart in OKLCH, at three lightness levels in
  // turn, so that neighbouring chains differ in hue and lightness and no color repeats
  // (GroEL's 21 chains, a capsid's 60).
  const size_t j = chain_index - k;
  const double hue = std::fmod(double(j) * 137.50776405, 360.0) * (3.14159265358979323846 / 180.0);
  static const double kLightness[] = {0.70, 0.56, 0.84};
  const double L = kLightness[j % 3], C = 0.13;
  return oklab_to_linear_srgb(L, C * std::cos(hue), C * std::sin(hue));
}

Rgb rainbow(double t) {
  t = std::clamp(t, 0.0, 1.0);
  // Hue from 240 deg (blue) to 0 deg (red) at full saturation, in sRGB, then linearized.
  double h = (1.0 - t) * 240.0 / 60.0;
  int i = int(std::floor(h));
  double f = h - i;
  double r = 0, g = 0, b = 0;
  switch (std::clamp(i, 0, 4)) {
    case 0: r = 1; g = f; break;          // red -> yellow
    case 1: r = 1 - f; g = 1; break;      // yellow -> green
    case 2: g = 1; b = f; break;          // green -> cyan
    case 3: g = 1 - f; b = 1; break;      // cyan -> blue
    default: b = 1; break;
  }
  return from_srgb(Rgb(float(r), float(g), float(b)));
}

std::vector<Rgb> atom_colors(const Structure& s, const std::vector<uint8_t>& mask, const ColorSpec& spec) {
  const size_t n = s.atom_count();
  std::vector<Rgb> out(n, spec.uniform);
  switch (spec.scheme) {
    case ColorScheme::Uniform:
      break;
    case ColorScheme::Element:
      for (size_t i = 0; i < n; ++i) out[i] = from_srgb(element_info(s.element[i]).cpk_srgb);
      break;
    case ColorScheme::Chain:
      for (size_t i = 0; i < n; ++i) out[i] = chain_color(size_t(std::max(0, s.residues[s.residue[i]].chain)));
      break;
    case ColorScheme::ResidueIndex: {
      // Rainbow over the residues that hold selected atoms, in file order.
      uint32_t lo = UINT32_MAX, hi = 0;
      for (size_t i = 0; i < n; ++i)
        if (mask[i]) { lo = std::min(lo, s.residue[i]); hi = std::max(hi, s.residue[i]); }
      double span = hi > lo ? double(hi - lo) : 1.0;
      for (size_t i = 0; i < n; ++i) out[i] = rainbow(lo == UINT32_MAX ? 0.0 : (double(s.residue[i]) - lo) / span);
      break;
    }
    case ColorScheme::BFactor: {
      double lo = spec.bfactor_min, hi = spec.bfactor_max;
      if (std::isnan(lo) || std::isnan(hi)) {
        double mn = HUGE_VAL, mx = -HUGE_VAL;
        for (size_t i = 0; i < n; ++i)
          if (mask[i]) { mn = std::min(mn, double(s.b_factor[i])); mx = std::max(mx, double(s.b_factor[i])); }
        if (std::isnan(lo)) lo = mn;
        if (std::isnan(hi)) hi = mx;
      }
      double span = hi > lo ? hi - lo : 1.0;
      for (size_t i = 0; i < n; ++i)
        out[i] = lerp(spec.low, spec.high, std::clamp((s.b_factor[i] - lo) / span, 0.0, 1.0));
      break;
    }
  }
  return out;
}

}  // namespace ocular
