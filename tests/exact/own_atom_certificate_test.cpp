// concave_unclipped_by_own_atoms (cpu_ref/exact/ses_concave_clip.h), which spares most
// concave patches the clip detection, against brute force: in random 14-atom clusters and
// random three-atom systems, for every patch it certifies, no exposed SAS point of the whole
// system (each SAS sphere sampled at 6000 points, those inside no other SAS ball kept) comes
// nearer than p to the polygon (a grid of it, outside the other fixed probes' caps), beyond
// the samplings' error; and in three-atom systems whose other fixed probe q' is withheld
// (as if buried), every patch that q' comes within p of is refused. The certificate must
// also pass most patches (else it saves nothing).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "common/base/math.h"
#include "cpu_ref/exact/ses_concave_clip.h"
#include "cpu_ref/exact/ses_contour_buildup.h"
#include "tests/exact/ses_stress_support.h"

namespace ocular {
namespace {

struct Tally {
  size_t patches = 0, certified = 0, clipped_brute = 0;
};

// Every concave patch of the system: the certificate against the brute-force distance.
// `without_vertices`: the other fixed probes not given to the certificate (as if buried) nor
// excluded from the polygon: then the other meeting point q' of a three-atom system, when
// it comes within p of the polygon, is an SAS point that clips it, which the certificate
// must see.
void check_system(const std::vector<Vec3d>& c, const std::vector<double>& r, double p, const std::string& what,
                  Tally* t, bool without_vertices = false) {
  const SesPatches P = ses_contour_buildup(c, r, p);
  std::vector<double> R(r.size());
  for (size_t i = 0; i < r.size(); ++i) R[i] = r[i] + p;
  const ConcaveClipView v{c, R, P};
  constexpr int kSphere = 6000;
  std::vector<Vec3d> fib;
  const double golden = kPi * (3 - std::sqrt(5.0));
  for (int i = 0; i < kSphere; ++i) {
    const double z = 1 - (2 * i + 1) / double(kSphere), s = std::sqrt(1 - z * z);
    fib.push_back({s * std::cos(golden * i), s * std::sin(golden * i), z});
  }
  // Exposed SAS samples, and the sampling error: half the spacing of the largest sphere, x 1.3.
  std::vector<Vec3d> sas;
  double rmax = 0;
  for (size_t a = 0; a < c.size(); ++a) {
    rmax = std::max(rmax, R[a]);
    for (const Vec3d& f : fib) {
      const Vec3d y = c[a] + f * R[a];
      bool inside = false;
      for (size_t b = 0; b < c.size() && !inside; ++b) inside = b != a && length2(y - c[b]) < R[b] * R[b];
      if (!inside) sas.push_back(y);
    }
  }
  const double tol = 1.3 * 0.5 * rmax * std::sqrt(4 * kPi / kSphere);
  for (const SesConcave& k : P.concave) {
    ++t->patches;
    SesConcave given = k;
    if (without_vertices) given.overlaps.clear();
    const bool cert = concave_unclipped_by_own_atoms(v, given);
    t->certified += cert;
    std::vector<Vec3d> d;
    for (uint32_t a : k.atoms) d.push_back(normalize(c[a] - k.center));
    double best = HUGE_VAL;
    const int N = 12;
    for (size_t fan = 1; fan + 1 < d.size(); ++fan)
      for (int a = 0; a <= N; ++a)
        for (int b = 0; a + b <= N; ++b) {
          const Vec3d u = normalize(d[0] * double(a) + d[fan] * double(b) + d[fan + 1] * double(N - a - b));
          bool in_cap = false;
          for (uint32_t o : given.overlaps) in_cap = in_cap || length(k.center + u * p - P.concave[o].center) < p;
          if (in_cap) continue;
          const Vec3d x = k.center + u * p;
          for (const Vec3d& y : sas)
            if (length2(y - k.center) < 4 * p * p) best = std::min(best, length2(x - y));
        }
    best = std::sqrt(best);
    const bool clipped = best < p - tol;
    t->clipped_brute += clipped;
    if (cert) {
      EXPECT_FALSE(clipped) << what << ": certified, but an SAS point lies " << best << " A from the polygon";
    }
  }
}

TEST(OwnAtomCertificate, CertifiedPatchesAreUnclippedByBruteForce) {
  Tally t;
  std::vector<Vec3d> c;
  std::vector<double> r;
  for (int seed = 0; seed < 12; ++seed) {
    test::random_cluster(seed, c, r);
    for (double p : {1.4, 3.0}) check_system(c, r, p, "cluster " + std::to_string(seed) + " p " + std::to_string(p), &t);
  }
  // Three atoms: wide and narrow triangles, small and large probes.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0, 1);
  for (int k = 0; k < 120; ++k) {
    const double p = k % 3 == 0 ? 0.5 : (k % 3 == 1 ? 1.4 : 3.0);
    c = {{0, 0, 0}, {1.5 + 3.5 * u(rng), 0, 0}, {(1.5 + 3.5 * u(rng)) * (u(rng) - 0.3), 1.0 + 4.0 * u(rng), 0}};
    r = {1.0 + u(rng), 1.0 + u(rng), 1.0 + u(rng)};
    check_system(c, r, p, "three atoms " + std::to_string(k), &t);
    check_system(c, r, p, "three atoms " + std::to_string(k) + " without vertices", &t, true);
  }
  std::printf("[own-atom certificate] %zu patches, %zu certified, %zu clipped by brute force (none certified)\n",
              t.patches, t.certified, t.clipped_brute);
  EXPECT_GT(t.patches, 300u);
  EXPECT_GT(t.certified, t.patches / 2);  // it spares most patches the detection
  EXPECT_GT(t.clipped_brute, 10u);        // q' near the polygon, without its vertex: refused
}

}  // namespace
}  // namespace ocular
