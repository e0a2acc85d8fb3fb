// Statistical tests of the reference AO estimator against exact answers.
// Each estimate uses N = 2^16 cosine-weighted visibility samples; a test passes when the
// estimate lies within 4 standard errors of the closed form (two-sided alpha ~ 6e-5 per
// test for a normal estimate). Negative controls check that the same tolerance rejects a
// plausible wrong answer, so the tests can fail.
#include <gtest/gtest.h>

#include <cmath>

#include "cpu_ref/render/ao_estimator.h"
#include "cpu_ref/render/embree_scene.h"

namespace ocular {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr uint32_t kSamples = 1u << 16;

SpherePrim sphere(const Vec3d& c, double r) { return SpherePrim{c, r, Rgb(1, 1, 1), 0}; }

// A very flat capped cylinder whose top cap is the plane z = top: "a plane" made of the
// project's own primitives, so the test also covers leaving a flat cap without acne.
CylinderPrim slab(double top) {
  return CylinderPrim{Vec3d{0, 0, top - 1.0}, Vec3d{0, 0, top}, 1000.0, Rgb(1, 1, 1), 1, true, true};
}

TEST(AoClosedForm, UnoccludedConvexObjectIsExactlyOne) {
  EmbreeDevice dev;
  SceneGeometry g;
  g.spheres.push_back(sphere({1.0, -2.0, 3.0}, 1.7));
  EmbreeScene scene(dev, g);
  // Points all over the sphere, normals outward: nothing can occlude, AO is exactly 1
  // (every sample, not on average), with zero standard error.
  for (int k = 0; k < 200; ++k) {
    double z = -1 + 2 * (k + 0.5) / 200, phi = k * 2.399963229728653;
    double s = std::sqrt(1 - z * z);
    Vec3d n{s * std::cos(phi), s * std::sin(phi), z};
    AoEstimate e = estimate_ao(scene, Vec3d{1.0, -2.0, 3.0} + n * 1.7, n, 256, HUGE_VAL, 7, uint64_t(k));
    ASSERT_EQ(e.mean, 1.0) << "k=" << k;
    ASSERT_EQ(e.std_error, 0.0);
  }
}

// Point p on a plane with normal +z, a sphere of radius R whose center is at distance D
// from p, at angle theta from the normal, entirely above the horizon. The cosine-
// weighted occluded fraction is the point-to-sphere form factor cos(theta) (R/D)^2.
struct PlaneSphereCase { double R, D, theta_deg; };

class AoPlaneSphere : public ::testing::TestWithParam<PlaneSphereCase> {};

TEST_P(AoPlaneSphere, MatchesFormFactor) {
  const PlaneSphereCase c = GetParam();
  const double th = c.theta_deg * kPi / 180;
  ASSERT_LT(th + std::asin(c.R / c.D), kPi / 2) << "case must be above the horizon";
  EmbreeDevice dev;
  SceneGeometry g;
  g.spheres.push_back(sphere({c.D * std::sin(th), 0.0, c.D * std::cos(th)}, c.R));
  g.cylinders.push_back(slab(0.0));
  EmbreeScene scene(dev, g);
  AoEstimate e = estimate_ao(scene, {0, 0, 0}, {0, 0, 1}, kSamples, HUGE_VAL, 42, 3);
  const double exact = 1.0 - std::cos(th) * (c.R / c.D) * (c.R / c.D);
  ASSERT_GT(e.std_error, 0);
  EXPECT_LT(std::fabs(e.mean - exact), 4 * e.std_error)
      << "mean " << e.mean << " exact " << exact << " stderr " << e.std_error;
  // Negative control: an estimator weighting directions uniformly (not by cosine) would
  // give the unoccluded solid-angle fraction 1 - (1 - cos(alpha)) = cos(alpha), with
  // sin(alpha) = R/D; it must lie far outside 4 sigma.
  const double solid_angle_fraction = std::sqrt(1.0 - (c.R / c.D) * (c.R / c.D));
  // (Only where the two answers are far enough apart for N samples to tell.)
  if (std::fabs(exact - solid_angle_fraction) > 8 * e.std_error)
    EXPECT_GT(std::fabs(e.mean - solid_angle_fraction), 4 * e.std_error);
  else
    EXPECT_GT(c.D / c.R, 5.0) << "only the small, distant sphere case may be non-discriminating";
}

INSTANTIATE_TEST_SUITE_P(Cases, AoPlaneSphere,
                         ::testing::Values(PlaneSphereCase{1.0, 2.0, 0.0}, PlaneSphereCase{1.5, 4.0, 30.0},
                                           PlaneSphereCase{2.0, 3.0, 20.0}, PlaneSphereCase{0.5, 6.0, 60.0}));

TEST(AoClosedForm, SphereBeyondMaxDistanceDoesNotOcclude) {
  EmbreeDevice dev;
  SceneGeometry g;
  g.spheres.push_back(sphere({0, 0, 5}, 1.0));  // nearest point 4 A away
  g.cylinders.push_back(slab(0.0));
  EmbreeScene scene(dev, g);
  AoEstimate near = estimate_ao(scene, {0, 0, 0}, {0, 0, 1}, 4096, 3.9, 1, 0);
  EXPECT_EQ(near.mean, 1.0);
  AoEstimate far = estimate_ao(scene, {0, 0, 0}, {0, 0, 1}, 4096, 6.5, 1, 0);
  EXPECT_LT(far.mean, 1.0);
}

// A point on the inner wall of a spherical cavity of radius R, normal towards the
// center. A direction at angle theta from the normal leaves through a chord of length
// 2R cos(theta); with occlusion range d it is occluded iff 2R cos(theta) < d. For a
// cosine-weighted direction cos^2(theta) is uniform on [0, 1], so the occluded fraction
// is (d / 2R)^2 for d <= 2R, and 1 for an unbounded range.
class AoCavity : public ::testing::TestWithParam<double> {};

TEST_P(AoCavity, ChordLengthLaw) {
  const double R = 8.0, d = GetParam();
  EmbreeDevice dev;
  SceneGeometry g;
  g.spheres.push_back(sphere({3, -1, 2}, R));
  EmbreeScene scene(dev, g);
  const Vec3d n = normalize(Vec3d{1, 2, -2});
  const Vec3d p = Vec3d{3, -1, 2} - n * R;
  AoEstimate e = estimate_ao(scene, p, n, kSamples, d, 9, 1);
  const double exact = 1.0 - (d / (2 * R)) * (d / (2 * R));
  ASSERT_GT(e.std_error, 0);
  EXPECT_LT(std::fabs(e.mean - exact), 4 * e.std_error)
      << "d=" << d << " mean " << e.mean << " exact " << exact << " stderr " << e.std_error;
  // Negative control: a uniform-hemisphere estimator would give 1 - d/(2R).
  EXPECT_GT(std::fabs(e.mean - (1.0 - d / (2 * R))), 4 * e.std_error);
}

INSTANTIATE_TEST_SUITE_P(Ranges, AoCavity, ::testing::Values(2.0, 6.0, 10.0, 14.0));

TEST(AoClosedForm, CavityUnboundedIsFullyOccluded) {
  EmbreeDevice dev;
  SceneGeometry g;
  g.spheres.push_back(sphere({0, 0, 0}, 5.0));
  EmbreeScene scene(dev, g);
  AoEstimate wall = estimate_ao(scene, {0, 0, -5}, {0, 0, 1}, 4096, HUGE_VAL, 3, 0);
  EXPECT_EQ(wall.mean, 0.0);
  // From the center every direction meets the wall at distance exactly R.
  AoEstimate inside = estimate_ao(scene, {0, 0, 0}, {0, 1, 0}, 4096, 4.99, 3, 0);
  EXPECT_EQ(inside.mean, 1.0);
  AoEstimate beyond = estimate_ao(scene, {0, 0, 0}, {0, 1, 0}, 4096, 5.01, 3, 0);
  EXPECT_EQ(beyond.mean, 0.0);
}

TEST(AoClosedForm, FarFromOriginSameAnswer) {
  // The same plane + sphere configuration 1e5 A from the origin: camera-relative
  // numerics keep the estimate within the statistical tolerance.
  const Vec3d off{1e5, -2e5, 1e5};
  EmbreeDevice dev;
  SceneGeometry g;
  g.spheres.push_back(sphere(off + Vec3d{0, 0, 2}, 1.0));
  CylinderPrim s = slab(0.0);
  s.p0 += off;
  s.p1 += off;
  g.cylinders.push_back(s);
  EmbreeScene scene(dev, g);
  AoEstimate e = estimate_ao(scene, off, {0, 0, 1}, kSamples, HUGE_VAL, 5, 0);
  EXPECT_LT(std::fabs(e.mean - 0.75), 4 * e.std_error) << e.mean;
}

}  // namespace
}  // namespace ocular
