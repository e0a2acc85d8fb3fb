// Tests of the deterministic sample streams (common/render/sampler.h): range, determinism,
// stratification of every aligned 2^k block, decorrelation of dimension pairs, and a 1D
// chi-square uniformity test (alpha = 1e-3, fixed seeds).
#include "common/render/sampler.h"
#include "tests/support/chi_square.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <set>
#include <string>
#include <vector>

namespace ocular {
namespace {

using test::chi_square;
using test::chi_square_p_value;

constexpr double ALPHA = 1e-3;
constexpr double PI = 3.14159265358979323846;

// 32-bit fixed-point value of a sample (exact: u = X * 2^-32).
uint32_t fixed(double u) { return uint32_t(u * 0x1p32); }

// The points of the 2^k samples starting at `first` of one pair are a (0,k,2)-net: for every
// shape 2^a x 2^(k-a) each elementary interval holds exactly one point.
::testing::AssertionResult is_02_net(uint64_t seed, uint64_t pixel, uint32_t dim_pair, uint32_t first,
                                     int k) {
  const uint32_t n = 1U << k;
  std::vector<uint32_t> xs(n), ys(n);
  for (uint32_t i = 0; i < n; ++i) {
    const Sample2 s = sample_2d(seed, pixel, first + i, dim_pair);
    xs[i] = fixed(s.u);
    ys[i] = fixed(s.v);
  }
  for (int a = 0; a <= k; ++a) {
    std::vector<int> count(n, 0);
    for (uint32_t i = 0; i < n; ++i) {
      const uint32_t bx = a == 0 ? 0 : xs[i] >> (32 - a);
      const uint32_t by = (k - a) == 0 ? 0 : ys[i] >> (32 - (k - a));
      ++count[(bx << (k - a)) | by];
    }
    for (uint32_t c = 0; c < n; ++c) {
      if (count[c] != 1) {
        return ::testing::AssertionFailure() << "k=" << k << " shape 2^" << a << " x 2^" << (k - a)
                                             << " cell " << c << " holds " << count[c] << " points";
      }
    }
  }
  return ::testing::AssertionSuccess();
}

TEST(Sampler, HashesAreBijectiveOnASampleAndMixBits) {
  std::set<uint32_t> seen32;
  std::set<uint64_t> seen64;
  for (uint32_t i = 0; i < 100000; ++i) {
    seen32.insert(hash_u32(i));
    seen64.insert(hash_u64(i));
  }
  EXPECT_EQ(seen32.size(), 100000U);
  EXPECT_EQ(seen64.size(), 100000U);
  // Avalanche: flipping one input bit flips about half of the output bits.
  double flips32 = 0, flips64 = 0;
  const int trials = 2000;
  for (int i = 0; i < trials; ++i) {
    const uint32_t x = hash_u32(uint32_t(i) * 7919U + 1U);
    const uint64_t y = hash_u64(uint64_t(i) * 0x9e3779b97f4a7c15ULL + 1U);
    flips32 += __builtin_popcount(hash_u32(x) ^ hash_u32(x ^ (1U << (i % 32))));
    flips64 += __builtin_popcountll(hash_u64(y) ^ hash_u64(y ^ (1ULL << (i % 64))));
  }
  EXPECT_NEAR(flips32 / trials, 16.0, 0.5);
  EXPECT_NEAR(flips64 / trials, 32.0, 0.8);
}

TEST(Sampler, ValuesAreInHalfOpenUnitInterval) {
  EXPECT_LT(u32_to_unit(0xffffffffU), 1.0);
  EXPECT_EQ(u32_to_unit(0xffffffffU), 1.0 - 0x1p-32);
  EXPECT_EQ(u32_to_unit(0U), 0.0);
  const uint32_t indices[] = {0U, 1U, 2U, 3U, 1000U, 65535U, 65536U, 0x7fffffffU, 0x80000000U,
                              0xfffffffeU, 0xffffffffU};
  for (uint64_t pixel = 0; pixel < 500; ++pixel) {
    for (uint32_t idx : indices) {
      for (uint32_t dim = 0; dim < 4; ++dim) {
        const Sample2 s = sample_2d(42, pixel * 1000003ULL, idx, dim);
        const double w = sample_1d(42, pixel * 1000003ULL, idx, dim);
        ASSERT_GE(s.u, 0.0);
        ASSERT_LT(s.u, 1.0);
        ASSERT_GE(s.v, 0.0);
        ASSERT_LT(s.v, 1.0);
        ASSERT_GE(w, 0.0);
        ASSERT_LT(w, 1.0);
        ASSERT_EQ(s.u, std::ldexp(double(fixed(s.u)), -32));  // exactly 32 bits
      }
    }
  }
}

TEST(Sampler, IsAPureFunctionOfItsArguments) {
  // Same arguments, any call order: identical bits. Different arguments: different values.
  std::vector<Sample2> forward, backward(1000);
  for (uint32_t i = 0; i < 1000; ++i) forward.push_back(sample_2d(7, 1234, i, 3));
  for (int i = 999; i >= 0; --i) backward[i] = sample_2d(7, 1234, uint32_t(i), 3);
  for (int i = 0; i < 1000; ++i) {
    EXPECT_EQ(forward[i].u, backward[i].u);
    EXPECT_EQ(forward[i].v, backward[i].v);
  }
  EXPECT_EQ(sample_1d(1, 2, 3, 4), sample_1d(1, 2, 3, 4));
  const Sample2 base = sample_2d(7, 1234, 5, 3);
  EXPECT_NE(base.u, sample_2d(8, 1234, 5, 3).u);
  EXPECT_NE(base.u, sample_2d(7, 1235, 5, 3).u);
  EXPECT_NE(base.u, sample_2d(7, 1234, 6, 3).u);
  EXPECT_NE(base.u, sample_2d(7, 1234, 5, 4).u);
  EXPECT_NE(sample_1d(7, 1234, 5, 3), sample_1d(7, 1234, 5, 4));
}

TEST(Sampler, KnownValuesPinTheStreams) {
  // The streams are a convention shared with the GPU path: a mirror (or an edit here) must
  // reproduce these bits exactly. Changing them changes every reference render.
  // SplitMix64's first output for state 0 is mix(golden gamma) = 0xe220a8397b1dcdaf.
  EXPECT_EQ(hash_u64(0x9e3779b97f4a7c15ULL), 0xe220a8397b1dcdafULL);
  EXPECT_EQ(hash_u64(1), 0x5692161d100b05e5ULL);
  EXPECT_EQ(hash_u32(1), 0x688990c0U);
  EXPECT_EQ(reverse_bits_u32(1U), 0x80000000U);
  EXPECT_EQ(reverse_bits_u32(0x12345678U), 0x1e6a2c48U);
  // Sobol dimension 1 direction numbers: 1, 11, 101, 1111 (Pascal's triangle mod 2).
  EXPECT_EQ(sobol_dim1(1), 0x80000000U);
  EXPECT_EQ(sobol_dim1(2), 0xc0000000U);
  EXPECT_EQ(sobol_dim1(4), 0xa0000000U);
  EXPECT_EQ(sobol_dim1(8), 0xf0000000U);
  EXPECT_EQ(sobol_dim1(3), 0x40000000U);
  // The byte-table form equals the bit-by-bit definition.
  for (uint32_t i = 0; i < 100000; ++i) {
    const uint32_t x = hash_u32(i);
    ASSERT_EQ(sobol_dim1(x), sobol_dim1_bitwise(x)) << x;
  }
  // A hoisted stream gives the same samples as the one-shot function.
  const SampleStream2D stream(5, 77, 3);
  for (uint32_t i = 0; i < 1000; ++i) {
    ASSERT_EQ(stream(i).u, sample_2d(5, 77, i, 3).u);
    ASSERT_EQ(stream(i).v, sample_2d(5, 77, i, 3).v);
  }
  const Sample2 a = sample_2d(0, 0, 0, 0), b = sample_2d(1, 2, 3, 4), c = sample_2d(42, 1000, 0xffffffffU, 7);
  EXPECT_EQ(fixed(a.u), 0x28a379ebU);
  EXPECT_EQ(fixed(a.v), 0x4bedf9a2U);
  EXPECT_EQ(fixed(b.u), 0xc45daec9U);
  EXPECT_EQ(fixed(b.v), 0x7062bf1fU);
  EXPECT_EQ(fixed(c.u), 0xa44260b5U);
  EXPECT_EQ(fixed(c.v), 0x3312e39eU);
  EXPECT_EQ(fixed(sample_1d(1, 2, 3, 4)), 0x843dd4bfU);
}

TEST(Sampler, FirstPowerOfTwoSamplesAreStratified) {
  for (uint64_t seed : {0ULL, 1ULL, 0xdeadbeefULL}) {
    for (uint64_t pixel : {0ULL, 17ULL, 1920ULL * 1080ULL - 1ULL}) {
      for (uint32_t dim : {0U, 1U, 7U}) {
        for (int k = 0; k <= 12; ++k) {
          ASSERT_TRUE(is_02_net(seed, pixel, dim, 0, k)) << "seed " << seed << " pixel " << pixel
                                                         << " dim " << dim;
        }
      }
    }
  }
}

TEST(Sampler, EveryAlignedBlockIsStratifiedIncludingTheLastIndices) {
  for (int k : {4, 8, 10}) {
    const uint32_t n = 1U << k;
    for (uint32_t first : {n, 5U * n, 0x80000000U, 0U - n}) {  // 0 - n: the last block before 2^32
      ASSERT_TRUE(is_02_net(3, 99, 2, first, k)) << "first " << first;
    }
  }
}

TEST(Sampler, OneDimensionalPrefixesAreStratified) {
  for (int k = 0; k <= 14; ++k) {
    const uint32_t n = 1U << k;
    std::vector<int> count(n, 0);
    for (uint32_t i = 0; i < n; ++i) {
      const uint32_t x = fixed(sample_1d(11, 5, i, 2));
      ++count[k == 0 ? 0 : x >> (32 - k)];
    }
    for (uint32_t c = 0; c < n; ++c) ASSERT_EQ(count[c], 1) << "k=" << k << " cell " << c;
  }
}

// Pearson correlation of two samples.
double correlation(const std::vector<double>& x, const std::vector<double>& y) {
  const size_t n = x.size();
  double mx = 0, my = 0;
  for (size_t i = 0; i < n; ++i) { mx += x[i]; my += y[i]; }
  mx /= double(n);
  my /= double(n);
  double sxy = 0, sxx = 0, syy = 0;
  for (size_t i = 0; i < n; ++i) {
    sxy += (x[i] - mx) * (y[i] - my);
    sxx += (x[i] - mx) * (x[i] - mx);
    syy += (y[i] - my) * (y[i] - my);
  }
  return sxy / std::sqrt(sxx * syy);
}

TEST(Sampler, DimensionPairsAreDecorrelated) {
  // Under independence the sample correlation is ~ N(0, 1/n); 4.5 sigma bounds give a
  // family-wise false-alarm rate far below alpha.
  const int n = 1 << 14;
  const double bound = 4.5 / std::sqrt(double(n));
  // Across pixels, at a fixed sample index.
  for (uint32_t idx : {0U, 1U, 37U}) {
    std::vector<double> u0, u1, v0, v1;
    for (int p = 0; p < n; ++p) {
      const Sample2 a = sample_2d(5, uint64_t(p), idx, 0), b = sample_2d(5, uint64_t(p), idx, 1);
      u0.push_back(a.u); v0.push_back(a.v); u1.push_back(b.u); v1.push_back(b.v);
    }
    EXPECT_LT(std::fabs(correlation(u0, u1)), bound) << "index " << idx;
    EXPECT_LT(std::fabs(correlation(v0, v1)), bound) << "index " << idx;
    EXPECT_LT(std::fabs(correlation(u0, v1)), bound) << "index " << idx;
    EXPECT_LT(std::fabs(correlation(u0, v0)), bound) << "index " << idx;
  }
  // Along the samples of one pixel: without the index shuffle both pairs would walk the same
  // (0,2)-sequence in the same order.
  for (uint64_t pixel : {0ULL, 12345ULL}) {
    std::vector<double> u0, u1, w0, w1;
    for (int i = 0; i < n; ++i) {
      u0.push_back(sample_2d(5, pixel, uint32_t(i), 0).u);
      u1.push_back(sample_2d(5, pixel, uint32_t(i), 1).u);
      w0.push_back(sample_1d(5, pixel, uint32_t(i), 0));
      w1.push_back(sample_1d(5, pixel, uint32_t(i), 1));
    }
    EXPECT_LT(std::fabs(correlation(u0, u1)), bound);
    EXPECT_LT(std::fabs(correlation(w0, w1)), bound);
    EXPECT_LT(std::fabs(correlation(u0, w0)), bound);
  }
}

TEST(Sampler, PairsOfDifferentDimensionsFillTheSquareUniformly) {
  // (u of pair 0, u of pair 1) over the samples of one pixel: a 16x16 chi-square test.
  const int n = 1 << 16, side = 16;
  std::vector<double> counts(side * side, 0.0);
  for (int i = 0; i < n; ++i) {
    const double a = sample_2d(9, 77, uint32_t(i), 0).u, b = sample_2d(9, 77, uint32_t(i), 1).u;
    ++counts[int(a * side) * side + int(b * side)];
  }
  const double chi2 = chi_square(counts, double(n) / double(counts.size()));
  const double p = chi_square_p_value(chi2, int(counts.size()) - 1);
  RecordProperty("chi2", std::to_string(chi2));
  RecordProperty("p_value", std::to_string(p));
  std::printf("cross-pair 16x16: chi2 = %.2f (dof %zu), p = %.4g\n", chi2, counts.size() - 1, p);
  EXPECT_GT(p, ALPHA);
}

TEST(Sampler, OneDimensionalChiSquareAcrossPixels) {
  // Across pixels the scrambles are independent, so sample_1d at a fixed index behaves like
  // i.i.d. uniform numbers: a 64-bin chi-square test at alpha = 1e-3.
  const int n = 1 << 16, bins = 64;
  for (uint32_t idx : {0U, 3U}) {
    std::vector<double> counts(bins, 0.0);
    for (int p = 0; p < n; ++p) ++counts[int(sample_1d(2024, uint64_t(p), idx, 0) * bins)];
    const double chi2 = chi_square(counts, double(n) / bins);
    const double pv = chi_square_p_value(chi2, bins - 1);
    std::printf("1D uniformity (index %u): chi2 = %.2f (dof %d), p = %.4g\n", idx, chi2, bins - 1, pv);
    EXPECT_GT(pv, ALPHA);
  }
}

TEST(Sampler, ChiSquarePValueMatchesClosedForms) {
  // Even dof k: Q(k/2, x/2) = exp(-x/2) sum_{i < k/2} (x/2)^i / i!  (Poisson tail).
  auto even_dof_sf = [](double x, int k) {
    double term = std::exp(-0.5 * x), sum = 0.0;
    for (int i = 0; i < k / 2; ++i) {
      sum += term;
      term *= 0.5 * x / (i + 1);
    }
    return sum;
  };
  for (int k : {2, 10, 64, 160}) {
    for (double x : {0.5, 0.8 * k, double(k), 1.3 * k + 5.0, 2.0 * k + 30.0}) {
      const double expect = even_dof_sf(x, k);
      EXPECT_NEAR(chi_square_p_value(x, k), expect, 1e-12 + 1e-9 * expect) << "k " << k << " x " << x;
    }
  }
  // Odd dof: k = 1 erfc(sqrt(x/2)); k = 3 adds sqrt(2x/pi) exp(-x/2).
  for (double x : {0.1, 1.0, 3.841458820694124, 12.0}) {
    EXPECT_NEAR(chi_square_p_value(x, 1), std::erfc(std::sqrt(0.5 * x)), 1e-12);
    EXPECT_NEAR(chi_square_p_value(x, 3),
                std::erfc(std::sqrt(0.5 * x)) + std::sqrt(2.0 * x / PI) * std::exp(-0.5 * x), 1e-12);
  }
  EXPECT_NEAR(chi_square_p_value(3.841458820694124, 1), 0.05, 1e-9);
}

}  // namespace
}  // namespace ocular
