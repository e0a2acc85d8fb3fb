// Tests for LDR-FLIP (validate/metrics/flip.h).
#include "validate/metrics/flip.h"

#include "common/base/error.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <vector>

using ocular::validate::compute_flip;
using ocular::validate::FlipResult;

namespace {

std::vector<float> uniform(int w, int h, float r, float g, float b) {
  std::vector<float> img(static_cast<size_t>(w) * h * 3);
  for (size_t i = 0; i < img.size(); i += 3) {
    img[i] = r;
    img[i + 1] = g;
    img[i + 2] = b;
  }
  return img;
}

// Deterministic pseudo-random image in [lo, hi).
std::vector<float> noise(int w, int h, uint32_t seed, float lo = 0.f, float hi = 1.f) {
  std::vector<float> img(static_cast<size_t>(w) * h * 3);
  uint32_t s = seed;
  for (float& v : img) {
    s = s * 1664525u + 1013904223u;
    v = lo + (hi - lo) * static_cast<float>((s >> 8) & 0xFFFFFF) / 16777216.f;
  }
  return img;
}

// Hand computation for two *uniform* images: the normalized CSF filters are the identity on
// constant images (clamped borders keep them constant) and every feature response is 0, so
// FLIP reduces to the compressed HyAB colour difference of the two colours. Written out
// independently of the implementation: linear sRGB -> XYZ -> CIELab -> Hunt -> HyAB ->
// ^0.7 -> piecewise-linear compression with p_c = 0.4, p_t = 0.95 and
// c_max = HyAB(green, blue)^0.7.
struct Lab { double L, a, b; };
Lab hand_hunt_lab(double r, double g, double b) {
  const double X = 0.4124564 * r + 0.3575761 * g + 0.1804375 * b;
  const double Y = 0.2126729 * r + 0.7151522 * g + 0.0721750 * b;
  const double Z = 0.0193339 * r + 0.1191920 * g + 0.9503041 * b;
  const double Xn = 0.4124564 + 0.3575761 + 0.1804375;
  const double Yn = 0.2126729 + 0.7151522 + 0.0721750;
  const double Zn = 0.0193339 + 0.1191920 + 0.9503041;
  auto f = [](double t) {
    const double d = 6.0 / 29.0;
    return t > d * d * d ? std::cbrt(t) : t / (3 * d * d) + 4.0 / 29.0;
  };
  const double L = 116 * f(Y / Yn) - 16;
  const double a = 500 * (f(X / Xn) - f(Y / Yn));
  const double bb = 200 * (f(Y / Yn) - f(Z / Zn));
  return {L, 0.01 * L * a, 0.01 * L * bb};
}
double hand_hyab(Lab p, Lab q) {
  return std::abs(p.L - q.L) + std::sqrt((p.a - q.a) * (p.a - q.a) + (p.b - q.b) * (p.b - q.b));
}
double hand_uniform_flip(double r1, double g1, double b1, double r2, double g2, double b2) {
  const double cmax = std::pow(hand_hyab(hand_hunt_lab(0, 1, 0), hand_hunt_lab(0, 0, 1)), 0.7);
  const double d = std::pow(hand_hyab(hand_hunt_lab(r1, g1, b1), hand_hunt_lab(r2, g2, b2)), 0.7);
  const double knee = 0.4 * cmax;
  return d < knee ? 0.95 * d / knee : 0.95 + (d - knee) / (cmax - knee) * 0.05;
}

double max_abs_diff(const FlipResult& x, const FlipResult& y) {
  double m = 0;
  for (size_t i = 0; i < x.error_map.size(); ++i)
    m = std::max(m, std::abs(static_cast<double>(x.error_map[i]) - y.error_map[i]));
  return m;
}

}  // namespace

TEST(Flip, IdenticalImagesGiveExactlyZero) {
  const int w = 37, h = 23;
  const auto a = noise(w, h, 7);
  const FlipResult r = compute_flip(a, a, w, h);
  EXPECT_EQ(r.width, w);
  EXPECT_EQ(r.height, h);
  ASSERT_EQ(r.error_map.size(), static_cast<size_t>(w * h));
  for (float e : r.error_map) ASSERT_EQ(e, 0.0f);
  EXPECT_EQ(r.mean, 0.0);
}

