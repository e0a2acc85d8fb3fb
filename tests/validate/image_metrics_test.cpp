// Known-answer tests of validate/image_metrics (compare_frames) and metrics_to_json on
// small synthetic frames, plus the statistical machinery (per-pixel Z-test with
// Benjamini–Hochberg) on fixed-seed AO noise.
#include <gtest/gtest.h>

#include <limits>

#include <cmath>
#include <functional>
#include <random>
#include <set>
#include <string>

#include "common/base/error.h"
#include "common/render/frame.h"
#include "validate/metrics/image_metrics.h"
#include "validate/report/metrics_json.h"

using ocular::Frame;
using namespace ocular::validate;

namespace {

constexpr double PI = 3.14159265358979323846;

// A frame with every plane; `covered(i, j)` says which pixels hit geometry. Covered
// pixels: atom_id 0, A = 1, Z = 10 + i/8, N = (0, 0, 1), AO = 0.25 + ((i + 2j) % 16)/64,
// color varying with (i, j); background as in frame.h.
Frame make_frame(int w, int h, const std::function<bool(int, int)>& covered) {
  Frame f;
  f.allocate(w, h, true, true, true, true, true);
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i) {
      const size_t p = size_t(j) * w + i;
      f.rgba[4 * p + 0] = 0.1f;
      f.rgba[4 * p + 1] = 0.1f;
      f.rgba[4 * p + 2] = 0.2f;
      if (!covered(i, j)) continue;
      f.atom_id[p] = 0;
      f.rgba[4 * p + 0] = 0.2f + 0.6f * float(i) / float(w);
      f.rgba[4 * p + 1] = 0.3f + 0.5f * float(j) / float(h);
      f.rgba[4 * p + 2] = 0.5f;
      f.rgba[4 * p + 3] = 1.0f;
      f.z[p] = 10.0f + float(i) / 8.0f;
      f.normal[3 * p + 2] = 1.0f;
      f.ao[p] = 0.25f + float((i + 2 * j) % 16) / 64.0f;
      f.ao_stderr[p] = 0.01f;
    }
  return f;
}

Frame full_frame(int w, int h) { return make_frame(w, h, [](int, int) { return true; }); }

bool in_square(int i, int j, int x0, int y0, int s) { return i >= x0 && i < x0 + s && j >= y0 && j < y0 + s; }

bool in_disk(int i, int j, double cx, double cy, double r) {
  const double dx = i + 0.5 - cx, dy = j + 0.5 - cy;
  return dx * dx + dy * dy <= r * r;
}

}  // namespace

TEST(ImageMetrics, IdenticalFramesAgreeExactly) {
  const Frame f = make_frame(32, 32, [](int i, int j) { return in_disk(i, j, 16, 16, 10); });
  const ImageMetrics m = compare_frames(f, f);
  EXPECT_EQ(*m.coverage_iou, 1.0);
  EXPECT_EQ(*m.only_in_ref_px, 0.0);
  EXPECT_EQ(*m.only_in_test_px, 0.0);
  EXPECT_EQ(*m.depth_mae_A, 0.0);
  EXPECT_EQ(*m.depth_max_A, 0.0);
  EXPECT_EQ(*m.depth_p99_A, 0.0);
  EXPECT_EQ(*m.normal_mean_deg, 0.0);
  EXPECT_EQ(*m.normal_p99_deg, 0.0);
  EXPECT_EQ(*m.ao_mae, 0.0);
  EXPECT_EQ(*m.ao_rmse, 0.0);
  EXPECT_EQ(*m.ao_bias, 0.0);
  EXPECT_NEAR(*m.ao_pearson, 1.0, 1e-12);
  EXPECT_EQ(*m.ao_z_reject_fraction, 0.0);
  EXPECT_EQ(*m.psnr_db, PSNR_CAP_DB);
  EXPECT_NEAR(*m.ssim, 1.0, 1e-12);
  EXPECT_GT(m.shared_px, m.compared_px);
  EXPECT_GT(m.compared_px, 0u);
}

