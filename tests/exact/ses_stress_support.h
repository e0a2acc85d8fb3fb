// Shared by the SES stress tests (tests/exact/ses_stress_test.cpp, ses_stress_slow_test.cpp):
// the invariants every SES must satisfy and the random-cluster corpus.
#pragma once
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "cpu_ref/exact/ses_area.h"
#include "tests/exact/brute_ses.h"

namespace ocular::test {

// The invariants every SES must satisfy: finite, per-atom areas summing to the total, closed.
inline void expect_sound(const SesArea& s, const std::string& what) {
  ASSERT_TRUE(std::isfinite(s.total_A2) && std::isfinite(s.volume_A3)) << what;
  EXPECT_GE(s.total_A2, 0) << what;
  EXPECT_GE(s.volume_A3, 0) << what;
  double sum = 0;
  for (double a : s.per_atom_A2) {
    ASSERT_TRUE(std::isfinite(a) && a >= -1e-12) << what;
    sum += a;
  }
  EXPECT_NEAR(sum, s.total_A2, 1e-9 * std::max(1.0, s.total_A2)) << what;
  EXPECT_LE(length(s.normal_integral_A2), 1e-9 * std::max(1.0, s.total_A2))
      << what << ": the surface is not closed (integral of n dA = " << s.normal_integral_A2.x << ", "
      << s.normal_integral_A2.y << ", " << s.normal_integral_A2.z << ")";
}

// Deterministic xorshift clusters: 14 atoms, radii 1.0 - 2.0 A, in a cube of side 8 A.
inline void random_cluster(int seed, std::vector<Vec3d>& c, std::vector<double>& r) {
  uint64_t st = 0x9E3779B97F4A7C15ULL * uint64_t(seed + 1);
  auto rnd = [&]() {
    st ^= st << 13;
    st ^= st >> 7;
    st ^= st << 17;
    return double(st >> 11) / double(1ULL << 53);
  };
  c.clear();
  r.clear();
  for (int k = 0; k < 14; ++k) {
    c.push_back({-4 + 8 * rnd(), -4 + 8 * rnd(), -4 + 8 * rnd()});
    r.push_back(1.0 + rnd());
  }
}

// Seeds 0 .. seeds - 1 at probes 1 - 8 A: never refused, always sound; every grid_every-th case
// also against the grid integration of the volume (40^3 points: within 2 %).
// Returns the number of cases that gave a sound surface.
inline size_t run_random_clusters(int seeds, size_t grid_every) {
  size_t cases = 0, flagged = 0;
  std::vector<Vec3d> c;
  std::vector<double> r;
  for (int seed = 0; seed < seeds; ++seed) {
    random_cluster(seed, c, r);
    for (double p : {1.0, 1.4, 2.0, 3.0, 5.0, 8.0}) {
      const std::string what = "seed " + std::to_string(seed) + " p " + std::to_string(p);
      SesArea s;
      try {
        s = ses_area(c, r, p);
      } catch (const std::exception& e) {
        ADD_FAILURE() << what << ": " << e.what();
        return cases;
      }
      expect_sound(s, what);
      flagged += s.clipped_probes;
      if (cases % grid_every == 0) {
        BruteSes b(c, r, p);
        EXPECT_NEAR(s.volume_A3, b.volume(40), 2e-2 * s.volume_A3) << what;
      }
      ++cases;
      if (::testing::Test::HasFailure()) return cases;
    }
  }
  std::printf("%zu cases, 0 refused, %zu concave patches integrated\n", cases, flagged);
  return cases;
}

}  // namespace ocular::test
