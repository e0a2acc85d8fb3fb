// Tests of cpu_ref/ray_cylinder against closed forms (side, caps, open ends, axis-parallel
// and grazing rays, rays from inside, the open (tmin, tmax) interval, far-from-origin
// coordinates, degenerate input), of cylinder_bounds, and of random rays against the
// implicit surface and a brute-force ray march.
#include "cpu_ref/render/ray_cylinder.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "common/render/sampler.h"

namespace ocular {
namespace {

constexpr double PI = 3.14159265358979323846;
constexpr double INF = std::numeric_limits<double>::infinity();
constexpr double NAN_D = std::numeric_limits<double>::quiet_NaN();

// The canonical cylinder: axis z from (0,0,0) to (0,0,4), radius 1.
const Vec3d P0{0, 0, 0}, P1{0, 0, 4};

struct Result {
  bool hit;
  CylinderHit h;
};

Result cast(const Vec3d& o, const Vec3d& d, const Vec3d& p0, const Vec3d& p1, double r, bool cap0,
            bool cap1, double tmin = 0.0, double tmax = INF) {
  Result res{false, CylinderHit{-1.0, Vec3d{}, -1}};
  res.hit = intersect_cylinder(o, d, p0, p1, r, cap0, cap1, tmin, tmax, &res.h);
  return res;
}

void expect_vec_near(const Vec3d& a, const Vec3d& b, double tol) {
  EXPECT_NEAR(a.x, b.x, tol);
  EXPECT_NEAR(a.y, b.y, tol);
  EXPECT_NEAR(a.z, b.z, tol);
}

Vec3d random_unit(uint64_t i) {
  const Sample2 s = sample_2d(4321, i, 0, 0);
  const double z = 1.0 - 2.0 * s.u, q = std::sqrt(std::fmax(0.0, 1.0 - z * z));
  return {q * std::cos(2.0 * PI * s.v), q * std::sin(2.0 * PI * s.v), z};
}

// Geometry of a hit relative to the cylinder: axial coordinate s and distance from the axis.
struct Local {
  double s, radial;
};
Local local_coords(const Vec3d& p, const Vec3d& p0, const Vec3d& p1) {
  const Vec3d a = normalize(p1 - p0);
  const Vec3d rel = p - p0;
  const double s = dot(rel, a);
  return {s, length(rel - a * s)};
}

// Checks that a reported hit lies on the surface part it names, with the right normal.
void check_hit_geometry(const Vec3d& o, const Vec3d& d, const Vec3d& p0, const Vec3d& p1, double r,
                        const CylinderHit& h, double rel_tol) {
  const Vec3d a = normalize(p1 - p0);
  const double len = length(p1 - p0);
  const Vec3d p = o + d * h.t;
  const Local l = local_coords(p, p0, p1);
  const double scale = std::fmax(r, len);
  EXPECT_NEAR(length(h.normal), 1.0, 1e-12);
  if (h.part == 0) {
    EXPECT_NEAR(l.radial, r, rel_tol * r) << "side hit off the surface";
    EXPECT_GE(l.s, -rel_tol * scale);
    EXPECT_LE(l.s, len + rel_tol * scale);
    EXPECT_NEAR(dot(h.normal, a), 0.0, 1e-12) << "side normal not perpendicular to the axis";
    const Vec3d rel = p - p0;
    const Vec3d outward = normalize(rel - a * dot(rel, a));
    EXPECT_NEAR(dot(h.normal, outward), 1.0, 1e-9) << "side normal not outward";
  } else {
    ASSERT_TRUE(h.part == 1 || h.part == 2) << h.part;
    const double s_cap = h.part == 1 ? 0.0 : len;
    EXPECT_NEAR(l.s, s_cap, rel_tol * scale) << "cap hit off its plane";
    EXPECT_LE(l.radial, r * (1.0 + rel_tol));
    expect_vec_near(h.normal, h.part == 1 ? -a : a, 1e-15);
  }
}

TEST(RayCylinder, HeadOnSideHitIsExact) {
  const Result r = cast({-5, 0, 2}, {1, 0, 0}, P0, P1, 1.0, true, true);
  ASSERT_TRUE(r.hit);
  EXPECT_EQ(r.h.t, 4.0);
  EXPECT_EQ(r.h.part, 0);
  expect_vec_near(r.h.normal, {-1, 0, 0}, 0.0);
}

TEST(RayCylinder, FromInsideHitsTheWallWithOutwardNormal) {
  const Result r = cast({0, 0, 2}, {1, 0, 0}, P0, P1, 1.0, true, true);
  ASSERT_TRUE(r.hit);
  EXPECT_EQ(r.h.t, 1.0);
  EXPECT_EQ(r.h.part, 0);
  expect_vec_near(r.h.normal, {1, 0, 0}, 0.0);  // outward = along the ray: not flipped
  // Inside, going up towards the cap at p1.
  const Result up = cast({0.2, 0.1, 1}, {0, 0, 1}, P0, P1, 1.0, true, true);
  ASSERT_TRUE(up.hit);
  EXPECT_EQ(up.h.t, 3.0);
  EXPECT_EQ(up.h.part, 2);
  expect_vec_near(up.h.normal, {0, 0, 1}, 0.0);
  EXPECT_FALSE(cast({0.2, 0.1, 1}, {0, 0, 1}, P0, P1, 1.0, true, false).hit);  // open top
}

TEST(RayCylinder, Misses) {
  EXPECT_FALSE(cast({-5, 2, 2}, {1, 0, 0}, P0, P1, 1.0, true, true).hit);    // beside
  EXPECT_FALSE(cast({-5, 0, 5}, {1, 0, 0}, P0, P1, 1.0, true, true).hit);    // above the top
  EXPECT_FALSE(cast({-5, 0, -0.5}, {1, 0, 0}, P0, P1, 1.0, true, true).hit); // below the bottom
  EXPECT_FALSE(cast({5, 0, 2}, {1, 0, 0}, P0, P1, 1.0, true, true).hit);     // behind
  Result r = cast({-5, 0, 2}, {-1, 0, 0}, P0, P1, 1.0, true, true);          // pointing away
  EXPECT_FALSE(r.hit);
  EXPECT_EQ(r.h.t, -1.0);  // untouched
}

TEST(RayCylinder, GrazingRaysTangentToTheSide) {
  for (double radius : {1e-3, 1.0, 250.0}) {
    const Vec3d p1{0, 0, 4 * radius};
    const double x0 = -5.0 * radius;
    const double b_in = radius * (1.0 - 1e-9), b_out = radius * (1.0 + 1e-9);
    const Result in = cast({x0, b_in, 2 * radius}, {1, 0, 0}, P0, p1, radius, true, true);
    ASSERT_TRUE(in.hit) << radius;
    EXPECT_EQ(in.h.part, 0);
    EXPECT_NEAR(in.h.t, -x0 - std::sqrt((radius - b_in) * (radius + b_in)), 1e-12 * -x0);
    check_hit_geometry({x0, b_in, 2 * radius}, {1, 0, 0}, P0, p1, radius, in.h, 1e-9);
    EXPECT_FALSE(cast({x0, b_out, 2 * radius}, {1, 0, 0}, P0, p1, radius, true, true).hit) << radius;
    // Oblique grazing (the tangent line also climbs along the axis).
    const Vec3d d = normalize(Vec3d{1, 0, 0.3});
    const Vec3d o{x0, b_in, 0.5 * radius};
    const Result ob = cast(o, d, P0, p1, radius, false, false);
    ASSERT_TRUE(ob.hit) << radius;
    const double tx = (-x0 - std::sqrt((radius - b_in) * (radius + b_in)));  // in x
    EXPECT_NEAR(ob.h.t, tx / d.x, 1e-11 * tx);
    check_hit_geometry(o, d, P0, p1, radius, ob.h, 1e-9);
    EXPECT_FALSE(cast({x0, b_out, 0.5 * radius}, d, P0, p1, radius, false, false).hit);
  }
}

TEST(RayCylinder, AxisParallelRays) {
  const Vec3d up{0, 0, 1}, down{0, 0, -1};
  // Inside the radius: only the caps.
  Result r = cast({0.5, 0, -3}, up, P0, P1, 1.0, true, true);
  ASSERT_TRUE(r.hit);
  EXPECT_EQ(r.h.t, 3.0);
  EXPECT_EQ(r.h.part, 1);
  expect_vec_near(r.h.normal, {0, 0, -1}, 0.0);
  r = cast({0.5, 0, -3}, up, P0, P1, 1.0, false, true);
  ASSERT_TRUE(r.hit);
  EXPECT_EQ(r.h.t, 7.0);
  EXPECT_EQ(r.h.part, 2);
  expect_vec_near(r.h.normal, {0, 0, 1}, 0.0);
  r = cast({0.3, -0.4, 9}, down, P0, P1, 1.0, true, true);
  ASSERT_TRUE(r.hit);
  EXPECT_EQ(r.h.t, 5.0);
  EXPECT_EQ(r.h.part, 2);
  EXPECT_FALSE(cast({0.5, 0, -3}, up, P0, P1, 1.0, false, false).hit);  // open: straight through
  EXPECT_FALSE(cast({0, 0, 2}, up, P0, P1, 1.0, false, false).hit);
  // Outside the radius: miss, capped or not.
  for (bool cap : {false, true}) {
    EXPECT_FALSE(cast({1.5, 0, -3}, up, P0, P1, 1.0, cap, cap).hit);
    EXPECT_FALSE(cast({0, -1.0 - 1e-9, 10}, down, P0, P1, 1.0, cap, cap).hit);
  }
  // Along a tilted axis, where d - (d.a) a is not exactly zero in floating point.
  const Vec3d q0{1.1, -2.3, 0.7}, axis = normalize(Vec3d{1, 2, -2}), q1 = q0 + axis * 3.0;
  Vec3d t, b;
  {
    // Any unit vector perpendicular to the axis.
    t = normalize(cross(axis, Vec3d{1, 0, 0}));
    b = cross(axis, t);
  }
  const Vec3d inside_start = q0 + t * 0.3 + b * 0.2 - axis * 2.0;
  r = cast(inside_start, axis, q0, q1, 0.5, true, true);
  ASSERT_TRUE(r.hit);
  EXPECT_EQ(r.h.part, 1);
  EXPECT_NEAR(r.h.t, 2.0, 1e-12);
  expect_vec_near(r.h.normal, -axis, 1e-15);
  EXPECT_FALSE(cast(inside_start, axis, q0, q1, 0.5, false, false).hit);
  EXPECT_FALSE(cast(q0 + t * 0.6 - axis * 2.0, axis, q0, q1, 0.5, true, true).hit);
}

TEST(RayCylinder, RayThroughAnOpenEndHitsTheInnerWall) {
  // From below the open bottom, entering the opening at x = 0.5 and climbing to the wall
  // x = 1 at z = 1: t = |(1, 0, 2)| = sqrt(5).
  const Vec3d o{0, 0, -1}, d = normalize(Vec3d{1, 0, 2});
  Result r = cast(o, d, P0, P1, 1.0, false, true);
  ASSERT_TRUE(r.hit);
  EXPECT_EQ(r.h.part, 0);
  EXPECT_NEAR(r.h.t, std::sqrt(5.0), 1e-15);
  expect_vec_near(r.h.normal, {1, 0, 0}, 1e-15);
  EXPECT_GT(dot(r.h.normal, d), 0.0);  // outward normal points away from the ray
  check_hit_geometry(o, d, P0, P1, 1.0, r.h, 1e-12);
  // The same ray with the bottom capped hits the cap first at z = 0: t = sqrt(5) / 2.
  r = cast(o, d, P0, P1, 1.0, true, true);
  ASSERT_TRUE(r.hit);
  EXPECT_EQ(r.h.part, 1);
  EXPECT_NEAR(r.h.t, 0.5 * std::sqrt(5.0), 1e-15);
  // Through the top opening, from above, downwards.
  r = cast({0, 0, 5}, normalize(Vec3d{-1, 0, -2}), P0, P1, 1.0, true, false);
  ASSERT_TRUE(r.hit);
  EXPECT_EQ(r.h.part, 0);
  EXPECT_NEAR(r.h.t, std::sqrt(5.0), 1e-15);
  expect_vec_near(r.h.normal, {-1, 0, 0}, 1e-15);
}

TEST(RayCylinder, CapsFromOutside) {
  Result r = cast({0.3, 0.2, 10}, {0, 0, -1}, P0, P1, 1.0, true, true);
  ASSERT_TRUE(r.hit);
  EXPECT_EQ(r.h.t, 6.0);
  EXPECT_EQ(r.h.part, 2);
  expect_vec_near(r.h.normal, {0, 0, 1}, 0.0);
  // Oblique onto the bottom cap: from (-1, 0, -2) along (1, 0, 2)/sqrt(5) lands at (0, 0, 0).
  const Vec3d d = normalize(Vec3d{1, 0, 2});
  r = cast({-1, 0, -2}, d, P0, P1, 1.0, true, true);
  ASSERT_TRUE(r.hit);
  EXPECT_EQ(r.h.part, 1);
  EXPECT_NEAR(r.h.t, std::sqrt(5.0), 1e-14);
  expect_vec_near(r.h.normal, {0, 0, -1}, 0.0);
  // The cap disk ends at the radius: an axis-parallel ray 1e-9 outside it misses both caps
  // and, being parallel to the side, the side too.
  r = cast({1.0 + 1e-9, 0, -1}, {0, 0, 1}, P0, P1, 1.0, true, true);
  EXPECT_FALSE(r.hit);
}

// A rigid frame to place the canonical configurations anywhere.
struct Frame {
  Vec3d origin, ex, ey, ez;
  Vec3d point(const Vec3d& p) const { return origin + ex * p.x + ey * p.y + ez * p.z; }
  Vec3d dir(const Vec3d& v) const { return ex * v.x + ey * v.y + ez * v.z; }
};
Frame random_frame(uint64_t i, const Vec3d& origin) {
  const Vec3d ez = random_unit(i);
  Vec3d ex = cross(ez, std::fabs(ez.x) < 0.9 ? Vec3d{1, 0, 0} : Vec3d{0, 1, 0});
  ex = normalize(ex);
  return {origin, ex, cross(ez, ex), ez};
}

TEST(RayCylinder, ObliqueRayInAnyFrameMatchesHandComputation) {
  // Canonical: from (-3, 0, 0) along (1, 0, 1)/sqrt(2), the wall x = -1 is reached at
  // t = 2 sqrt(2), z = 2 (inside 0..4). Rotated and translated, t must not change.
  for (uint64_t i = 0; i < 200; ++i) {
    const Frame f = random_frame(i, Vec3d{1.5, -2.5, 3.5} * double(i % 7));
    const Vec3d o = f.point({-3, 0, 0}), d = normalize(f.dir({1, 0, 1}));
    const Vec3d p0 = f.point(P0), p1 = f.point(P1);
    const Result r = cast(o, d, p0, p1, 1.0, true, true);
    ASSERT_TRUE(r.hit) << i;
    EXPECT_EQ(r.h.part, 0);
    EXPECT_NEAR(r.h.t, 2.0 * std::sqrt(2.0), 1e-12);
    expect_vec_near(r.h.normal, -f.ex, 1e-12);
    check_hit_geometry(o, d, p0, p1, 1.0, r.h, 1e-12);
    // The cap: from (0.5, 0, 6) straight down hits the top at t = 2 with normal +axis.
    const Result c = cast(f.point({0.5, 0, 6}), -f.ez, p0, p1, 1.0, true, true);
    ASSERT_TRUE(c.hit);
    EXPECT_EQ(c.h.part, 2);
    EXPECT_NEAR(c.h.t, 2.0, 1e-12);
    expect_vec_near(c.h.normal, normalize(p1 - p0), 1e-15);
  }
}

TEST(RayCylinder, OpenIntervalIsRespected) {
  const Vec3d o{-5, 0, 2}, d{1, 0, 0};
  EXPECT_FALSE(cast(o, d, P0, P1, 1.0, true, true, 0.0, 4.0).hit);  // tmax exclusive
  Result r = cast(o, d, P0, P1, 1.0, true, true, 0.0, 4.5);
  ASSERT_TRUE(r.hit);
  EXPECT_EQ(r.h.t, 4.0);
  r = cast(o, d, P0, P1, 1.0, true, true, 4.0, INF);  // tmin exclusive: the far wall
  ASSERT_TRUE(r.hit);
  EXPECT_EQ(r.h.t, 6.0);
  expect_vec_near(r.h.normal, {1, 0, 0}, 0.0);
  EXPECT_FALSE(cast(o, d, P0, P1, 1.0, true, true, 6.0, INF).hit);
  EXPECT_FALSE(cast(o, d, P0, P1, 1.0, true, true, 4.5, 5.5).hit);
  // Caps obey the interval too.
  EXPECT_FALSE(cast({0.5, 0, -3}, {0, 0, 1}, P0, P1, 1.0, true, true, 0.0, 3.0).hit);
  r = cast({0.5, 0, -3}, {0, 0, 1}, P0, P1, 1.0, true, true, 3.0, 100.0);
  ASSERT_TRUE(r.hit);
  EXPECT_EQ(r.h.t, 7.0);
  EXPECT_EQ(r.h.part, 2);
}

TEST(RayCylinder, FarFromTheOriginGivesTheSameT) {
  const Vec3d offset{1e5, -1e5, 1e5};
  int hits = 0;
  for (uint64_t i = 0; i < 3000; ++i) {
    const Frame f = random_frame(i + 7000, Vec3d{0.2, 0.1, -0.3});
    const double len = 0.5 + 3.0 * sample_1d(8, i, 0, 0), r = 0.1 + 0.5 * sample_1d(8, i, 0, 1);
    const Vec3d p0 = f.point({0, 0, 0}), p1 = f.point({0, 0, len});
    const Vec3d target = f.point({0, 0, 0.5 * len}) + random_unit(i + 90000) * ((r + 0.5 * len) * sample_1d(8, i, 0, 2));
    const Vec3d o = target + random_unit(i + 190000) * 15.0, d = normalize(target - o);
    const bool cap0 = i % 2, cap1 = (i / 2) % 2;
    const Result a = cast(o, d, p0, p1, r, cap0, cap1);
    const Result b = cast(o + offset, d, p0 + offset, p1 + offset, r, cap0, cap1);
    ASSERT_EQ(a.hit, b.hit) << i;
    if (!a.hit) continue;
    ++hits;
    EXPECT_NEAR(a.h.t, b.h.t, 1e-7) << i;
    EXPECT_EQ(a.h.part, b.h.part) << i;
    check_hit_geometry(o + offset, d, p0 + offset, p1 + offset, r, b.h, 1e-9);
  }
  EXPECT_GT(hits, 500);
}

TEST(RayCylinder, DegenerateInputGivesNoHitAndNoNaN) {
  const Vec3d o{-5, 0, 2}, d{1, 0, 0};
  EXPECT_FALSE(cast(o, d, P0, P0, 1.0, true, true).hit);   // p0 == p1
  EXPECT_FALSE(cast(o, d, {0, 0, 2}, {0, 0, 2}, 1.0, false, false).hit);
  EXPECT_FALSE(cast(o, d, P0, P1, 0.0, true, true).hit);   // r == 0
  EXPECT_FALSE(cast(o, d, P0, P1, -1.0, true, true).hit);  // r < 0
  EXPECT_FALSE(cast(o, d, P0, P1, NAN_D, true, true).hit);
  EXPECT_FALSE(cast(o, d, P0, P1, INF, true, true).hit);
  EXPECT_FALSE(cast({NAN_D, 0, 2}, d, P0, P1, 1.0, true, true).hit);
  EXPECT_FALSE(cast(o, {NAN_D, 0, 0}, P0, P1, 1.0, true, true).hit);
  EXPECT_FALSE(cast(o, d, {0, NAN_D, 0}, P1, 1.0, true, true).hit);
  EXPECT_FALSE(cast(o, d, P0, {INF, 0, 0}, 1.0, true, true).hit);
  EXPECT_FALSE(cast(o, d, P0, P1, 1.0, true, true, NAN_D, INF).hit);
  // Ray origin on the axis, ray exactly along it, and a zero direction: finite or no hit.
  for (const Vec3d& dir : {Vec3d{0, 0, 1}, Vec3d{0, 0, 0}, Vec3d{1e-300, 0, 1}}) {
    for (bool cap : {false, true}) {
      const Result r = cast({0, 0, 2}, dir, P0, P1, 1.0, cap, cap);
      if (r.hit) {
        EXPECT_TRUE(std::isfinite(r.h.t));
        EXPECT_TRUE(is_finite(r.h.normal));
      }
    }
  }
  // A ray lying in the surface (along a generator line): whatever is reported is finite.
  for (bool cap : {false, true}) {
    const Result r = cast({1, 0, -1}, {0, 0, 1}, P0, P1, 1.0, cap, cap);
    if (r.hit) {
      EXPECT_TRUE(std::isfinite(r.h.t));
      EXPECT_TRUE(is_finite(r.h.normal));
    }
  }
}

TEST(RayCylinder, BoundsAreTight) {
  Bounds3d b = cylinder_bounds(P0, P1, 1.0);
  expect_vec_near(b.lo, {-1, -1, 0}, 0.0);
  expect_vec_near(b.hi, {1, 1, 4}, 0.0);
  for (uint64_t i = 0; i < 200; ++i) {
    const Frame f = random_frame(i + 31337, Vec3d{1e5, 2.0, -3.0});
    const double len = 0.1 + 4.0 * sample_1d(9, i, 0, 0), r = 0.05 + sample_1d(9, i, 0, 1);
    const Vec3d p0 = f.point({0, 0, 0}), p1 = f.point({0, 0, len});
    b = cylinder_bounds(p0, p1, r);
    // Densely sampled rims: all inside, and the extremes reach the box to 1e-6 r.
    Vec3d lo{INF, INF, INF}, hi{-INF, -INF, -INF};
    for (int k = 0; k < 4096; ++k) {
      const double phi = 2.0 * PI * k / 4096.0;
      for (const Vec3d& c : {p0, p1}) {
        const Vec3d p = c + f.ex * (r * std::cos(phi)) + f.ey * (r * std::sin(phi));
        lo = vmin(lo, p);
        hi = vmax(hi, p);
      }
    }
    const double slack = 1e-9 * (1.0 + length(p0));
    for (int k = 0; k < 3; ++k) {
      EXPECT_LE(b.lo[k], lo[k] + slack);
      EXPECT_GE(b.hi[k], hi[k] - slack);
      EXPECT_NEAR(b.lo[k], lo[k], 1e-6 * r + slack);
      EXPECT_NEAR(b.hi[k], hi[k], 1e-6 * r + slack);
    }
  }
  // Degenerate: the box of the end points, never NaN.
  b = cylinder_bounds({1, 2, 3}, {1, 2, 3}, 1.0);
  expect_vec_near(b.lo, {1, 2, 3}, 0.0);
  expect_vec_near(b.hi, {1, 2, 3}, 0.0);
  b = cylinder_bounds(P0, P1, 0.0);
  expect_vec_near(b.lo, P0, 0.0);
  expect_vec_near(b.hi, P1, 0.0);
}

// Random rays against random cylinders, checked against the implicit surface and against a
// brute-force march with step H:
//  * a reported hit lies on the part it names (side: |p_perp| = r with 0 <= s <= L; cap:
//    s = 0 or L with |p_perp| <= r) and has the right normal;
//  * a reported hit must be confirmed by the march finding a point of the cylinder inflated
//    by H (radius r + H, s in [-H, L + H]) at some step t_k <= t_hit + H: every point within
//    H of the hit is in that inflated solid and the steps are H apart, so a correct hit is
//    always confirmed; a hit where the march finds no such point is false;
//  * conversely, where consecutive march points prove a crossing of the side (the sign of
//    |p_perp| - r changes while s stays in [0, L]) or of a capped end (the sign of s, or of
//    s - L, changes while both points are within r of the axis), a hit with
//    t_hit <= t_{k+1} must be reported: nothing is missed, and the hit is the nearest.
TEST(RayCylinder, RandomRaysAgreeWithImplicitSurfaceAndRayMarch) {
  constexpr double H = 1e-3, T_MAX = 30.0;
  int hits = 0, confirmed_crossings = 0, inner_wall_hits = 0;
  for (uint64_t i = 0; i < 3000; ++i) {
    const Vec3d p0 = (random_unit(i + 1000000) * (2.0 * sample_1d(10, i, 0, 0)));
    Vec3d p1 = p0 + random_unit(i + 2000000) * (0.3 + 4.0 * sample_1d(10, i, 0, 1));
    const double r = 0.2 + 0.8 * sample_1d(10, i, 0, 2);
    const bool cap0 = sample_1d(10, i, 0, 3) < 0.5, cap1 = sample_1d(10, i, 0, 4) < 0.5;
    const Vec3d o = random_unit(i + 3000000) * (8.0 * sample_1d(10, i, 0, 5));
    const Vec3d target = (p0 + p1) * 0.5 + random_unit(i + 4000000) * (2.5 * sample_1d(10, i, 0, 6));
    if (length(target - o) < 1e-3) continue;
    const Vec3d d = normalize(target - o);
    const Result res = cast(o, d, p0, p1, r, cap0, cap1, 0.0, T_MAX);

    const Vec3d a = normalize(p1 - p0);
    const double len = length(p1 - p0);
    auto local = [&](double t) {
      const Vec3d rel = o + d * t - p0;
      const double s = dot(rel, a);
      return Local{s, length(rel - a * s)};
    };
    if (res.hit) {
      ++hits;
      ASSERT_TRUE(std::isfinite(res.h.t));
      ASSERT_GT(res.h.t, 0.0);
      ASSERT_LT(res.h.t, T_MAX);
      check_hit_geometry(o, d, p0, p1, r, res.h, 1e-9);
      if (res.h.part == 0 && dot(res.h.normal, d) > 0.0) {
        const Local lo = local(0.0);
        if (!(lo.s >= 0 && lo.s <= len && lo.radial <= r)) ++inner_wall_hits;  // entered by an open end
      }
      bool confirmed = false;
      for (double t = 0.0; t <= res.h.t + H; t += H) {
        const Local l = local(t);
        if (l.radial <= r + H && l.s >= -H && l.s <= len + H) { confirmed = true; break; }
      }
      ASSERT_TRUE(confirmed) << "hit reported at t = " << res.h.t << " but the march finds no point near the cylinder, ray " << i;
    }
    // Proven crossings.
    Local prev = local(0.0);
    for (int k = 1; k * H < T_MAX; ++k) {
      const double t = k * H;
      const Local cur = local(t);
      const bool side = (prev.radial - r) * (cur.radial - r) < 0.0 && prev.s >= 0.0 && prev.s <= len &&
                        cur.s >= 0.0 && cur.s <= len;
      const bool within = prev.radial < r && cur.radial < r;
      const bool bottom = cap0 && within && prev.s * cur.s < 0.0;
      const bool top = cap1 && within && (prev.s - len) * (cur.s - len) < 0.0;
      if (side || bottom || top) {
        ++confirmed_crossings;
        ASSERT_TRUE(res.hit) << "the march proves a crossing before t = " << t << " but no hit, ray " << i;
        ASSERT_LE(res.h.t, t) << "a nearer crossing exists, ray " << i;
        break;
      }
      prev = cur;
    }
  }
  std::printf("random rays: %d hits, %d crossings proven by the march, %d inner-wall hits via open ends\n",
              hits, confirmed_crossings, inner_wall_hits);
  EXPECT_GT(hits, 1000);
  EXPECT_GT(confirmed_crossings, 1000);
  EXPECT_GT(inner_wall_hits, 10);
}

}  // namespace
}  // namespace ocular
