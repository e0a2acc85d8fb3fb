// The reference backend's Solvent Excluded Surface (cpu_ref/render/ses_patch_geometry.h) against
// closed forms: one atom is its sphere; the neck of two atoms is the torus's inner circle;
// the concave patch of three symmetric atoms lies where the probe touching all three
// stands; every hit of crambin's SES (ring and spindle tori, any probe radius, 1e4..1e6 A
// from the origin) is a point whose outward probe is accessible and touches an SAS sphere
// (the SES definition); the SES encloses the van der Waals spheres and lies inside the
// SAS spheres.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "common/render/camera.h"
#include "common/chem/structure_io.h"
#include "cpu_ref/render/embree_scene.h"
#include "tests/support/test_paths.h"

namespace ocular {
namespace {

SceneGeometry ses_of(const std::vector<Vec3d>& c, const std::vector<double>& r, double probe) {
  SceneGeometry g;
  SesSurfacePrim s;
  s.probe_A = probe;
  for (size_t i = 0; i < c.size(); ++i) s.atoms.push_back({c[i], r[i], Rgb(0.5f, 0.5f, 0.5f), int32_t(i)});
  g.ses_surfaces.push_back(std::move(s));
  return g;
}

Ray ray_at(const Vec3d& from, const Vec3d& to) { return Ray{from, normalize(to - from)}; }

TEST(ReferenceSes, OneAtomIsItsSphere) {
  EmbreeDevice dev;
  for (double probe : {0.0, 1.4, 10.0}) {
    EmbreeScene sc(dev, ses_of({{1, 2, 3}}, {1.7}, probe));
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> u(-1.6, 1.6);
    for (int k = 0; k < 200; ++k) {
      Vec3d aim{1 + u(rng), 2 + u(rng), 3 + 0.3 * u(rng)};
      Ray ray = ray_at({1, 2, 30}, aim);
      SurfaceHit h;
      const Vec3d f = ray.origin - Vec3d{1, 2, 3};
      const double b = dot(f, ray.dir), disc = b * b - (length2(f) - 1.7 * 1.7);
      ASSERT_EQ(sc.intersect(ray, 0, HUGE_VAL, &h), disc > 0) << probe;
      if (disc > 0) {
        EXPECT_NEAR(h.t, -b - std::sqrt(disc), 1e-9) << probe;
      }
    }
  }
}

TEST(ReferenceSes, NeckOfTwoAtomsIsTheInnerCircleOfTheTorus) {
  EmbreeDevice dev;
  // Atoms 2 r apart on x, probe p: ring radius rho = sqrt(R^2 - (d/2)^2), neck radius
  // rho - p (a spindle torus when rho < p: then the two concave arcs meet on the axis
  // and the neck is closed only while rho - p > 0; below, no neck).
  for (double d : {3.0, 3.8}) {
    for (double p : {0.5, 1.4, 3.0}) {
      const double r = 1.8, R = r + p, rho = std::sqrt(R * R - d * d / 4);
      EmbreeScene sc(dev, ses_of({{-d / 2, 0, 0}, {d / 2, 0, 0}}, {r, r}, p));
      SurfaceHit h;
      ASSERT_TRUE(sc.intersect(ray_at({0, 0, 40}, {0, 0, 0}), 0, HUGE_VAL, &h)) << d << " " << p;
      if (rho > p) {
        EXPECT_NEAR(h.t, 40 - (rho - p), 1e-9) << d << " " << p;
      } else {
        // Spindle: the surface at the middle is the two atoms' spheres (no gap); the
        // ray meets the sphere of an atom (|x| = d/2 from its center) where z = sqrt(r^2 - d^2/4).
        EXPECT_NEAR(h.t, 40 - std::sqrt(r * r - d * d / 4), 1e-9) << d << " " << p;
      }
      EXPECT_NEAR(std::fabs(h.normal.z), 1.0, 1e-9);
    }
  }
}

TEST(ReferenceSes, ConcavePatchOfThreeSymmetricAtoms) {
  EmbreeDevice dev;
  const double side = 3.6, r = 1.7, p = 1.4, R = r + p;
  const double cr = side / std::sqrt(3.0), h = std::sqrt(R * R - cr * cr);
  std::vector<Vec3d> c;
  for (int k = 0; k < 3; ++k) c.push_back({cr * std::cos(2.0944 * k), cr * std::sin(2.0944 * k), 0});
  EmbreeScene sc(dev, ses_of(c, {r, r, r}, p));
  SurfaceHit hit;
  ASSERT_TRUE(sc.intersect(ray_at({0, 0, 50}, {0, 0, 0}), 0, HUGE_VAL, &hit));
  EXPECT_NEAR(hit.t, 50 - (h - p), 1e-9);
  EXPECT_NEAR(hit.normal.z, 1.0, 1e-12);
  ASSERT_TRUE(sc.intersect(ray_at({0, 0, -50}, {0, 0, 0}), 0, HUGE_VAL, &hit));  // the mirror probe
  EXPECT_NEAR(hit.t, 50 - (h - p), 1e-9);
}

// Random rays at the atoms; for every SES hit: finite, inside the SAS spheres' hull of the
// ray and outside the van der Waals spheres' (ordering), and touched by an accessible probe.
struct HitCheck {
  int hits = 0, bad = 0, out_of_order = 0;
  double worst = 0;
};
HitCheck check_hits(const std::vector<Vec3d>& c, const std::vector<double>& r, double p, int rays, uint32_t seed) {
  EmbreeDevice dev;
  EmbreeScene ses(dev, ses_of(c, r, p));
  SceneGeometry vdw, sas;
  Vec3d mean{0, 0, 0};
  for (size_t i = 0; i < c.size(); ++i) {
    vdw.spheres.push_back({c[i], r[i], Rgb(), int32_t(i)});
    sas.spheres.push_back({c[i], r[i] + p, Rgb(), int32_t(i)});
    mean += c[i] / double(c.size());
  }
  double spread = 0;
  for (const Vec3d& x : c) spread = std::max(spread, length(x - mean));
  EmbreeScene sv(dev, vdw), sa(dev, sas);
  std::mt19937 rng(seed);
  std::normal_distribution<double> g;
  HitCheck out;
  for (int k = 0; k < rays; ++k) {
    Vec3d dir = normalize(Vec3d{g(rng), g(rng), g(rng)});
    Vec3d aim = mean + Vec3d{g(rng), g(rng), g(rng)} * (0.5 * spread + 1.0);
    Ray ray{aim - dir * (4 * spread + 40 + 4 * p), dir};
    SurfaceHit h, hv, ha;
    const bool any = ses.intersect(ray, 0, HUGE_VAL, &h);
    const bool any_v = sv.intersect(ray, 0, HUGE_VAL, &hv);
    const bool any_a = sa.intersect(ray, 0, HUGE_VAL, &ha);
    if (any && !(std::isfinite(h.t) && is_finite(h.normal))) { ++out.bad; continue; }
    if (any_v && !(any && h.t <= hv.t + 1e-7)) ++out.out_of_order;
    if (any && !(any_a && h.t >= ha.t - 1e-7)) ++out.out_of_order;
    if (!any) continue;
    ++out.hits;
    // The normal faces the viewer, which for a first hit from outside is outward.
    const Vec3d y = h.position + h.normal * p;
    double m = HUGE_VAL;
    for (size_t i = 0; i < c.size(); ++i) m = std::min(m, length(y - c[i]) - (r[i] + p));
    out.worst = std::max(out.worst, std::fabs(m));
    if (std::fabs(m) > 1e-7) ++out.bad;
  }
  return out;
}

// Degenerate arrangements: coincident atoms, SAS spheres nearly tangent (a vanishing
// saddle), a collinear chain, four cocircular atoms (one probe touching all four), and an
// atom buried inside another.
TEST(ReferenceSes, DegenerateArrangements) {
  struct Case {
    const char* name;
    std::vector<Vec3d> c;
    std::vector<double> r;
    double p;
  };
  const double t = 2 * (1.7 + 1.4) - 1e-9;  // SAS spheres 1e-9 A from tangent
  const double sq = 1.6;                    // square of side 2*sq: cocircular
  std::vector<Case> cases = {
      {"coincident", {{0, 0, 0}, {0, 0, 0}, {2.5, 0, 0}}, {1.7, 1.7, 1.5}, 1.4},
      {"nearly tangent", {{0, 0, 0}, {t, 0, 0}}, {1.7, 1.7}, 1.4},
      {"collinear", {{0, 0, 0}, {2.8, 0, 0}, {5.6, 0, 0}, {8.4, 0, 0}}, {1.7, 1.7, 1.7, 1.7}, 1.4},
      {"cocircular", {{sq, sq, 0}, {-sq, sq, 0}, {-sq, -sq, 0}, {sq, -sq, 0}}, {1.7, 1.7, 1.7, 1.7}, 1.4},
      {"buried", {{0, 0, 0}, {0.3, 0, 0}, {3, 0, 0}}, {2.0, 1.0, 1.7}, 1.4},
  };
  for (const Case& cs : cases) {
    const HitCheck h = check_hits(cs.c, cs.r, cs.p, 2000, 5);
    EXPECT_GT(h.hits, 100) << cs.name;
    EXPECT_EQ(h.bad, 0) << cs.name << ": worst " << h.worst;
    EXPECT_EQ(h.out_of_order, 0) << cs.name;
  }
}

struct CrambinCase {
  double probe;
  Vec3d offset;
};

class ReferenceSesCrambin : public ::testing::TestWithParam<CrambinCase> {};

// A hit x with outward normal n is on the SES iff the probe at x + p n is accessible
// (outside every SAS sphere) and touches the surface there; for every hit, the distance
// from x + p n to the nearest SAS sphere must be 0 (to rounding).
TEST_P(ReferenceSesCrambin, EveryHitIsTouchedByAnAccessibleProbe) {
  const CrambinCase cs = GetParam();
  Structure s = load_structure(test::scenes_dir() + "/structures/1crn.pdb");
  std::vector<Vec3d> c;
  std::vector<double> r;
  for (size_t i = 0; i < s.atom_count(); ++i) {
    c.push_back(s.position[i] + cs.offset);
    r.push_back(s.vdw_radius_A[i]);
  }
  const HitCheck h = check_hits(c, r, cs.probe, 3000, 7);
  EXPECT_GT(h.hits, 1000);
  EXPECT_EQ(h.bad, 0) << "worst |distance of the probe to the SAS| " << h.worst;
  EXPECT_EQ(h.out_of_order, 0);
}

INSTANTIATE_TEST_SUITE_P(ProbesAndOffsets, ReferenceSesCrambin,
                         ::testing::Values(CrambinCase{1.4, {0, 0, 0}}, CrambinCase{0.01, {0, 0, 0}},
                                           CrambinCase{3.0, {0, 0, 0}}, CrambinCase{10.0, {0, 0, 0}},
                                           CrambinCase{1.4, {1e4, -2e4, 3e4}}, CrambinCase{1.4, {1e6, 1e6, -1e6}}));

}  // namespace
}  // namespace ocular