TEST(ImageMetrics, SquareShiftedByOnePixel) {
  // 10×10 square shifted right by one pixel, no band: |∩| = 90, |∪| = 110.
  const Frame a = make_frame(32, 32, [](int i, int j) { return in_square(i, j, 10, 10, 10); });
  const Frame b = make_frame(32, 32, [](int i, int j) { return in_square(i, j, 11, 10, 10); });
  CompareOptions opt;
  opt.silhouette_band_px = 0;
  const ImageMetrics m = compare_frames(a, b, opt);
  EXPECT_DOUBLE_EQ(*m.coverage_iou, 90.0 / 110.0);
  EXPECT_EQ(*m.only_in_ref_px, 10.0);
  EXPECT_EQ(*m.only_in_test_px, 10.0);
  EXPECT_EQ(m.shared_px, 90u);
  EXPECT_EQ(m.compared_px, 90u);
}

TEST(ImageMetrics, DiskShiftedByOnePixelIouByCounting) {
  const int w = 40, h = 40;
  auto ca = [](int i, int j) { return in_disk(i, j, 20, 20, 9); };
  auto cb = [](int i, int j) { return in_disk(i, j, 21, 20, 9); };
  const Frame a = make_frame(w, h, ca), b = make_frame(w, h, cb);
  for (int band = 0; band <= 2; ++band) {
    // Count independently: band pixel = some pixel within `band` (Chebyshev) differs in
    // coverage from another within the same square, in either image.
    size_t both = 0, either = 0, ra = 0, rb = 0;
    for (int j = 0; j < h; ++j)
      for (int i = 0; i < w; ++i) {
        const bool A = ca(i, j), B = cb(i, j);
        ra += A && !B;
        rb += B && !A;
        bool in_band = false;
        for (int dj = -band; dj <= band; ++dj)
          for (int di = -band; di <= band; ++di)
            for (int ej = -band; ej <= band; ++ej)
              for (int ei = -band; ei <= band; ++ei) {
                const int x1 = i + di, y1 = j + dj, x2 = i + ei, y2 = j + ej;
                if (x1 < 0 || y1 < 0 || x2 < 0 || y2 < 0 || x1 >= w || x2 >= w || y1 >= h || y2 >= h)
                  continue;
                if (ca(x1, y1) != ca(x2, y2) || cb(x1, y1) != cb(x2, y2)) in_band = true;
              }
        if (in_band) continue;
        both += A && B;
        either += A || B;
      }
    CompareOptions opt;
    opt.silhouette_band_px = band;
    const ImageMetrics m = compare_frames(a, b, opt);
    EXPECT_DOUBLE_EQ(*m.coverage_iou, double(both) / double(either)) << "band " << band;
    EXPECT_EQ(*m.only_in_ref_px, double(ra));
    EXPECT_EQ(*m.only_in_test_px, double(rb));
    EXPECT_EQ(m.compared_px, both);
    if (band == 0) {
      EXPECT_LT(*m.coverage_iou, 1.0);
    } else {
      EXPECT_EQ(*m.coverage_iou, 1.0);  // a one-pixel shift lies inside the band
    }
  }
}

TEST(ImageMetrics, SilhouetteBandExcludesEdgePixels) {
  const Frame a = make_frame(32, 32, [](int i, int j) { return in_square(i, j, 10, 10, 10); });
  // Band 1 around a 10×10 square: the ring [9, 21)² minus [11, 19)² = 144 − 64 pixels.
  const std::vector<uint8_t> band = silhouette_band(a, a, 1);
  size_t count = 0;
  for (int j = 0; j < 32; ++j)
    for (int i = 0; i < 32; ++i) {
      const bool expected = in_square(i, j, 9, 9, 12) && !in_square(i, j, 11, 11, 8);
      EXPECT_EQ(bool(band[size_t(j) * 32 + i]), expected) << i << "," << j;
      count += band[size_t(j) * 32 + i];
    }
  EXPECT_EQ(count, 80u);
  // Perturb Z, N and AO only on the square's edge pixels: invisible with the band.
  Frame b = a;
  for (int j = 10; j < 20; ++j)
    for (int i = 10; i < 20; ++i)
      if (i == 10 || i == 19 || j == 10 || j == 19) {
        const size_t p = size_t(j) * 32 + i;
        b.z[p] += 5.0f;
        b.normal[3 * p + 0] = 1.0f;
        b.normal[3 * p + 2] = 0.0f;
        b.ao[p] = 0.0f;
      }
  const ImageMetrics m1 = compare_frames(a, b);
  EXPECT_EQ(m1.shared_px, 100u);
  EXPECT_EQ(m1.compared_px, 64u);
  EXPECT_EQ(*m1.depth_max_A, 0.0);
  EXPECT_EQ(*m1.normal_mean_deg, 0.0);
  EXPECT_EQ(*m1.ao_mae, 0.0);
  CompareOptions none;
  none.silhouette_band_px = 0;
  const ImageMetrics m0 = compare_frames(a, b, none);
  EXPECT_EQ(m0.compared_px, 100u);
  EXPECT_EQ(*m0.depth_max_A, 5.0);
  EXPECT_DOUBLE_EQ(*m0.depth_mae_A, 36.0 * 5.0 / 100.0);
  EXPECT_NEAR(*m0.normal_p99_deg, 90.0, 1e-9);
}

