// The SES stress corpus (issue 12): random dense clusters over many seeds and probes,
// protonated proteins over a probe sweep, and the configurations that were once refused as
// "singular". Every case must give a finite area and volume, per-atom areas summing to the
// total, and a closed surface (the integral of the normal vanishes: a hole or a patch
// counted twice cannot hide); a subset is checked against the independent grid integration
// of the volume (tests/exact/brute_ses.h). Also the clipped-patch integrator against a
// brute-force quadrature of the same region.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "common/base/error.h"
#include "common/chem/structure_io.h"
#include "cpu_ref/exact/cap_region.h"
#include "cpu_ref/exact/ses_area.h"
#include "cpu_ref/exact/ses_concave_clip.h"
#include "tests/exact/brute_ses.h"
#include "tests/exact/ses_stress_support.h"
#include "tests/support/ses_clusters.h"
#include "tests/support/test_paths.h"

using namespace ocular;
using ocular::test::BruteSes;
using ocular::test::expect_sound;
using ocular::test::phantom_saddle_cluster;

namespace {

constexpr double kPi = 3.14159265358979323846;

}  // namespace

TEST(ExposedRegion, TwoCapsLargerThanHemispheresAlwaysMeet) {
  // Axes 170 degrees apart, angular radii 107.5 and 101.5 degrees (together 209 > 170): the
  // caps overlap. Each circle is partly inside the other cap; a third small cap elsewhere.
  // Checked against sampling of the sphere and of each circle.
  const double ang = 170 * kPi / 180;
  std::vector<SphereCap> caps{{{0, 0, 1}, -0.3}, {{std::sin(ang), 0, std::cos(ang)}, -0.2}, {{0, 1, 0}, 0.9}};
  CapRegion reg = exposed_region(caps);
  uint64_t st = 11;
  auto rnd = [&]() {
    st = st * 6364136223846793005ULL + 1442695040888963407ULL;
    return double(st >> 11) / double(1ULL << 53);
  };
  const int N = 1000000;
  int exposed = 0;
  for (int t = 0; t < N; ++t) {
    double z = 2 * rnd() - 1, ph = 2 * kPi * rnd(), s = std::sqrt(1 - z * z);
    Vec3d u{s * std::cos(ph), s * std::sin(ph), z};
    bool cov = false;
    for (const SphereCap& cp : caps) cov = cov || dot(u, cp.n) > cp.a;
    exposed += !cov;
  }
  const double mc = 4 * kPi * exposed / N, sigma = 4 * kPi * std::sqrt(double(exposed) * (N - exposed) / N) / N;
  EXPECT_NEAR(reg.area, mc, 5 * sigma + 1e-9);
  for (size_t k = 0; k < caps.size(); ++k) {
    const Vec3d e1 = cap_frame_e1(caps[k].n), e2 = cross(caps[k].n, e1);
    const double sn = std::sqrt(1 - caps[k].a * caps[k].a);
    double listed = 0, sampled = 0;
    for (const auto& a : reg.arcs[k]) listed += a.second - a.first;
    const int M = 20000;
    for (int t = 0; t < M; ++t) {
      const double th = 2 * kPi * (t + 0.5) / M;
      const Vec3d x = caps[k].n * caps[k].a + (e1 * std::cos(th) + e2 * std::sin(th)) * sn;
      bool cov = false;
      for (size_t l = 0; l < caps.size(); ++l) cov = cov || (l != k && dot(x, caps[l].n) > caps[l].a);
      sampled += cov ? 0 : 2 * kPi / M;
    }
    EXPECT_NEAR(listed, sampled, 1e-3) << "exposed arcs of circle " << k;
  }
}

TEST(SesStress, BuriedSmallAtomGivesNoPhantomSaddle) {
  std::vector<Vec3d> c;
  std::vector<double> r;
  phantom_saddle_cluster(c, r);
  SesPatches P = ses_contour_buildup(c, r, 1.934);
  EXPECT_EQ(P.buried[8], 1) << "atom 8: its SAS sphere lies inside the others'";
  for (const SesSaddle& s : P.saddles) EXPECT_FALSE(s.i == 8 || s.j == 8) << s.i << "-" << s.j;
  for (double p : {1.934, 2.2, 3.0}) {
    SesArea s = ses_area(c, r, p);
    expect_sound(s, "cluster p=" + std::to_string(p));
    BruteSes b(c, r, p);
    EXPECT_NEAR(s.volume_A3, b.volume(70), 3e-3 * s.volume_A3) << p;
  }
}

