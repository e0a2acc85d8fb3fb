// Tests of cpu_ref/hemisphere_sampling: a chi-square goodness-of-fit test of the
// cosine-weighted sampler (with a negative control that must fail it), unit length and
// z >= 0 of samples, and orthonormality of the Duff et al. basis.
//
// Chi-square test: for the density cos(theta)/pi, cos^2(theta) and phi are independent and
// uniform on [0,1] and [-pi,pi), so N directions binned on a 10 x 16 (cos^2 theta, phi) grid
// give counts with expectation N/160 each. The statistic has 159 degrees of freedom; its
// p-value is the regularised upper incomplete gamma function Q(159/2, chi2/2), computed
// below (series / Lentz continued fraction, checked against closed forms). Significance
// level alpha = 1e-3: the sampler passes if p > alpha. All inputs are from fixed seeds.
#include "cpu_ref/render/hemisphere_sampling.h"
#include "tests/support/chi_square.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include "common/render/sampler.h"

namespace ocular {
namespace {

constexpr double ALPHA = 1e-3;
constexpr int COS2_BINS = 10;
constexpr int PHI_BINS = 16;
constexpr int N_SAMPLES = 1 << 16;
constexpr double PI = 3.14159265358979323846;

using test::chi_square_p_value;

struct ChiSquareResult {
  double chi2;
  int dof;
  double p;
};

using DirectionSampler = std::function<Vec3d(double, double)>;
using InputStream = std::function<Sample2(uint32_t)>;

ChiSquareResult cosine_chi_square(const DirectionSampler& sampler, const InputStream& inputs) {
  std::vector<double> counts(COS2_BINS * PHI_BINS, 0.0);
  for (uint32_t i = 0; i < uint32_t(N_SAMPLES); ++i) {
    const Sample2 uv = inputs(i);
    const Vec3d w = sampler(uv.u, uv.v);
    const double c2 = std::fmin(std::fmax(w.z * w.z, 0.0), 1.0);
    const double phi = std::atan2(w.y, w.x);  // [-pi, pi]
    const int ic = std::min(COS2_BINS - 1, int(c2 * COS2_BINS));
    const int ip = std::min(PHI_BINS - 1, std::max(0, int((phi + PI) / (2.0 * PI) * PHI_BINS)));
    ++counts[ic * PHI_BINS + ip];
  }
  const double expected = double(N_SAMPLES) / double(counts.size());
  double chi2 = 0.0;
  for (double o : counts) chi2 += (o - expected) * (o - expected) / expected;
  const int dof = int(counts.size()) - 1;
  return {chi2, dof, chi_square_p_value(chi2, dof)};
}

// Independent uniform inputs from a hashed counter (not the Sobol sampler).
Sample2 hashed_uniform(uint32_t i) {
  const uint64_t h = hash_u64(hash_u64(0x5eed0000ULL + i));
  return {u32_to_unit(uint32_t(h >> 32)), u32_to_unit(uint32_t(h))};
}

// Deliberately wrong sampler: uniform over the hemisphere (pdf 1 / (2 pi)).
Vec3d sample_uniform_hemisphere(double u, double v) {
  const double z = u;
  const double s = std::sqrt(std::fmax(0.0, 1.0 - z * z));
  return {s * std::cos(2.0 * PI * v), s * std::sin(2.0 * PI * v), z};
}

// Subtly wrong sampler: a cos^1.1 lobe (cos theta = u^(1/2.1)) instead of cos^1.
Vec3d sample_cosine_power_lobe(double u, double v) {
  const double z = std::pow(1.0 - u, 1.0 / 2.1);
  const double s = std::sqrt(std::fmax(0.0, 1.0 - z * z));
  return {s * std::cos(2.0 * PI * v), s * std::sin(2.0 * PI * v), z};
}

void report(const char* what, const ChiSquareResult& r) {
  std::printf("%-46s chi2 = %9.2f (dof %d), p = %.4g%s\n", what, r.chi2, r.dof, r.p,
              r.p == 0.0 ? " (below the smallest double)" : "");
  ::testing::Test::RecordProperty(std::string(what) + " chi2", std::to_string(r.chi2));
  ::testing::Test::RecordProperty(std::string(what) + " p", std::to_string(r.p));
}

TEST(HemisphereChiSquare, CosineSamplerPassesWithIndependentInputs) {
  const ChiSquareResult r = cosine_chi_square(sample_cosine_hemisphere, hashed_uniform);
  report("cosine sampler, hashed i.i.d. inputs", r);
  EXPECT_GT(r.p, ALPHA);
}

TEST(HemisphereChiSquare, CosineSamplerPassesWithSobolInputs) {
  // Across pixels (sample 0 of each): independent scrambles, so i.i.d.-like inputs.
  const ChiSquareResult across = cosine_chi_square(
      sample_cosine_hemisphere, [](uint32_t i) { return sample_2d(17, i, 0, 0); });
  report("cosine sampler, Sobol across pixels", across);
  EXPECT_GT(across.p, ALPHA);
  // Along the samples of one pixel: a (0,16,2)-net. The mapping preserves stratification,
  // so the counts are far more even than Poisson: chi2 far below its dof (p close to 1).
  const ChiSquareResult along = cosine_chi_square(
      sample_cosine_hemisphere, [](uint32_t i) { return sample_2d(17, 4242, i, 3); });
  report("cosine sampler, Sobol 2^16 samples of a pixel", along);
  EXPECT_GT(along.p, ALPHA);
  EXPECT_LT(along.chi2, 0.25 * along.dof);
}

TEST(HemisphereChiSquare, NegativeControlUniformHemisphereFails) {
  // Proves the test has power: the uniform-hemisphere sampler has the wrong density and
  // must be rejected by the very same test at the same alpha.
  const ChiSquareResult iid = cosine_chi_square(sample_uniform_hemisphere, hashed_uniform);
  report("NEGATIVE CONTROL uniform, i.i.d. inputs", iid);
  EXPECT_LT(iid.p, ALPHA);
  const ChiSquareResult sobol = cosine_chi_square(
      sample_uniform_hemisphere, [](uint32_t i) { return sample_2d(17, 4242, i, 3); });
  report("NEGATIVE CONTROL uniform, Sobol inputs", sobol);
  EXPECT_LT(sobol.p, ALPHA);
  // A subtler error (cos^1.1 instead of cos^1) is also rejected at N = 2^16.
  const ChiSquareResult lobe = cosine_chi_square(sample_cosine_power_lobe, hashed_uniform);
  report("NEGATIVE CONTROL cos^1.1 lobe, i.i.d. inputs", lobe);
  EXPECT_LT(lobe.p, ALPHA);
}

TEST(HemisphereSampling, SamplesAreUnitAndAboveThePlane) {
  const double edges[] = {0.0, 1e-300, 1e-12, 0.25, 0.5 - 1e-16, 0.5, 0.5 + 1e-12, 0.75, 1.0 - 0x1p-32};
  for (double u : edges) {
    for (double v : edges) {
      const Vec3d w = sample_cosine_hemisphere(u, v);
      ASSERT_TRUE(is_finite(w));
      EXPECT_NEAR(length(w), 1.0, 1e-14) << u << " " << v;
      EXPECT_GE(w.z, 0.0);
    }
  }
  double mean_z = 0.0;
  for (uint32_t i = 0; i < uint32_t(N_SAMPLES); ++i) {
    const Sample2 s = hashed_uniform(i);
    const Vec3d w = sample_cosine_hemisphere(s.u, s.v);
    ASSERT_NEAR(length(w), 1.0, 1e-14);
    ASSERT_GE(w.z, 0.0);
    mean_z += w.z;
  }
  // E[cos theta] = 2/3 for the cosine density; standard deviation of cos theta is sqrt(1/18).
  mean_z /= N_SAMPLES;
  EXPECT_NEAR(mean_z, 2.0 / 3.0, 5.0 * std::sqrt(1.0 / 18.0 / N_SAMPLES));
  // Center of the square maps to the pole.
  const Vec3d pole = sample_cosine_hemisphere(0.5, 0.5);
  EXPECT_EQ(pole.z, 1.0);
}

std::vector<Vec3d> test_normals() {
  std::vector<Vec3d> normals = {
      {0, 0, 1}, {0, 0, -1}, {1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0},
      normalize(Vec3d{1e-9, 1e-9, 1}), normalize(Vec3d{1e-9, -1e-9, -1}),
      normalize(Vec3d{1e-12, 0, -1}), normalize(Vec3d{0, 1e-12, -1}),
      normalize(Vec3d{1e-5, 2e-5, -1}), normalize(Vec3d{3e-5, -1e-5, 1}),
      normalize(Vec3d{1, 1, 1}), normalize(Vec3d{-1, 2, -3})};
  for (uint32_t i = 0; i < 5000; ++i) {
    const Sample2 s = hashed_uniform(i + 1000000U);
    const double z = 1.0 - 2.0 * s.u, r = std::sqrt(std::fmax(0.0, 1.0 - z * z));
    normals.push_back({r * std::cos(2 * PI * s.v), r * std::sin(2 * PI * s.v), z});
  }
  return normals;
}

TEST(HemisphereSampling, BasisIsOrthonormalAndRightHanded) {
  for (const Vec3d& n : test_normals()) {
    Vec3d t, b;
    orthonormal_basis(n, &t, &b);
    ASSERT_TRUE(is_finite(t) && is_finite(b)) << n.x << " " << n.y << " " << n.z;
    EXPECT_NEAR(length(t), 1.0, 1e-14);
    EXPECT_NEAR(length(b), 1.0, 1e-14);
    EXPECT_NEAR(dot(t, b), 0.0, 1e-14);
    EXPECT_NEAR(dot(t, n), 0.0, 1e-14);
    EXPECT_NEAR(dot(b, n), 0.0, 1e-14);
    const Vec3d c = cross(t, b);
    EXPECT_NEAR(c.x, n.x, 1e-14);
    EXPECT_NEAR(c.y, n.y, 1e-14);
    EXPECT_NEAR(c.z, n.z, 1e-14);
  }
  // n.z == -0.0: copysign picks -1, still finite.
  Vec3d t, b;
  orthonormal_basis(Vec3d{1.0, 0.0, -0.0}, &t, &b);
  EXPECT_TRUE(is_finite(t) && is_finite(b));
  EXPECT_NEAR(dot(t, b), 0.0, 1e-15);
  EXPECT_NEAR(t.x, 0.0, 1e-15);
  EXPECT_NEAR(b.x, 0.0, 1e-15);
}

TEST(HemisphereSampling, ToWorldKeepsTheCosineAndTheLength) {
  const std::vector<Vec3d> normals = test_normals();
  for (size_t i = 0; i < normals.size(); ++i) {
    const Sample2 s = hashed_uniform(uint32_t(i) + 2000000U);
    const Vec3d local = sample_cosine_hemisphere(s.u, s.v);
    const Vec3d w = to_world(local, normals[i]);
    EXPECT_NEAR(length(w), 1.0, 1e-13);
    EXPECT_NEAR(dot(w, normals[i]), local.z, 1e-13);
  }
  const Vec3d n = normalize(Vec3d{0.3, -0.4, 0.5});
  const Vec3d up = to_world(Vec3d{0, 0, 1}, n);
  EXPECT_NEAR(up.x, n.x, 1e-15);
  EXPECT_NEAR(up.y, n.y, 1e-15);
  EXPECT_NEAR(up.z, n.z, 1e-15);
}

}  // namespace
}  // namespace ocular