TEST(ImageMetrics, DepthOffsetByConstant) {
  const Frame a = full_frame(16, 16);
  Frame b = a;
  const float c = 0.5f;  // Z = 10 + i/8: adding 0.5 is exact in float
  for (float& z : b.z) z += c;
  const ImageMetrics m = compare_frames(a, b);
  EXPECT_EQ(*m.depth_mae_A, c);
  EXPECT_EQ(*m.depth_max_A, c);
  EXPECT_EQ(*m.depth_p50_A, c);
  EXPECT_EQ(*m.depth_p95_A, c);
  EXPECT_EQ(*m.depth_p99_A, c);
  EXPECT_EQ(m.compared_px, 256u);
}

TEST(ImageMetrics, DepthPercentilesInterpolate) {
  // Errors 0, 1, ..., 99 (one a pixel in a 10×10 fully covered frame).
  Frame a = full_frame(10, 10);
  Frame b = a;
  for (size_t p = 0; p < 100; ++p) b.z[p] = a.z[p] + float(p);
  const ImageMetrics m = compare_frames(a, b);
  EXPECT_DOUBLE_EQ(*m.depth_mae_A, 49.5);
  EXPECT_EQ(*m.depth_max_A, 99.0);
  EXPECT_NEAR(*m.depth_p50_A, 49.5, 1e-9);
  EXPECT_NEAR(*m.depth_p95_A, 94.05, 1e-9);
  EXPECT_NEAR(*m.depth_p99_A, 98.01, 1e-9);
}

TEST(ImageMetrics, NormalsRotatedByKnownAngle) {
  const Frame a = full_frame(16, 16);
  for (double deg : {0.5, 30.0, 90.0, 150.0, 180.0}) {
    Frame b = a;
    const double t = deg * PI / 180.0;
    for (size_t p = 0; p < b.pixel_count(); ++p) {
      b.normal[3 * p + 0] = float(std::sin(t));
      b.normal[3 * p + 1] = 0.0f;
      b.normal[3 * p + 2] = float(std::cos(t));
    }
    const ImageMetrics m = compare_frames(a, b);
    EXPECT_NEAR(*m.normal_mean_deg, deg, 1e-5) << deg;
    EXPECT_NEAR(*m.normal_p99_deg, deg, 1e-5) << deg;
  }
}

TEST(ImageMetrics, AoConstantBiasAndAffineChange) {
  const Frame a = full_frame(16, 16);  // AO = 0.25 + k/64: exact in float
  Frame b = a;
  for (float& v : b.ao) v += 0.125f;
  const ImageMetrics m = compare_frames(a, b);
  EXPECT_EQ(*m.ao_bias, 0.125);
  EXPECT_EQ(*m.ao_mae, 0.125);
  EXPECT_EQ(*m.ao_rmse, 0.125);
  EXPECT_NEAR(*m.ao_pearson, 1.0, 1e-12);
  // Negative bias: mae and rmse stay positive.
  Frame c = a;
  for (float& v : c.ao) v -= 0.125f;
  const ImageMetrics mc = compare_frames(a, c);
  EXPECT_EQ(*mc.ao_bias, -0.125);
  EXPECT_EQ(*mc.ao_mae, 0.125);
  EXPECT_EQ(*mc.ao_rmse, 0.125);
  // Affine change: Pearson 1; a decreasing one: −1.
  Frame d = a, e = a;
  for (float& v : d.ao) v = 0.5f * v + 0.125f;
  for (float& v : e.ao) v = 1.0f - v;
  EXPECT_NEAR(*compare_frames(a, d).ao_pearson, 1.0, 1e-12);
  EXPECT_NEAR(*compare_frames(a, e).ao_pearson, -1.0, 1e-12);
  // Zero variance on one side: no correlation.
  Frame flat = a;
  for (float& v : flat.ao) v = 0.5f;
  EXPECT_FALSE(compare_frames(a, flat).ao_pearson.has_value());
  EXPECT_TRUE(compare_frames(a, flat).ao_bias.has_value());
}

