// ring_window_may_reach_polygon (cpu_ref/exact/ses_concave_clip.h), the rigorous filter of the
// clip detection, against brute force: random spherical triangles on a probe sphere and
// random ring arcs around it, the distance from the arc to the triangle sampled densely on
// both (an upper bound of the true distance). Wherever the filter says "cannot reach", the
// sampled distance is at least p; wherever the samples come clearly within p, it says "may";
// and it proves the clearly distant arcs (a 6 % margin) unreachable, every one.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "cpu_ref/exact/ses_concave_clip.h"

namespace ocular {
namespace {

double det3(const Vec3d& a, const Vec3d& b, const Vec3d& c) { return dot(a, cross(b, c)); }

TEST(RingWindow, AgreesWithDenseSampling) {
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> u(-1, 1), u01(0, 1);
  auto unit = [&] {
    for (;;) {
      const Vec3d v{u(rng), u(rng), u(rng)};
      if (length2(v) > 1e-2 && length2(v) <= 1) return normalize(v);
    }
  };
  size_t far = 0, reaching = 0, proven_far = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const double p = trial % 3 == 0 ? 1.0 : (trial % 3 == 1 ? 1.4 : 3.0);
    // A triangle of corners about 0.3-1 rad from its middle, counterclockwise from outside.
    const Vec3d mid = unit();
    std::vector<Vec3d> corners;
    for (int k = 0; k < 3; ++k) corners.push_back(normalize(mid + unit() * (0.3 + 0.7 * u01(rng))));
    if (det3(corners[0], corners[1], corners[2]) < 0) std::swap(corners[1], corners[2]);
    if (!(det3(corners[0], corners[1], corners[2]) > 1e-3)) continue;
    // A ring near the probe sphere, an arc of it.
    const Vec3d center = mid * (p * (0.5 + 2.5 * u01(rng))) + unit() * (p * u01(rng));
    const Vec3d axis = unit();
    const Vec3d e1 = normalize(cross(axis, unit()));
    const Vec3d e2 = cross(axis, e1);
    const double rho = p * (0.2 + 3.8 * u01(rng));
    const double lo = 6.2831853 * u01(rng), hi = lo + 6.2831853 * u01(rng);
    // Dense samples: 1500 on the arc; the triangle by a barycentric grid of 40 (861 points).
    std::vector<Vec3d> tri;
    const int N = 40;
    for (int a = 0; a <= N; ++a)
      for (int b = 0; a + b <= N; ++b)
        tri.push_back(normalize(corners[0] * double(a) + corners[1] * double(b) + corners[2] * double(N - a - b)) * p);
    double best = HUGE_VAL;
    for (int k = 0; k <= 1500; ++k) {
      const double t = lo + (hi - lo) * k / 1500.0;
      const Vec3d y = center + (e1 * std::cos(t) + e2 * std::sin(t)) * rho;
      for (const Vec3d& x : tri) best = std::min(best, length2(y - x));
    }
    best = std::sqrt(best);
    const bool may = ring_window_may_reach_polygon(center, e1, e2, rho, lo, hi, corners, p);
    if (!may) {
      EXPECT_GE(best, p * (1 - 1e-9)) << "trial " << trial << ": proven unreachable, sampled " << best / p << " p";
    }
    if (best < 0.99 * p) {
      ++reaching;
      EXPECT_TRUE(may) << "trial " << trial;
    }
    if (best > 1.06 * p) {  // beyond the samplings' error (3 % of p)
      ++far;
      proven_far += !may;
    }
  }
  EXPECT_GT(reaching, 30u);
  EXPECT_GT(far, 80u);
  EXPECT_EQ(proven_far, far);  // the filter proves every clearly distant arc
  std::printf("[ring window] %zu arcs within 0.99 p (all kept), %zu beyond 1.06 p (%zu proven)\n", reaching, far,
              proven_far);
}

}  // namespace
}  // namespace ocular
