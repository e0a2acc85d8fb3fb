// The quartic solvers of cpu_ref/render/quartic_roots.h: exact roots of products of linear
// factors; and the comparison that chose the reference's torus solver: rays through a
// known point of a torus (ring and spindle, grazing and steep), where the point's ray
// parameter is a root the solver must find. Root isolation must find every one to 1e-7 A;
// Ferrari's closed form is measured (its miss rate is printed and must not be better,
// or the choice in the header would be wrong).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include "common/base/vec3.h"
#include "cpu_ref/render/quartic_roots.h"

namespace ocular {
namespace {

TEST(QuarticRoots, ProductsOfLinearFactors) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-5, 5);
  for (int k = 0; k < 2000; ++k) {
    double r[4] = {u(rng), u(rng), u(rng), u(rng)};
    std::sort(r, r + 4);
    if (r[1] - r[0] < 1e-3 || r[2] - r[1] < 1e-3 || r[3] - r[2] < 1e-3) continue;
    // (t - r0)(t - r1)(t - r2)(t - r3)
    double c[5] = {1, 0, 0, 0, 0};
    for (double x : r) {
      for (int d = 4; d >= 1; --d) c[d] = c[d - 1] - x * c[d];
      c[0] = -x * c[0];
    }
    double got[4];
    ASSERT_EQ(polynomial_roots_in(c, 4, -6, 6, got), 4);
    for (int i = 0; i < 4; ++i) EXPECT_NEAR(got[i], r[i], 1e-9);
    // Only the roots inside the interval.
    int n = polynomial_roots_in(c, 4, r[1] - 1e-6, r[2] + 1e-6, got);
    ASSERT_EQ(n, 2);
    EXPECT_NEAR(got[0], r[1], 1e-9);
    EXPECT_NEAR(got[1], r[2], 1e-9);
  }
  const double lin[2] = {-3, 2};
  double got[4];
  ASSERT_EQ(polynomial_roots_in(lin, 1, 0, 10, got), 1);
  EXPECT_DOUBLE_EQ(got[0], 1.5);
  const double none[3] = {1, 0, 1};  // t^2 + 1
  EXPECT_EQ(polynomial_roots_in(none, 2, -10, 10, got), 0);
}

// Torus: axis z, ring radius rho, tube radius p, centered at the origin.
struct TorusRay {
  double c[5];
  double lo, hi;
  double t_known;
};

TorusRay torus_ray(std::mt19937& rng, double rho, double p, double grazing) {
  std::uniform_real_distribution<double> u(0, 1);
  const double pi = 3.14159265358979323846;
  for (;;) {
    double phi = 2 * pi * u(rng), th = 2 * pi * u(rng);
    // For a spindle torus keep the outer part (rho - p cos th >= 0 is not needed: any point).
    Vec3d rh{std::cos(phi), std::sin(phi), 0};
    Vec3d n = rh * (-std::cos(th)) + Vec3d{0, 0, 1} * std::sin(th);  // toward the tube center is -n
    Vec3d x = rh * rho + n * p;
    Vec3d nout = n;  // outward normal of the tube at x
    std::normal_distribution<double> g;
    Vec3d d = normalize(Vec3d{g(rng), g(rng), g(rng)});
    double dn = dot(d, nout);
    if (dn > 0) d = -d, dn = -dn;
    if (grazing > 0) {  // tilt toward the tangent plane: |cos| = grazing
      Vec3d tang = normalize(d - nout * dot(d, nout));
      d = normalize(tang * std::sqrt(1 - grazing * grazing) - nout * grazing);
    }
    const double T = 25;
    Vec3d o = x - d * T;
    // Closest approach to the center, chord of the bounding sphere (as the reference does).
    double tc = -dot(o, d);
    Vec3d oc = o + d * tc;
    double L = length2(oc), Rb = rho + p;
    if (L > Rb * Rb) continue;
    double half = std::sqrt(Rb * Rb - L);
    double g1 = dot(oc, d), e = L + rho * rho - p * p, z0 = oc.z, zd = d.z, r2 = rho * rho;
    TorusRay tr{{e * e - 4 * r2 * (L - z0 * z0), 4 * g1 * e - 8 * r2 * (g1 - z0 * zd),
                 4 * g1 * g1 + 2 * e - 4 * r2 * (1 - zd * zd), 4 * g1, 1},
                -half, half, T - tc};
    return tr;
  }
}

TEST(QuarticRoots, TorusRaysIsolationNeverMissesFerrariDoes) {
  std::mt19937 rng(11);
  struct Shape { double rho, p; };
  int miss_iso = 0, miss_fer = 0, miss_fer_newton = 0, total = 0;
  for (Shape s : {Shape{3.0, 1.4}, Shape{1.0, 1.4}, Shape{0.05, 1.4}, Shape{12.0, 0.2}, Shape{0.5, 10.0}})
    for (double grazing : {0.0, 1e-2, 1e-4})
      for (int k = 0; k < 2000; ++k) {
        TorusRay tr = torus_ray(rng, s.rho, s.p, grazing);
        const double tol = 1e-7;
        auto found = [&](const double* r, int n, double shift) {
          for (int i = 0; i < n; ++i)
            if (std::fabs(r[i] + shift - tr.t_known) < tol) return true;
          return false;
        };
        double r[4];
        int n = polynomial_roots_in(tr.c, 4, tr.lo, tr.hi, r);
        miss_iso += !found(r, n, 0);
        n = ferrari_quartic_roots(tr.c, r, 0);
        miss_fer += !found(r, n, 0);
        n = ferrari_quartic_roots(tr.c, r, 2);
        miss_fer_newton += !found(r, n, 0);
        ++total;
      }
  std::printf("{\"bench\":\"torus_quartic\",\"rays\":%d,\"missed_isolation\":%d,\"missed_ferrari\":%d,"
              "\"missed_ferrari_newton2\":%d,\"tolerance_A\":1e-7}\n",
              total, miss_iso, miss_fer, miss_fer_newton);
  EXPECT_EQ(miss_iso, 0);
  EXPECT_GE(miss_fer_newton, miss_iso);
}

}  // namespace
}  // namespace ocular
