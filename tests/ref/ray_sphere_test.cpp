// Tests of cpu_ref/ray_sphere against closed forms: head-on and oblique hits, hits from
// inside, misses, grazing rays at r(1 -+ 1e-9), the open (tmin, tmax) interval, far-from-
// origin coordinates, tiny distant spheres, degenerate input, and random rays against an
// extended-precision reference.
#include "cpu_ref/render/ray_sphere.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>

#include "common/render/sampler.h"

namespace ocular {
namespace {

constexpr double PI = 3.14159265358979323846;
constexpr double INF = std::numeric_limits<double>::infinity();

bool hit(const Vec3d& o, const Vec3d& d, const Vec3d& c, double r, double* t, double tmin = 0.0,
         double tmax = INF) {
  return intersect_sphere(o, d, c, r, tmin, tmax, t);
}

// |o + t d - c| / r - 1
double surface_residual(const Vec3d& o, const Vec3d& d, const Vec3d& c, double r, double t) {
  return length(o + d * t - c) / r - 1.0;
}

Vec3d random_unit(uint32_t i) {
  const Sample2 s = sample_2d(99, i, 0, 0);
  const double z = 1.0 - 2.0 * s.u, q = std::sqrt(std::fmax(0.0, 1.0 - z * z));
  return {q * std::cos(2.0 * PI * s.v), q * std::sin(2.0 * PI * s.v), z};
}

TEST(RaySphere, HeadOnHitIsExact) {
  double t = -1;
  ASSERT_TRUE(hit({0, 0, -10}, {0, 0, 1}, {0, 0, 0}, 2.0, &t));
  EXPECT_EQ(t, 8.0);
  ASSERT_TRUE(hit({3, -4, 7}, {-1, 0, 0}, {-5, -4, 7}, 0.5, &t));
  EXPECT_EQ(t, 7.5);
}

TEST(RaySphere, ObliqueHitMatchesHandComputation) {
  // Ray along (3,4,0)/5 from the origin; sphere at (10, 0, 0), r = 7. Closest approach at
  // t = 6 (distance 8 from the center): 8 > 7, miss. With r = 10: t = 6 - sqrt(100 - 64) = 0.
  // Use r = 9: t = 6 - sqrt(81 - 64) = 6 - sqrt(17).
  const Vec3d d{0.6, 0.8, 0.0};
  double t = -1;
  EXPECT_FALSE(hit({0, 0, 0}, d, {10, 0, 0}, 7.0, &t));
  ASSERT_TRUE(hit({0, 0, 0}, d, {10, 0, 0}, 9.0, &t));
  EXPECT_NEAR(t, 6.0 - std::sqrt(17.0), 1e-14);
  EXPECT_NEAR(surface_residual({0, 0, 0}, d, {10, 0, 0}, 9.0, t), 0.0, 1e-15);
}

TEST(RaySphere, FromInsideReturnsTheFarRoot) {
  double t = -1;
  ASSERT_TRUE(hit({0, 0, 0.5}, {0, 0, 1}, {0, 0, 0}, 2.0, &t));
  EXPECT_EQ(t, 1.5);
  ASSERT_TRUE(hit({1, 2, 3}, normalize(Vec3d{1, -1, 2}), {1, 2, 3}, 0.25, &t));  // from the center
  EXPECT_NEAR(t, 0.25, 1e-15);
  ASSERT_TRUE(hit({0, 0, 0.5}, {0, 0, -1}, {0, 0, 0}, 2.0, &t));
  EXPECT_EQ(t, 2.5);
}

TEST(RaySphere, Misses) {
  double t = 123.0;
  EXPECT_FALSE(hit({0, 3, -10}, {0, 0, 1}, {0, 0, 0}, 2.0, &t));   // passes beside
  EXPECT_FALSE(hit({0, 0, 10}, {0, 0, 1}, {0, 0, 0}, 2.0, &t));    // sphere behind
  EXPECT_FALSE(hit({0, 0, -10}, {0, 0, -1}, {0, 0, 0}, 2.0, &t));  // pointing away
  EXPECT_EQ(t, 123.0);  // untouched on a miss
}

TEST(RaySphere, GrazingRaysJustInsideHitJustOutsideMiss) {
  for (double r : {1e-3, 1.0, 1.7, 1e3}) {
    const double center_x = 10.0 * r;
    for (double sign : {-1.0, 1.0}) {
      const double b = r * (1.0 + sign * 1e-9);  // distance of the ray from the center
      double t = -1;
      const bool h = hit({0, b, 0}, {1, 0, 0}, {center_x, 0, 0}, r, &t);
      if (sign < 0) {
        ASSERT_TRUE(h) << "r " << r;
        const double half_chord = std::sqrt((r - b) * (r + b));
        EXPECT_NEAR(t, center_x - half_chord, 1e-12 * center_x) << "r " << r;
        EXPECT_NEAR(surface_residual({0, b, 0}, {1, 0, 0}, {center_x, 0, 0}, r, t), 0.0, 1e-9);
      } else {
        EXPECT_FALSE(h) << "r " << r;
      }
    }
  }
  // Exactly tangent: one root at the closest approach.
  double t = -1;
  ASSERT_TRUE(hit({0, 2, 0}, {1, 0, 0}, {5, 0, 0}, 2.0, &t));
  EXPECT_EQ(t, 5.0);
  // Tangent with the origin at the tangent point: both roots are 0, outside (0, inf).
  EXPECT_FALSE(hit({5, 2, 0}, {1, 0, 0}, {5, 0, 0}, 2.0, &t));
}

TEST(RaySphere, OpenIntervalIsRespected) {
  const Vec3d o{0, 0, -10}, d{0, 0, 1}, c{0, 0, 0};
  double t = -1;
  EXPECT_FALSE(hit(o, d, c, 2.0, &t, 0.0, 7.9));
  EXPECT_FALSE(hit(o, d, c, 2.0, &t, 0.0, 8.0));  // tmax is exclusive
  ASSERT_TRUE(hit(o, d, c, 2.0, &t, 0.0, 8.1));
  EXPECT_EQ(t, 8.0);
  ASSERT_TRUE(hit(o, d, c, 2.0, &t, 8.0, INF));  // tmin is exclusive: the far root
  EXPECT_EQ(t, 12.0);
  ASSERT_TRUE(hit(o, d, c, 2.0, &t, 9.0, 20.0));
  EXPECT_EQ(t, 12.0);
  EXPECT_FALSE(hit(o, d, c, 2.0, &t, 12.0, 20.0));
  EXPECT_FALSE(hit(o, d, c, 2.0, &t, 9.0, 11.0));
  ASSERT_TRUE(hit(o, d, c, 2.0, &t, -20.0, 20.0));  // negative tmin allowed
  EXPECT_EQ(t, 8.0);
}

TEST(RaySphere, FarFromTheOriginGivesTheSameT) {
  const Vec3d offset{1e5, -1e5, 1e5};
  for (uint32_t i = 0; i < 2000; ++i) {
    const Vec3d c{0.3, -0.2, 0.1};
    const double r = 1.0 + 0.5 * sample_1d(5, i, 0, 0);
    const Vec3d d = random_unit(i);
    // Aim from 20 A away at a point within 1.2 r of the center (hits and misses).
    const Vec3d target = c + random_unit(i + 100000U) * (1.2 * r * sample_1d(5, i, 0, 1));
    const Vec3d o = target - d * 20.0;
    double t_near = -1, t_far = -1;
    const bool h_near = hit(o, d, c, r, &t_near);
    const bool h_far = hit(o + offset, d, c + offset, r, &t_far);
    // A ray within ~1e-10 A of tangency may legitimately flip; none of these is that close.
    ASSERT_EQ(h_near, h_far) << i;
    if (h_near) {
      EXPECT_NEAR(t_near, t_far, 1e-7) << i;
      EXPECT_NEAR(surface_residual(o + offset, d, c + offset, r, t_far), 0.0, 1e-9);
    }
  }
}

TEST(RaySphere, TinySphereFarAway) {
  const double r = 1e-3, dist = 1e4;
  double t = -1;
  // Axis-aligned, so the perpendicular offset is exact.
  ASSERT_TRUE(hit({0, 0, 0}, {1, 0, 0}, {dist, 0, 0}, r, &t));
  EXPECT_NEAR(t, dist - r, 1e-9);
  const double b_in = r * (1.0 - 1e-6), b_out = r * (1.0 + 1e-6);
  ASSERT_TRUE(hit({0, 0, 0}, {1, 0, 0}, {dist, b_in, 0}, r, &t));
  EXPECT_NEAR(t, dist - std::sqrt((r - b_in) * (r + b_in)), 1e-9);
  EXPECT_FALSE(hit({0, 0, 0}, {1, 0, 0}, {dist, b_out, 0}, r, &t));
  // Oblique direction, also 1e5 A from the origin.
  const Vec3d d = normalize(Vec3d{1, 2, 3}), o{1e5, 1e5, -1e5};
  const Vec3d c = o + d * dist;
  ASSERT_TRUE(hit(o, d, c, r, &t));
  EXPECT_NEAR(t, dist - r, 1e-7);
  EXPECT_NEAR(surface_residual(o, d, c, r, t), 0.0, 1e-6);  // c itself is rounded at ~1e-11 A
}

TEST(RaySphere, DegenerateInputGivesNoHitAndNoNaN) {
  double t = 42.0;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(hit({0, 0, -10}, {0, 0, 1}, {0, 0, 0}, 0.0, &t));
  EXPECT_FALSE(hit({0, 0, -10}, {0, 0, 1}, {0, 0, 0}, -1.0, &t));
  EXPECT_FALSE(hit({0, 0, -10}, {0, 0, 1}, {0, 0, 0}, nan, &t));
  EXPECT_FALSE(hit({0, 0, -10}, {0, 0, 1}, {0, 0, 0}, INF, &t));
  EXPECT_FALSE(hit({nan, 0, -10}, {0, 0, 1}, {0, 0, 0}, 1.0, &t));
  EXPECT_FALSE(hit({0, 0, -10}, {nan, 0, 1}, {0, 0, 0}, 1.0, &t));
  EXPECT_FALSE(hit({0, 0, -10}, {0, 0, 1}, {0, 0, 0}, 1.0, &t, nan, INF));
  EXPECT_EQ(t, 42.0);
}

TEST(RaySphere, RandomRaysMatchExtendedPrecisionReference) {
  int hits = 0;
  for (uint32_t i = 0; i < 20000; ++i) {
    const Vec3d c = (random_unit(i) * 3.0);
    const double r = 0.1 + 2.0 * sample_1d(7, i, 0, 0);
    const Vec3d o = random_unit(i + 900000U) * (10.0 * sample_1d(7, i, 0, 1));
    // Aim at a point within 1.3 r of the center: a mix of hits, misses and inside origins.
    const Vec3d target = c + random_unit(i + 500000U) * (1.3 * r * sample_1d(7, i, 0, 2));
    if (length(target - o) < 1e-6) continue;
    const Vec3d d = normalize(target - o);
    double t = -1;
    const bool h = hit(o, d, c, r, &t);
    // Reference: the textbook quadratic in long double.
    const long double fx = (long double)o.x - c.x, fy = (long double)o.y - c.y, fz = (long double)o.z - c.z;
    const long double b = fx * d.x + fy * d.y + fz * d.z;
    const long double cc = fx * fx + fy * fy + fz * fz - (long double)r * r;
    const long double disc = b * b - cc;
    bool ref_hit = false;
    long double ref_t = 0;
    if (disc >= 0) {
      const long double s = std::sqrt(disc);
      if (-b - s > 0) { ref_hit = true; ref_t = -b - s; }
      else if (-b + s > 0) { ref_hit = true; ref_t = -b + s; }
    }
    if (std::fabs((double)disc) < 1e-9 || std::fabs((double)cc) < 1e-9) continue;  // too close to call
    ASSERT_EQ(h, ref_hit) << i;
    if (h) {
      ++hits;
      EXPECT_NEAR(t, (double)ref_t, 1e-11 * (1.0 + (double)ref_t)) << i;
      EXPECT_NEAR(surface_residual(o, d, c, r, t), 0.0, 1e-12) << i;
    }
  }
  EXPECT_GT(hits, 10000);
}

}  // namespace
}  // namespace ocular