TEST(SesStress, RandomClusters) {
  EXPECT_EQ(ocular::test::run_random_clusters(500, 400), 3000u) << "every case sound, none refused";
}

TEST(SesStress, ProtonatedCrambinProbeSweep) {
  // Crambin with its hydrogens (PyMOL h_add; scenes/structures/PROVENANCE.md), probes 0.5 to
  // 3.0 A in 0.1 A steps: none refused, all sound; volume grows with the probe (a theorem).
  Structure st = load_structure(test::scenes_dir() + "/structures/1crn_h.pdb");
  std::vector<double> r(st.vdw_radius_A.begin(), st.vdw_radius_A.end());
  size_t hydrogens = 0;
  for (auto e : st.element) hydrogens += e == 1;
  EXPECT_GT(hydrogens, 300u);
  double prev = 0;
  for (int k = 5; k <= 30; ++k) {
    const double p = 0.1 * k;
    SesArea s = ses_area(st.position, r, p);
    expect_sound(s, "1crn_h p=" + std::to_string(p));
    EXPECT_GT(s.volume_A3, prev) << p;
    prev = s.volume_A3;
  }
}

TEST(ConcaveClip, IntegratorMatchesABruteForceQuadrature) {
  // A regular patch with an artificial probe path added: a ring through the patch's sphere
  // (a rolling probe that is not in the molecule). The integrated kept area and moment
  // against a midpoint quadrature of the same region (4000 x 4000 on the probe sphere).
  const double L = 3.0, rr = 1.5, p = 1.4;
  const double cc = L / std::sqrt(3.0);
  std::vector<Vec3d> c{{cc, 0, 0}, {-0.5 * cc, 0.5 * L, 0}, {-0.5 * cc, -0.5 * L, 0}};
  std::vector<double> r{rr, rr, rr};
  SesPatches P = ses_contour_buildup(c, r, p);
  ASSERT_EQ(P.concave.size(), 2u);
  SesConcave& q = P.concave[0];
  // A ring beside the polygon, its axis along z: its tube clips part of the polygon.
  Vec3d mid{0, 0, 0};
  for (uint32_t a : q.atoms) mid += normalize(c[a] - q.center);
  mid = normalize(mid);
  SesSaddle fake;
  fake.ring_center = q.center + mid * 1.4 + Vec3d{2.1, 0.3, 0};
  fake.axis = {0, 0, 1};
  fake.e1 = cap_frame_e1(fake.axis);
  fake.e2 = cross(fake.axis, fake.e1);
  fake.ring_radius = 0.9;
  fake.arcs = {{0.3, 4.0}};
  P.saddles.push_back(fake);
  q.clip_arcs = {{uint32_t(P.saddles.size() - 1), 0}};
  std::vector<double> R{rr + p, rr + p, rr + p};
  const ConcaveClipView v{c, R, P};
  const ConcaveIntegral I = clipped_concave_integral(v, q);
  const ConcaveClipFeatures F(v, q);
  std::vector<Vec3d> d;
  for (uint32_t a : q.atoms) d.push_back(normalize(c[a] - q.center));
  double area = 0, unclipped = 0;
  Vec3d mom{0, 0, 0};
  const int N = 4000;
  for (int i = 0; i < N; ++i)
    for (int j = 0; j < N; ++j) {
      const double z = -1 + 2 * (i + 0.5) / N, ph = 2 * kPi * (j + 0.5) / N, s = std::sqrt(1 - z * z);
      const Vec3d u{s * std::cos(ph), s * std::sin(ph), z};
      bool in = true;
      for (size_t k = 0; k < d.size(); ++k) in = in && dot(u, cross(d[k], d[(k + 1) % d.size()])) >= 0;
      if (!in) continue;
      const double dA = 4 * kPi / (double(N) * N);
      unclipped += dA;
      if (F.clips(u * p)) continue;
      area += dA;
      mom += u * dA;
    }
  std::printf("clipped patch: integrated %.8f, quadrature %.8f, unclipped %.8f, %zu evaluations\n", I.unit_area, area,
              unclipped, I.evaluations);
  EXPECT_LT(area, 0.9 * unclipped) << "the artificial path must clip a real part";
  EXPECT_GT(area, 0.1 * unclipped);
  EXPECT_NEAR(I.unit_area, area, 1e-4 * unclipped);  // the quadrature converges as 1 / N (6000: 2e-5)
  EXPECT_LE(length(I.unit_moment - mom), 1e-4 * unclipped);
}