TEST(ImageMetrics, MissingChannelsGiveNullopt) {
  const Frame full = make_frame(16, 16, [](int i, int j) { return in_square(i, j, 2, 2, 12); });
  Frame bare = full;  // only RGBA: coverage from A
  bare.z.clear();
  bare.normal.clear();
  bare.ao.clear();
  bare.ao_stderr.clear();
  bare.albedo.clear();
  bare.atom_id.clear();
  for (const auto& m : {compare_frames(full, bare), compare_frames(bare, full)}) {
    EXPECT_FALSE(m.depth_mae_A);
    EXPECT_FALSE(m.depth_max_A);
    EXPECT_FALSE(m.depth_p50_A);
    EXPECT_FALSE(m.depth_p95_A);
    EXPECT_FALSE(m.depth_p99_A);
    EXPECT_FALSE(m.normal_mean_deg);
    EXPECT_FALSE(m.normal_p99_deg);
    EXPECT_FALSE(m.ao_mae);
    EXPECT_FALSE(m.ao_rmse);
    EXPECT_FALSE(m.ao_bias);
    EXPECT_FALSE(m.ao_pearson);
    EXPECT_FALSE(m.ao_z_reject_fraction);
    EXPECT_EQ(*m.coverage_iou, 1.0);  // A > 0.5 gives the same square as atom_id >= 0
    EXPECT_EQ(m.shared_px, 144u);
    EXPECT_EQ(*m.psnr_db, PSNR_CAP_DB);
    EXPECT_NEAR(*m.ssim, 1.0, 1e-12);
  }
  // AO without AO_stderr: treated as se = 0 (exact comparison).
  Frame no_se = full;
  no_se.ao_stderr.clear();
  const ImageMetrics m = compare_frames(no_se, no_se);
  EXPECT_EQ(*m.ao_z_reject_fraction, 0.0);
  // SSIM needs an 11×11 window.
  const Frame small = full_frame(10, 12);
  EXPECT_FALSE(compare_frames(small, small).ssim);
  EXPECT_TRUE(compare_frames(small, small).psnr_db);
}

TEST(ImageMetrics, ZeroStderrRejectsAnyRealDifference) {
  Frame a = full_frame(16, 16);
  for (float& s : a.ao_stderr) s = 0.0f;
  Frame b = a;
  b.ao[0] += 1e-7f;  // below the 1e-6 tolerance
  EXPECT_EQ(*compare_frames(a, b).ao_z_reject_fraction, 0.0);
  b = a;
  for (size_t p = 0; p < 16; ++p) b.ao[p] += 0.01f;
  EXPECT_DOUBLE_EQ(*compare_frames(a, b).ao_z_reject_fraction, 16.0 / 256.0);
}

namespace {

// ref = μ + ε1·σ, test = μ + ε2·σ + bias, both with AO_stderr = σ; fixed seed.
double z_reject_fraction(double bias, double alpha, unsigned seed) {
  const int w = 64, h = 64;
  const double mu = 0.5, sigma = 0.02;
  Frame a = full_frame(w, h), b = full_frame(w, h);
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  for (size_t p = 0; p < a.pixel_count(); ++p) {
    a.ao[p] = float(mu + normal(rng) * sigma);
    b.ao[p] = float(mu + normal(rng) * sigma + bias);
    a.ao_stderr[p] = b.ao_stderr[p] = float(sigma);
  }
  CompareOptions opt;
  opt.z_alpha = alpha;
  const ImageMetrics m = compare_frames(a, b, opt);
  EXPECT_EQ(m.compared_px, size_t(w * h));
  return *m.ao_z_reject_fraction;
}

}  // namespace