TEST(Flip, ErrorInUnitIntervalEverywhere) {
  const int w = 40, h = 30;
  // Includes out-of-range linear values (negative, > 1), which are clamped.
  const auto a = noise(w, h, 1, -0.2f, 1.5f);
  const auto b = noise(w, h, 2);
  const FlipResult r = compute_flip(a, b, w, h);
  double sum = 0;
  for (float e : r.error_map) {
    ASSERT_TRUE(std::isfinite(e));
    ASSERT_GE(e, 0.0f);
    ASSERT_LE(e, 1.0f);
    sum += e;
  }
  EXPECT_NEAR(r.mean, sum / r.error_map.size(), 1e-6);
  EXPECT_GT(r.mean, 0.0);
  // Also at extreme content: saturated primaries vs their complements.
  const auto c = noise(w, h, 3, 0.f, 1.f);
  std::vector<float> d(c.size());
  for (size_t i = 0; i < c.size(); ++i) d[i] = c[i] > 0.5f ? 0.f : 1.f;
  for (float e : compute_flip(c, d, w, h).error_map) {
    ASSERT_GE(e, 0.0f);
    ASSERT_LE(e, 1.0f);
  }
}

TEST(Flip, BlackVersusWhiteIsLarge) {
  const int w = 16, h = 16;
  const FlipResult r = compute_flip(uniform(w, h, 0, 0, 0), uniform(w, h, 1, 1, 1), w, h);
  // HyAB(black, white) = 100 -> (100/203.3)^0.7 = 0.61 of c_max, above the knee at 0.4:
  // 0.95 + 0.05 * (0.61 - 0.4) / 0.6 ~= 0.967.
  EXPECT_GT(r.mean, 0.95);
  EXPECT_LE(r.mean, 1.0);
  for (float e : r.error_map) EXPECT_NEAR(e, r.mean, 1e-6);
}

TEST(Flip, UniformImagesMatchHandComputation) {
  const int w = 12, h = 9;
  struct Case { float r1, g1, b1, r2, g2, b2; };
  const Case cases[] = {
      {0.2f, 0.2f, 0.2f, 0.3f, 0.3f, 0.3f},  // below the compression knee
      {0.f, 0.f, 0.f, 1.f, 1.f, 1.f},        // above the knee
      {0.5f, 0.1f, 0.3f, 0.2f, 0.6f, 0.05f},
      {0.f, 1.f, 0.f, 0.f, 0.f, 1.f},        // green vs blue: the normalizer, exactly 1
  };
  for (const Case& c : cases) {
    const FlipResult r = compute_flip(uniform(w, h, c.r1, c.g1, c.b1), uniform(w, h, c.r2, c.g2, c.b2), w, h);
    const double expected = hand_uniform_flip(c.r1, c.g1, c.b1, c.r2, c.g2, c.b2);
    EXPECT_NEAR(r.mean, expected, 1e-6) << c.r1 << "," << c.g1 << "," << c.b1;
    for (float e : r.error_map) ASSERT_NEAR(e, expected, 1e-6);
  }
  // Green vs blue defines c_max, so FLIP is 1 there.
  EXPECT_NEAR(compute_flip(uniform(w, h, 0, 1, 0), uniform(w, h, 0, 0, 1), w, h).mean, 1.0, 1e-6);
  // Gray 0.2 vs 0.3 written fully by hand: L* = 116 cbrt(Y) - 16, a* = b* = 0.
  const double dL = 116 * (std::cbrt(0.3) - std::cbrt(0.2));
  const double cmax = std::pow(hand_hyab(hand_hunt_lab(0, 1, 0), hand_hunt_lab(0, 0, 1)), 0.7);
  const double expected_gray = 0.95 * std::pow(dL, 0.7) / (0.4 * cmax);
  EXPECT_NEAR(compute_flip(uniform(w, h, .2f, .2f, .2f), uniform(w, h, .3f, .3f, .3f), w, h).mean,
              expected_gray, 1e-6);
}

TEST(Flip, SinglePixelDotOnGrayIsDetected) {
  const int w = 48, h = 48, cx = 24, cy = 24;
  const auto a = uniform(w, h, 0.2f, 0.2f, 0.2f);
  auto b = a;
  const size_t c = (static_cast<size_t>(cy) * w + cx) * 3;
  b[c] = b[c + 1] = b[c + 2] = 1.0f;
  const FlipResult r = compute_flip(a, b, w, h);
  auto at = [&](int x, int y) { return r.error_map[static_cast<size_t>(y) * w + x]; };
  EXPECT_GT(at(cx, cy), 0.05f);
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx) EXPECT_GT(at(cx + dx, cy + dy), 0.0f) << dx << "," << dy;
  // Beyond the CSF radius (10 px at 67.02 ppd) and feature radius (9 px) nothing changes.
  EXPECT_EQ(at(0, 0), 0.0f);
  EXPECT_EQ(at(w - 1, h - 1), 0.0f);
  EXPECT_GT(r.mean, 0.0);
  // The dot is the worst place.
  EXPECT_EQ(*std::max_element(r.error_map.begin(), r.error_map.end()), at(cx, cy));
}

