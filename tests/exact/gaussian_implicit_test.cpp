// The exact Gaussian-surface intersector against closed forms (one atom: a sphere of
// radius alpha sqrt(-2 ln I); two equal atoms: the neck circle) and against a brute-force
// dense sampling of the truncated sum along the ray, written here independently.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "common/base/error.h"
#include "cpu_ref/exact/gaussian_implicit.h"

namespace ocular {
namespace {

GaussianSurfacePrim surface(std::vector<GaussianAtom> atoms, double iso, double cutoff = 4.0) {
  GaussianSurfacePrim s;
  s.atoms = std::move(atoms);
  s.isovalue = iso;
  s.cutoff_sigmas = cutoff;
  return s;
}

// Independent truncated sum (world coordinates).
double brute_density(const GaussianSurfacePrim& s, const Vec3d& p) {
  double sum = 0;
  for (const GaussianAtom& a : s.atoms) {
    const double dx = p.x - a.center.x, dy = p.y - a.center.y, dz = p.z - a.center.z;
    const double r2 = dx * dx + dy * dy + dz * dz;
    if (std::sqrt(r2) <= s.cutoff_sigmas * a.alpha_A) sum += std::exp(-r2 / (2 * a.alpha_A * a.alpha_A));
  }
  return sum;
}

Vec3d random_unit(std::mt19937_64& rng) {
  std::normal_distribution<double> n(0, 1);
  for (;;) {
    Vec3d v{n(rng), n(rng), n(rng)};
    const double l = length(v);
    if (l > 1e-3) return v / l;
  }
}

// Nearest root of |o + t d - c| = R in t > 0 by the textbook quadratic (d unit).
bool sphere_root(const Vec3d& o, const Vec3d& d, const Vec3d& c, double R, double* t) {
  const Vec3d oc = o - c;
  const double b = dot(oc, d);
  const double disc = b * b - (dot(oc, oc) - R * R);
  if (disc < 0) return false;
  const double s = std::sqrt(disc);
  *t = -b - s > 0 ? -b - s : -b + s;
  return *t > 0;
}

TEST(GaussianImplicit, SingleAtomIsTheSphereOfClosedFormRadius) {
  const double alpha = 1.3, iso = 0.5;
  const double R = alpha * std::sqrt(-2 * std::log(iso));
  std::mt19937_64 rng(11);
  for (const Vec3d c : {Vec3d{0.3, -0.2, 0.1}, Vec3d{1e5, -0.7e5, 0.3e5}}) {
    const GaussianSurfacePrim s = surface({{c, alpha, Rgb(1, 0, 0), 4}}, iso);
    // Once in the frame of the atom (as the Embree scene does: bounds center) and once
    // in the world frame, 1e5 A away.
    for (const Vec3d frame : {c, Vec3d{0, 0, 0}}) {
      GaussianImplicit gi(s, frame);
      ASSERT_FALSE(gi.empty());
      int hits = 0;
      for (int k = 0; k < 400; ++k) {
        const Vec3d u = random_unit(rng);
        const Vec3d o = c + u * (5.0 + 40.0 * std::uniform_real_distribution<double>(0, 1)(rng));
        // Aim at a random point of the disk of radius 1.2 R around c seen from o.
        Vec3d w = random_unit(rng);
        w = normalize(w - u * dot(w, u));
        const double h = 1.2 * R * std::sqrt(std::uniform_real_distribution<double>(0, 1)(rng));
        const Vec3d d = normalize(c + w * h - o);
        double t_exact = 0;
        const bool expect = sphere_root(o - frame, d, c - frame, R, &t_exact);
        double t = 0;
        const bool got = gi.intersect(o - frame, d, 0.0, HUGE_VAL, &t);
        if (std::fabs(h - R) < 1e-6 * R) continue;  // tangent to within rounding: either is right
        ASSERT_EQ(got, expect) << "ray " << k << " h/R " << h / R;
        if (!got) continue;
        ++hits;
        ASSERT_NEAR(t, t_exact, 1e-9 * t_exact) << "ray " << k;
        const Vec3d p = o - frame + d * t;
        const Vec3d n_exact = normalize(p - (c - frame));
        const Vec3d n = gi.sample(p).outward_normal({0, 0, 0});
        EXPECT_NEAR(n.x, n_exact.x, 1e-9);
        EXPECT_NEAR(n.y, n_exact.y, 1e-9);
        EXPECT_NEAR(n.z, n_exact.z, 1e-9);
        EXPECT_EQ(gi.sample(p).atom_id, 4);
      }
      EXPECT_GT(hits, 200);
    }
  }
}

TEST(GaussianImplicit, RayFromInsideHitsTheFarSide) {
  const double alpha = 0.9, iso = 0.25;
  const double R = alpha * std::sqrt(-2 * std::log(iso));
  GaussianImplicit gi(surface({{{0, 0, 0}, alpha, Rgb(1, 1, 1), 0}}, iso));
  double t = 0;
  ASSERT_TRUE(gi.intersect({0, 0, 0}, normalize(Vec3d{1, 2, -3}), 0.0, HUGE_VAL, &t));
  EXPECT_NEAR(t, R, 1e-12);
  EXPECT_FALSE(gi.intersect({0, 0, 0}, {1, 0, 0}, 0.0, 0.99 * R, &t));  // tmax before the hit
  // An interval that starts inside: its crossing is the exit.
  ASSERT_TRUE(gi.intersect({-10, 0, 0}, {1, 0, 0}, 10 - R + 1e-6, HUGE_VAL, &t));
  EXPECT_NEAR(t, 10 + R, 1e-11);
}

TEST(GaussianImplicit, TwoAtomsHitIsTheFirstRootOfADenseSampling) {
  const GaussianSurfacePrim s = surface({{{0, 0, 0}, 1.0, Rgb(1, 0, 0), 0}, {{2.2, 0.3, 0}, 0.8, Rgb(0, 0, 1), 1}}, 0.3);
  GaussianImplicit gi(s, {1, 0, 0});
  const Vec3d frame{1, 0, 0};
  std::mt19937_64 rng(5);
  int hits = 0, misses = 0;
  for (int k = 0; k < 120; ++k) {
    const Vec3d u = random_unit(rng);
    const Vec3d o = Vec3d{1.1, 0.15, 0} + u * 12.0;
    const Vec3d target = Vec3d{1.1, 0.15, 0} + random_unit(rng) * (3.0 * std::uniform_real_distribution<double>(0, 1)(rng));
    const Vec3d d = normalize(target - o);
    // Dense sampling over the part of the ray within 9 A of the pair's middle.
    const double step = 1e-4;
    const double tb = dot(Vec3d{1.1, 0.15, 0} - o, d);
    const double t_lo = std::max(0.0, tb - 9.0), t_hi = tb + 9.0;
    const bool start_inside = brute_density(s, o + d * t_lo) >= s.isovalue;
    ASSERT_FALSE(start_inside);
    double t_first = -1;
    for (double t = t_lo; t <= t_hi; t += step)
      if (brute_density(s, o + d * t) >= s.isovalue) {
        t_first = t;
        break;
      }
    double t = 0;
    const bool got = gi.intersect(o - frame, d, 0.0, HUGE_VAL, &t);
    ASSERT_EQ(got, t_first >= 0) << "ray " << k;
    if (!got) {
      ++misses;
      continue;
    }
    ++hits;
    // The first sample inside lies within one step after the root.
    ASSERT_LE(t, t_first + 1e-9) << "ray " << k;
    ASSERT_GE(t, t_first - step - 1e-9) << "ray " << k;
    EXPECT_NEAR(brute_density(s, o + d * t), s.isovalue, 1e-10);
  }
  EXPECT_GT(hits, 30);
  EXPECT_GT(misses, 5);
}

TEST(GaussianImplicit, ThinNeckBetweenTwoAtomsIsNotMissed) {
  // Two atoms (alpha 1) at x = +-1.6: in the plane x = 0, D = 2 exp(-(1.6^2 + y^2 + z^2)/2),
  // so with I = 2 exp(-(1.6^2 + r^2)/2) the neck is the circle y^2 + z^2 = r^2, r = 0.01 A.
  const double dx = 1.6, r = 0.01;
  const double iso = 2 * std::exp(-(dx * dx + r * r) / 2);
  const GaussianSurfacePrim s = surface({{{-dx, 0, 0}, 1.0, Rgb(1, 0, 0), 0}, {{dx, 0, 0}, 1.0, Rgb(0, 1, 0), 1}}, iso);
  GaussianImplicit gi(s);
  double t = 0;
  for (const double y : {0.0, 0.005, 0.0099}) {
    ASSERT_TRUE(gi.intersect({0, y, -10}, {0, 0, 1}, 0.0, HUGE_VAL, &t)) << y;
    EXPECT_NEAR(t, 10 - std::sqrt(r * r - y * y), 1e-9) << y;
  }
  EXPECT_FALSE(gi.intersect({0, 0.0101, -10}, {0, 0, 1}, 0.0, HUGE_VAL, &t));
  EXPECT_FALSE(gi.intersect({0, 0.02, -10}, {0, 0, 1}, 0.0, HUGE_VAL, &t));
}

TEST(GaussianImplicit, SmallAtomNextToABigOneIsNotMissed) {
  // A tiny atom (alpha 0.02, isosurface radius ~0.024 A) 1.5 A outside a big one's surface.
  const double iso = 0.5;
  const GaussianSurfacePrim s = surface({{{0, 0, 0}, 2.0, Rgb(1, 1, 1), 0}, {{4.0, 0, 0}, 0.02, Rgb(1, 0, 0), 1}}, iso);
  GaussianImplicit gi(s);
  const double Rs = 0.02 * std::sqrt(-2 * std::log(iso));
  int hits_small = 0;
  for (int k = -9; k <= 9; ++k) {
    const double h = 1.2 * Rs * k / 9.0;  // crosses the small sphere's shadow
    double t = 0;
    const bool got = gi.intersect({4.0, -10, h}, {0, 1, 0}, 0.0, HUGE_VAL, &t);
    // The big atom adds D_big(4, y, h) = exp(-(16 + h^2 + y^2)/8) < 0.14 there: never
    // enough alone, so a hit must be on the small atom, whose level set it only widens.
    if (std::fabs(h) < Rs) {
      ASSERT_TRUE(got) << h;
      const Vec3d p{4.0, -10 + t, h};
      EXPECT_LT(length(p - Vec3d{4, 0, 0}), 2 * Rs);
      EXPECT_NEAR(brute_density(s, p), iso, 1e-10);
      ++hits_small;
    }
    if (got) {
      EXPECT_NEAR(brute_density(s, Vec3d{4.0, -10 + t, h}), iso, 1e-10);
    }
  }
  EXPECT_GE(hits_small, 13);
  // Grazing a lone sphere: tangent distance R (1 - 1e-7) is a hit, R (1 + 1e-7) a miss.
  GaussianImplicit lone(surface({{{0, 0, 0}, 1.0, Rgb(1, 1, 1), 0}}, iso));
  const double R = std::sqrt(-2 * std::log(iso));
  double t = 0;
  ASSERT_TRUE(lone.intersect({-10, R * (1 - 1e-7), 0}, {1, 0, 0}, 0.0, HUGE_VAL, &t));
  EXPECT_NEAR(t, 10 - R * std::sqrt(1 - (1 - 1e-7) * (1 - 1e-7)), 1e-9);
  EXPECT_FALSE(lone.intersect({-10, R * (1 + 1e-7), 0}, {1, 0, 0}, 0.0, HUGE_VAL, &t));
}

TEST(GaussianImplicit, MissesAndEmptySurfaces) {
  double t = 0;
  GaussianImplicit one(surface({{{0, 0, 0}, 1.0, Rgb(1, 1, 1), 0}}, 0.5));
  EXPECT_FALSE(one.intersect({-10, 1.5, 0}, {1, 0, 0}, 0.0, HUGE_VAL, &t));
  EXPECT_FALSE(one.intersect({-10, 0, 0}, {-1, 0, 0}, 0.0, HUGE_VAL, &t));  // pointing away
  EXPECT_FALSE(one.intersect({-100, 50, 0}, {1, 0, 0}, 0.0, HUGE_VAL, &t));  // outside the grid
  // Isovalue above max D: max of one atom is 1, of two atoms at distance 0 is 2.
  GaussianImplicit above(surface({{{0, 0, 0}, 1.0, Rgb(1, 1, 1), 0}}, 1.01));
  EXPECT_TRUE(above.empty());
  EXPECT_FALSE(above.intersect({-10, 0, 0}, {1, 0, 0}, 0.0, HUGE_VAL, &t));
  GaussianImplicit above2(surface({{{0, 0, 0}, 1.0, Rgb(1, 1, 1), 0}, {{0, 0, 0.01}, 1.0, Rgb(1, 1, 1), 1}}, 2.0));
  EXPECT_FALSE(above2.intersect({-10, 0, 0.005}, {1, 0, 0}, 0.0, HUGE_VAL, &t));
  EXPECT_TRUE(GaussianImplicit(surface({{{0, 0, 0}, 1.0, Rgb(1, 1, 1), 0}}, 0.0)).empty());
  EXPECT_TRUE(GaussianImplicit(surface({}, 0.5)).empty());
  EXPECT_THROW(GaussianImplicit(surface({{{0, 0, 0}, 0.0, Rgb(1, 1, 1), 0}}, 0.5)), InputError);
  EXPECT_THROW(GaussianImplicit(surface({{{0, NAN, 0}, 1.0, Rgb(1, 1, 1), 0}}, 0.5)), InputError);
  EXPECT_THROW(GaussianImplicit(surface({{{0, 0, 0}, 1.0, Rgb(1, 1, 1), 0}}, 0.5, 0.0)), InputError);
}

TEST(GaussianImplicit, SampleIsDensityWeightedColorAndDominantAtom) {
  const GaussianSurfacePrim s =
      surface({{{0, 0, 0}, 1.0, Rgb(1, 0, 0), 3}, {{1.5, 0, 0}, 0.7, Rgb(0, 0.5, 1), 9}}, 0.5);
  GaussianImplicit gi(s);
  const Vec3d p{0.9, 0.4, -0.2};
  const double w0 = std::exp(-length2(p) / 2), w1 = std::exp(-length2(p - Vec3d{1.5, 0, 0}) / (2 * 0.49));
  const GaussianSample smp = gi.sample(p);
  EXPECT_NEAR(smp.density, w0 + w1, 1e-15);
  EXPECT_NEAR(smp.color.r, w0 / (w0 + w1), 1e-6);
  EXPECT_NEAR(smp.color.g, 0.5 * w1 / (w0 + w1), 1e-6);
  EXPECT_NEAR(smp.color.b, w1 / (w0 + w1), 1e-6);
  EXPECT_EQ(smp.atom_id, w1 > w0 ? 9 : 3);
  // Gradient against central differences of the independent sum.
  const double h = 1e-6;
  for (int ax = 0; ax < 3; ++ax) {
    Vec3d e{0, 0, 0};
    (ax == 0 ? e.x : ax == 1 ? e.y : e.z) = h;
    const double fd = (brute_density(s, p + e) - brute_density(s, p - e)) / (2 * h);
    EXPECT_NEAR(smp.gradient[ax], fd, 1e-8);
  }
  EXPECT_EQ(gi.sample({20, 0, 0}).atom_id, -1);
  EXPECT_EQ(gi.sample({20, 0, 0}).density, 0.0);
}

}  // namespace
}  // namespace ocular