TEST(ImageMetricsStatistics, IndependentDrawsWithStatedStderrPass) {
  // Global null: BH at α = 0.01 controls the FDR (and here the family-wise rate) at α, so
  // essentially nothing rejects. The bound is 20 of 4096 pixels.
  for (unsigned seed : {1u, 2u, 3u, 4u, 5u}) EXPECT_LE(z_reject_fraction(0.0, 0.01, seed), 0.005) << seed;
}

TEST(ImageMetricsStatistics, BiasIsDetected) {
  const double sigma = 0.02;
  // A bias of 3σ with both sides noisy gives z ~ N(3/√2 ≈ 2.12, 1); BH at 0.01 then
  // rejects the fraction r solving r = P(p ≤ 0.01·r), r ≈ 0.13: clearly detected, but
  // not most pixels.
  const double r3 = z_reject_fraction(3 * sigma, 0.01, 7);
  EXPECT_GT(r3, 0.05);
  EXPECT_LT(r3, 0.3);
  // A bias of 3 combined standard errors (3√2·σ): z ~ N(3, 1), r ≈ 0.6.
  EXPECT_GT(z_reject_fraction(3 * std::sqrt(2.0) * sigma, 0.01, 8), 0.5);
  // 6σ: z ~ N(4.24, 1), nearly every pixel rejects.
  EXPECT_GT(z_reject_fraction(6 * sigma, 0.01, 9), 0.9);
}

TEST(ImageMetrics, PsnrOfUniformDifference) {
  for (double d : {0.25, 0.1, 0.01}) {
    Frame a = full_frame(12, 12), b = a;
    for (size_t p = 0; p < a.pixel_count(); ++p)
      for (int c = 0; c < 3; ++c) {
        a.rgba[4 * p + c] = 0.25f;
        b.rgba[4 * p + c] = float(0.25 + d);
      }
    const double dd = double(b.rgba[0]) - double(a.rgba[0]);  // d as stored in float
    EXPECT_NEAR(*compare_frames(a, b).psnr_db, -20.0 * std::log10(dd), 1e-9) << d;
  }
  // Clamping: a difference above 1 counts as at most 1 (0 dB).
  Frame a = full_frame(12, 12), b = a;
  for (size_t p = 0; p < a.pixel_count(); ++p)
    for (int c = 0; c < 3; ++c) {
      a.rgba[4 * p + c] = -3.0f;
      b.rgba[4 * p + c] = 7.0f;
    }
  EXPECT_NEAR(*compare_frames(a, b).psnr_db, 0.0, 1e-12);
}

TEST(ImageMetrics, SsimDecreasesWithNoise) {
  const int w = 48, h = 48;
  Frame a = full_frame(w, h);
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i) {
      const size_t p = size_t(j) * w + i;
      const float v = 0.4f + 0.3f * float(std::sin(0.3 * i) * std::cos(0.2 * j));
      a.rgba[4 * p + 0] = v;
      a.rgba[4 * p + 1] = 0.8f * v;
      a.rgba[4 * p + 2] = 0.5f;
    }
  double previous = *compare_frames(a, a).ssim;
  EXPECT_NEAR(previous, 1.0, 1e-12);
  std::mt19937_64 rng(42);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::vector<double> eps(size_t(w) * h * 3);
  for (double& e : eps) e = normal(rng);
  for (double noise : {0.01, 0.03, 0.1, 0.3}) {
    Frame b = a;
    for (size_t p = 0; p < a.pixel_count(); ++p)
      for (int c = 0; c < 3; ++c) b.rgba[4 * p + c] = float(a.rgba[4 * p + c] + noise * eps[3 * p + c]);
    const double s = *compare_frames(a, b).ssim;
    EXPECT_LT(s, 1.0) << noise;
    EXPECT_LT(s, previous) << noise;
    EXPECT_GT(s, -1.0);
    previous = s;
  }
}