TEST(Flip, ErrorGrowsMonotonicallyWithUniformShift) {
  const int w = 16, h = 16;
  const auto base = uniform(w, h, 0.3f, 0.3f, 0.3f);
  const float steps[] = {0.01f, 0.03f, 0.06f, 0.1f, 0.2f, 0.35f, 0.5f};
  double prev_gray = 0, prev_red = 0, prev_blue = 0;
  for (float s : steps) {
    const double g = compute_flip(base, uniform(w, h, 0.3f + s, 0.3f + s, 0.3f + s), w, h).mean;
    const double r = compute_flip(base, uniform(w, h, 0.3f + s, 0.3f, 0.3f), w, h).mean;
    const double b = compute_flip(base, uniform(w, h, 0.3f, 0.3f, 0.3f + s), w, h).mean;
    EXPECT_GT(g, prev_gray) << s;
    EXPECT_GT(r, prev_red) << s;
    EXPECT_GT(b, prev_blue) << s;
    prev_gray = g;
    prev_red = r;
    prev_blue = b;
  }
  EXPECT_LE(prev_gray, 1.0);
}

TEST(Flip, Symmetric) {
  // Both pipelines only use |differences| (HyAB, |edge_a - edge_b|, |point_a - point_b|)
  // of per-image quantities, so FLIP(a,b) == FLIP(b,a); observed: bit-identical.
  const int w = 33, h = 21;
  const auto a = noise(w, h, 11);
  const auto b = noise(w, h, 12);
  const FlipResult ab = compute_flip(a, b, w, h), ba = compute_flip(b, a, w, h);
  EXPECT_LE(max_abs_diff(ab, ba), 1e-6);
  EXPECT_NEAR(ab.mean, ba.mean, 1e-9);

  const auto g = uniform(w, h, 0.2f, 0.2f, 0.2f);
  auto d = g;
  d[(10 * w + 16) * 3] = 1.0f;
  EXPECT_LE(max_abs_diff(compute_flip(g, d, w, h), compute_flip(d, g, w, h)), 1e-6);
  EXPECT_NEAR(compute_flip(uniform(w, h, 0, 0, 0), uniform(w, h, 1, 1, 1), w, h).mean,
              compute_flip(uniform(w, h, 1, 1, 1), uniform(w, h, 0, 0, 0), w, h).mean, 1e-9);
}

TEST(Flip, RedVersusGreenAtEqualLuminance) {
  const int w = 16, h = 16;
  // Equal luminance: 0.2126729 r = 0.7151522 g.
  const float g = 0.2f;
  const float r = static_cast<float>(g * 0.7151522 / 0.2126729);
  const FlipResult res = compute_flip(uniform(w, h, r, 0, 0), uniform(w, h, 0, g, 0), w, h);
  EXPECT_GT(res.mean, 0.5);  // only the chromatic channels differ
  EXPECT_NEAR(res.mean, hand_uniform_flip(r, 0, 0, 0, g, 0), 1e-6);

  // Equal-luminance red/green stripes vs a flat image with the same luminance: the
  // achromatic channel is (nearly) flat, the chromatic pattern must still be seen.
  std::vector<float> stripes(static_cast<size_t>(w) * h * 3, 0.f);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const size_t i = (static_cast<size_t>(y) * w + x) * 3;
      if ((x / 4) % 2) stripes[i] = r; else stripes[i + 1] = g;
    }
  const FlipResult st = compute_flip(stripes, uniform(w, h, r, 0, 0), w, h);
  EXPECT_GT(st.mean, 0.2);
}

TEST(Flip, DefaultPpdAndRejectsBadInput) {
  const int w = 4, h = 3;
  const auto a = uniform(w, h, 0.1f, 0.2f, 0.3f);
  EXPECT_THROW(compute_flip(a, uniform(w, h + 1, 0, 0, 0), w, h), ocular::InputError);
  EXPECT_THROW(compute_flip(a, a, 0, h), ocular::InputError);
  EXPECT_THROW(compute_flip(a, a, w, h, 0.0), ocular::InputError);
  EXPECT_THROW(compute_flip(a, a, w, h, std::nan("")), ocular::InputError);
  // Tiny images and other viewing conditions work (borders are clamped).
  EXPECT_EQ(compute_flip(uniform(1, 1, 0, 0, 0), uniform(1, 1, 1, 1, 1), 1, 1, 10.0).error_map.size(), 1u);
}