TEST(ImageMetrics, MismatchedFramesThrow) {
  const Frame a = full_frame(16, 16), b = full_frame(16, 15);
  EXPECT_THROW(compare_frames(a, b), ocular::InputError);
  Frame c = a;
  c.z.resize(3);
  EXPECT_THROW(compare_frames(a, c), ocular::InputError);
  CompareOptions bad;
  bad.silhouette_band_px = -1;
  EXPECT_THROW(compare_frames(a, a, bad), ocular::InputError);
  bad = {};
  bad.z_alpha = 0.0;
  EXPECT_THROW(compare_frames(a, a, bad), ocular::InputError);
}

// Holes inside the reference's silhouette, isolated depth outliers and NaN pixels are
// counted; a shifted silhouette and a displaced region are not.
TEST(ImageMetrics, ArtifactCounts) {
  const Frame ref = make_frame(40, 40, [](int i, int j) { return in_square(i, j, 5, 5, 30); });
  Frame test = ref;
  ImageMetrics m = compare_frames(ref, test);
  EXPECT_EQ(*m.holes_px, 0);
  EXPECT_EQ(*m.speckles_px, 0);
  EXPECT_EQ(*m.nonfinite_px, 0);
  auto px = [](int i, int j) { return size_t(j) * 40 + size_t(i); };
  for (size_t p : {px(12, 12), px(20, 25), px(21, 25)}) test.atom_id[p] = -1, test.rgba[4 * p + 3] = 0;  // 3 hole pixels
  test.z[px(30, 10)] += 5.0f;                                                          // an isolated speckle
  for (int j = 14; j < 18; ++j)
    for (int i = 26; i < 30; ++i) test.z[px(i, j)] += 3.0f;                            // a displaced 4x4 block
  test.normal[3 * px(8, 30)] = std::numeric_limits<float>::quiet_NaN();
  test.z[px(9, 30)] = std::numeric_limits<float>::infinity();
  m = compare_frames(ref, test);
  EXPECT_EQ(*m.holes_px, 3);
  EXPECT_EQ(*m.speckles_px, 2);  // the speckle and the infinite depth (the NaN normal has a finite depth)
  EXPECT_EQ(*m.nonfinite_px, 2);
  // The reference's silhouette moved by one pixel: no holes.
  const Frame shifted = make_frame(40, 40, [](int i, int j) { return in_square(i, j, 6, 5, 30); });
  EXPECT_EQ(*compare_frames(ref, shifted).holes_px, 0);
}

TEST(MetricsJson, ExactKeysAndNulls) {
  Frame full = full_frame(16, 16);
  Frame bare = full;
  bare.z.clear();
  bare.normal.clear();
  bare.ao.clear();
  bare.ao_stderr.clear();
  const ImageMetrics m = compare_frames(full, bare);
  const nlohmann::json j = metrics_to_json(m, 0.25);
  const std::set<std::string> expected = {
      "coverage_iou", "only_in_ref_px", "only_in_test_px", "depth_mae_A", "depth_max_A",
      "depth_p50_A", "depth_p95_A", "depth_p99_A", "normal_mean_deg", "normal_p99_deg",
      "ao_mae", "ao_rmse", "ao_bias", "ao_pearson", "ao_z_reject_fraction", "psnr_db",
      "ssim", "holes_px", "speckles_px", "nonfinite_px", "flip_mean", "shared_px", "compared_px"};
  std::set<std::string> keys;
  for (auto it = j.begin(); it != j.end(); ++it) keys.insert(it.key());
  EXPECT_EQ(keys, expected);
  EXPECT_TRUE(j["depth_mae_A"].is_null());
  EXPECT_TRUE(j["normal_mean_deg"].is_null());
  EXPECT_TRUE(j["ao_z_reject_fraction"].is_null());
  EXPECT_EQ(j["coverage_iou"].get<double>(), 1.0);
  EXPECT_EQ(j["psnr_db"].get<double>(), PSNR_CAP_DB);
  EXPECT_EQ(j["flip_mean"].get<double>(), 0.25);
  EXPECT_EQ(j["shared_px"].get<size_t>(), 256u);
  EXPECT_EQ(j["compared_px"].get<size_t>(), 256u);
  EXPECT_TRUE(metrics_to_json(m)["flip_mean"].is_null());
}
