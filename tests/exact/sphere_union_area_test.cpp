// Exact area of a union of spheres (cpu_ref/exact/sphere_union_area.h) against closed forms
// derived here independently of the algorithm (cap areas 2 pi r h, and Gauss-Bonnet with
// explicit turning angles for lenses and triple regions of caps), and against an
// independent numerical integration (exact arcs per latitude slice, midpoint rule in z:
// Archimedes' dA = r dphi dz) for configurations without a closed form.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

#include "common/base/error.h"
#include "cpu_ref/exact/sphere_union_area.h"

using namespace ocular;

namespace {

constexpr double kPi = 3.14159265358979323846;

// ---- closed forms, unit sphere ----

// Area of a cap of angular radius theta (cos theta = a): 2 pi (1 - a).
double cap_area(double a) { return 2 * kPi * (1 - a); }

// Area of the intersection of two caps with angular radii t1, t2 whose axes are gamma
// apart, |t1 - t2| < gamma < t1 + t2. Gauss-Bonnet on the lens: two arcs (half-angles
// alpha1, alpha2 about the axes, geodesic curvature cot t) and two vertices whose exterior
// angle psi is the angle, at the vertex, between the directions to the two axes (spherical
// law of cosines in the triangle axis1-axis2-vertex):
//   A = 2 pi - 2 alpha1 cos t1 - 2 alpha2 cos t2 - 2 psi.
double lens_area(double t1, double t2, double gamma) {
  double psi = std::acos((std::cos(gamma) - std::cos(t1) * std::cos(t2)) / (std::sin(t1) * std::sin(t2)));
  double alpha1 = std::acos((std::cos(t2) - std::cos(t1) * std::cos(gamma)) / (std::sin(t1) * std::sin(gamma)));
  double alpha2 = std::acos((std::cos(t1) - std::cos(t2) * std::cos(gamma)) / (std::sin(t2) * std::sin(gamma)));
  return 2 * kPi - 2 * alpha1 * std::cos(t1) - 2 * alpha2 * std::cos(t2) - 2 * psi;
}

// Exposed area of sphere 1 (radius r1) next to sphere 2 (radius r2) at distance d with
// |r1 - r2| < d < r1 + r2: it loses a cap of height h = r1 - (r1^2 + d^2 - r2^2) / (2d).
double two_sphere_exposed(double r1, double r2, double d) {
  double h = r1 - (r1 * r1 + d * d - r2 * r2) / (2 * d);
  return 4 * kPi * r1 * r1 - 2 * kPi * r1 * h;
}

void expect_rel(double got, double want, double rel, const char* what) {
  EXPECT_LE(std::fabs(got - want), rel * std::fabs(want)) << what << ": got " << got << " want " << want
                                                          << " rel " << (got - want) / want;
}

// ---- independent numerical integration (Lee-Richards-like, exact arcs per slice) ----

// Exposed area of sphere i by the midpoint rule over `slices` slices in z. In each slice
// the sphere's circle of latitude is intersected exactly with the neighbors' disks.
double sliced_area(const std::vector<Vec3d>& c, const std::vector<double>& r, size_t i, int slices) {
  const double ri = r[i];
  const double dz = 2 * ri / slices;
  double sum = 0;
  std::vector<std::pair<double, double>> iv;
  for (int k = 0; k < slices; ++k) {
    double z = -ri + (k + 0.5) * dz;
    double rho = std::sqrt(ri * ri - z * z);
    double zc = c[i].z + z;
    iv.clear();
    bool buried = false;
    for (size_t j = 0; j < c.size() && !buried; ++j) {
      if (j == i) continue;
      double h = zc - c[j].z;
      double rj2 = r[j] * r[j] - h * h;
      if (rj2 <= 0) continue;
      double rhoj = std::sqrt(rj2);
      double dx = c[j].x - c[i].x, dy = c[j].y - c[i].y;
      double D = std::hypot(dx, dy);
      if (D >= rho + rhoj) continue;
      if (D + rho <= rhoj) { buried = true; break; }  // whole circle inside disk j
      if (D + rhoj <= rho) continue;                  // disk j inside the circle
      double half = std::acos((rho * rho + D * D - rhoj * rhoj) / (2 * rho * D));
      double mid = std::atan2(dy, dx);
      double s = mid - half, e = mid + half;
      while (s < 0) { s += 2 * kPi; e += 2 * kPi; }
      while (s >= 2 * kPi) { s -= 2 * kPi; e -= 2 * kPi; }
      if (e > 2 * kPi) {
        iv.push_back({s, 2 * kPi});
        iv.push_back({0, e - 2 * kPi});
      } else {
        iv.push_back({s, e});
      }
    }
    if (buried) continue;
    std::sort(iv.begin(), iv.end());
    double covered = 0, cur = 0;
    for (auto& x : iv) {
      if (x.second <= cur) continue;
      covered += x.second - std::max(cur, x.first);
      cur = x.second;
    }
    sum += (2 * kPi - covered) * ri * dz;
  }
  return sum;
}

// Rotation matrix from axis-angle (Rodrigues).
Vec3d rotate(const Vec3d& v, const Vec3d& axis_in, double angle) {
  Vec3d k = normalize(axis_in);
  return v * std::cos(angle) + cross(k, v) * std::sin(angle) + k * (dot(k, v) * (1 - std::cos(angle)));
}

struct Cluster {
  std::vector<Vec3d> c;
  std::vector<double> r;
};

// Atom-like random cluster: radii 1.5..2.0 plus a 1.4 probe, centers at least 1.2 A
// apart in a 14 A box.
Cluster random_cluster(unsigned seed, int n) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> pos(0, 14), rad(1.5, 2.0);
  Cluster cl;
  while (int(cl.c.size()) < n) {
    Vec3d p{pos(rng), pos(rng), pos(rng)};
    bool ok = true;
    for (const Vec3d& q : cl.c) ok = ok && length(p - q) > 1.2;
    if (!ok) continue;
    cl.c.push_back(p);
    cl.r.push_back(rad(rng) + 1.4);
  }
  return cl;
}

}  // namespace

TEST(SphereUnionArea, EmptyInput) {
  SphereUnionArea a = sphere_union_area({}, {});
  EXPECT_TRUE(a.per_sphere_A2.empty());
  EXPECT_EQ(a.total_A2, 0.0);
}

TEST(SphereUnionArea, OneSphere) {
  for (double r : {1e-6, 0.37, 1.0, 3.2, 1e6}) {
    SphereUnionArea a = sphere_union_area({{1.5, -2, 7}}, {r});
    ASSERT_EQ(a.per_sphere_A2.size(), 1u);
    expect_rel(a.total_A2, 4 * kPi * r * r, 1e-14, "one sphere");
  }
}

TEST(SphereUnionArea, TwoOverlappingSpheresLens) {
  const double r1 = 2.0, r2 = 1.5;
  // From just past containment (d > r1 - r2) to nearly tangent.
  for (double d : {0.5 + 1e-6, 0.6, 1.0, 1.7, 2.5, 3.2, 3.499, 3.5 - 1e-7}) {
    Vec3d dir = normalize(Vec3d{0.3, -0.8, 0.52});
    SphereUnionArea a = sphere_union_area({{0, 0, 0}, dir * d}, {r1, r2});
    // Per sphere: relative to the sphere's full area (the exposed part may be tiny).
    EXPECT_NEAR(a.per_sphere_A2[0], two_sphere_exposed(r1, r2, d), 1e-12 * 4 * kPi * r1 * r1) << d;
    EXPECT_NEAR(a.per_sphere_A2[1], two_sphere_exposed(r2, r1, d), 1e-12 * 4 * kPi * r2 * r2) << d;
    expect_rel(a.total_A2, two_sphere_exposed(r1, r2, d) + two_sphere_exposed(r2, r1, d), 1e-12, "total");
  }
}

TEST(SphereUnionArea, OneInsideTheOther) {
  // Inside (d + r2 < r1), internally tangent (d + r2 = r1), concentric.
  for (double d : {0.0, 0.2, 0.5}) {
    SphereUnionArea a = sphere_union_area({{0, 0, 0}, {d, 0, 0}}, {2.0, 1.5});
    EXPECT_EQ(a.per_sphere_A2[1], 0.0) << d;
    expect_rel(a.per_sphere_A2[0], 4 * kPi * 4.0, 1e-14, "outer sphere");
  }
}

TEST(SphereUnionArea, TangentSpheresDoNotCut) {
  const double r1 = 1.25, r2 = 0.75;  // exact binary fractions: d = r1 + r2 exactly
  SphereUnionArea a = sphere_union_area({{0, 0, 0}, {0, 2.0, 0}}, {r1, r2});
  expect_rel(a.per_sphere_A2[0], 4 * kPi * r1 * r1, 1e-15, "tangent 1");
  expect_rel(a.per_sphere_A2[1], 4 * kPi * r2 * r2, 1e-15, "tangent 2");
}

TEST(SphereUnionArea, CoincidentSpheresCountedOnce) {
  const double r = 1.7;
  SphereUnionArea a = sphere_union_area({{1, 2, 3}, {1, 2, 3}, {1, 2, 3}}, {r, r, r});
  expect_rel(a.per_sphere_A2[0], 4 * kPi * r * r, 1e-15, "lowest index keeps its surface");
  EXPECT_EQ(a.per_sphere_A2[1], 0.0);
  EXPECT_EQ(a.per_sphere_A2[2], 0.0);
  // With another sphere cutting them: the union is the two-sphere union.
  const double d = 2.1, r2 = 1.3;
  SphereUnionArea b = sphere_union_area({{0, 0, 0}, {d, 0, 0}, {0, 0, 0}, {d, 0, 0}}, {r, r2, r, r2});
  expect_rel(b.total_A2, two_sphere_exposed(r, r2, d) + two_sphere_exposed(r2, r, d), 1e-12, "duplicated pair");
  EXPECT_EQ(b.per_sphere_A2[2], 0.0);
  EXPECT_EQ(b.per_sphere_A2[3], 0.0);
}

TEST(SphereUnionArea, SameCircleFromDifferentNeighbors) {
  // Neighbors at d = 1 (r = 1) and d = 1.5 (r = sqrt(1.75)) along +x both cut sphere 0
  // (r = 1) along the circle x = 0.5: the exposed part is one cap's complement.
  SphereUnionArea a = sphere_union_area({{0, 0, 0}, {1, 0, 0}, {1.5, 0, 0}}, {1.0, 1.0, std::sqrt(1.75)});
  expect_rel(a.per_sphere_A2[0], 4 * kPi - cap_area(0.5), 1e-12, "same circle twice");
}

TEST(SphereUnionArea, BuriedAtom) {
  // Center sphere (r 1) inside six spheres (r 1.2) at distance 1 along +-x, +-y, +-z: each cap
  // has cos(theta) = 0.28, theta = 73.7 deg > 54.7 deg (axis to cube diagonal): covered.
  std::vector<Vec3d> c = {{0, 0, 0}, {1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  std::vector<double> r = {1.0, 1.2, 1.2, 1.2, 1.2, 1.2, 1.2};
  SphereUnionArea a = sphere_union_area(c, r);
  EXPECT_LE(a.per_sphere_A2[0], 1e-13);
  // The octahedral neighbors against the independent integration.
  for (size_t i = 1; i < c.size(); ++i) expect_rel(a.per_sphere_A2[i], sliced_area(c, r, i, 40000), 2e-6, "neighbor");
  // Enclosed by a bigger sphere.
  SphereUnionArea b = sphere_union_area({{0, 0, 0}, {0.1, 0.2, 0.3}}, {0.5, 3.0});
  EXPECT_EQ(b.per_sphere_A2[0], 0.0);
}

TEST(SphereUnionArea, CollinearChains) {
  // Equal spheres on a line, spacing d < r: the next-but-one neighbor's cap (parallel axis)
  // lies inside the nearest one's.
  const double r = 1.0, d = 0.8;
  std::vector<Vec3d> c;
  std::vector<double> rr;
  for (int i = 0; i < 5; ++i) {
    c.push_back({i * d, 0, 0});
    rr.push_back(r);
  }
  SphereUnionArea a = sphere_union_area(c, rr);
  const double cap = cap_area(d / (2 * r));
  expect_rel(a.per_sphere_A2[0], 4 * kPi - cap, 1e-13, "end");
  expect_rel(a.per_sphere_A2[4], 4 * kPi - cap, 1e-13, "end");
  for (int i = 1; i < 4; ++i) expect_rel(a.per_sphere_A2[size_t(i)], 4 * kPi - 2 * cap, 1e-13, "inner");
  // Parallel nested caps where the farther sphere cuts the bigger cap.
  SphereUnionArea b = sphere_union_area({{0, 0, 0}, {0, 0, 1}, {0, 0, 1.5}}, {1.0, 0.5, 1.2});
  double a2 = (1 + 1.5 * 1.5 - 1.2 * 1.2) / (2 * 1.5);
  expect_rel(b.per_sphere_A2[0], 4 * kPi - cap_area(a2), 1e-13, "nested parallel caps");
}

// Three equal spheres on an equilateral triangle of side L: on each, two caps with
// cos(theta) = L / 2r whose axes are 60 deg apart. They overlap on the sphere (a triple
// overlap of the balls) iff theta > 30 deg.
TEST(SphereUnionArea, EquilateralTriangle) {
  const double r = 1.6;
  for (double L : {3.1, 2.9, 2.7716, 2.6, 2.0, 1.2}) {
    std::vector<Vec3d> c = {{0, 0, 0}, {L, 0, 0}, {L / 2, L * std::sqrt(3.0) / 2, 0}};
    SphereUnionArea a = sphere_union_area(c, {r, r, r});
    double ca = L / (2 * r), theta = std::acos(ca);
    double unit = 4 * kPi - 2 * cap_area(ca);
    if (theta > kPi / 6) unit += lens_area(theta, theta, kPi / 3);
    for (int i = 0; i < 3; ++i) expect_rel(a.per_sphere_A2[size_t(i)], unit * r * r, 1e-12, "triangle");
    expect_rel(a.total_A2, 3 * unit * r * r, 1e-12, "triangle total");
  }
}

// Regular tetrahedron of edge L: three caps per sphere, axes pairwise 60 deg apart, the
// triple point at 35.26 deg (acos sqrt(2/3)) from each axis.
//  - 30 < theta < 35.26 deg: union = 3 caps - 3 lenses;
//  - theta = 35.26 deg: the three circles pass through one point (degenerate vertex);
//  - theta > 35.26 deg: + the triple region, by Gauss-Bonnet on its three arcs.
TEST(SphereUnionArea, Tetrahedron) {
  const double r = 1.0;
  const double theta_triple = std::acos(std::sqrt(2.0 / 3.0));
  for (double L : {1.9, 1.7, 2 * std::sqrt(2.0 / 3.0), 1.6, 1.45}) {
    std::vector<Vec3d> c = {{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}};
    for (Vec3d& p : c) p = p * (L / std::sqrt(8.0));
    SphereUnionArea a = sphere_union_area(c, {r, r, r, r});
    double ca = L / (2 * r), theta = std::acos(ca);
    double covered = 3 * cap_area(ca);
    if (theta > kPi / 6) covered -= 3 * lens_area(theta, theta, kPi / 3);
    if (theta > theta_triple + 1e-12) {
      // Axes of sphere 0's caps; vertex v01 = crossing of circles 0 and 1 inside cap 2.
      Vec3d n[3];
      for (int k = 0; k < 3; ++k) n[k] = normalize(c[size_t(k + 1)] - c[0]);
      auto vertex = [&](int p, int q, int o) {
        Vec3d w = cross(n[p], n[q]);
        Vec3d base = (n[p] + n[q]) * (ca / (1 + dot(n[p], n[q])));
        double t = std::sqrt((1 - length2(base)) / length2(w));
        Vec3d v1 = base + w * t, v2 = base - w * t;
        return dot(v1, n[o]) > dot(v2, n[o]) ? v1 : v2;
      };
      Vec3d v01 = vertex(0, 1, 2), v02 = vertex(0, 2, 1);
      Vec3d u1 = normalize(v01 - n[0] * ca), u2 = normalize(v02 - n[0] * ca);
      double beta = std::acos(dot(u1, u2));  // arc of circle 0 bounding the triple region
      double psi = std::acos((0.5 - ca * ca) / (1 - ca * ca));  // exterior angle at a vertex
      double triple = 2 * kPi - 3 * beta * ca - 3 * psi;
      covered += triple;
    }
    double unit = 4 * kPi - covered;
    for (int i = 0; i < 4; ++i) expect_rel(a.per_sphere_A2[size_t(i)], unit * r * r, 1e-11, "tetrahedron");
    // And the independent integration agrees with the closed form itself.
    expect_rel(sliced_area(c, {r, r, r, r}, 0, 40000), unit * r * r, 2e-6, "slices vs closed form");
  }
}

// Caps whose circles all pass through one point (the pole of sphere 0): axes at polar
// angle beta, equally spaced in azimuth, cap radius theta = beta. With 3 axes the
// union is 3 caps - 3 lenses (no triple overlap); with 4, opposite caps touch at the pole
// and the union is 4 caps - 4 lenses of neighbors.
TEST(SphereUnionArea, CirclesThroughOnePoint) {
  const double r = 1.0, beta = 50 * kPi / 180;
  for (int count : {3, 4}) {
    const double d = 2 * r * std::cos(beta);  // equal radii: cos(theta) = d / 2r
    std::vector<Vec3d> c = {{0, 0, 0}};
    for (int k = 0; k < count; ++k) {
      double phi = 2 * kPi * k / count;
      c.push_back(Vec3d{std::sin(beta) * std::cos(phi), std::sin(beta) * std::sin(phi), std::cos(beta)} * d);
    }
    std::vector<double> rr(c.size(), r);
    double gamma = std::acos(std::cos(beta) * std::cos(beta) +
                             std::sin(beta) * std::sin(beta) * std::cos(2 * kPi / count));
    double unit = 4 * kPi - count * cap_area(std::cos(beta)) + count * lens_area(beta, beta, gamma);
    for (double angle : {0.0, 0.3, 2.0}) {
      std::vector<Vec3d> cr = c;
      for (Vec3d& p : cr) p = rotate(p, {0.2, 1, -0.4}, angle) + Vec3d{3, -1, 2};
      SphereUnionArea a = sphere_union_area(cr, rr);
      expect_rel(a.per_sphere_A2[0], unit * r * r, 1e-11, "circles through one point");
    }
  }
}

// A planar ring of n equal spheres around sphere 0: adjacent caps overlap (lens) for
// theta > pi/n, and only adjacent ones while theta < 2 pi / n (cocircular arrangement).
TEST(SphereUnionArea, RingAroundCenter) {
  const double r = 1.0;
  for (int n : {6, 8, 12}) {
    for (double theta : {0.9 * kPi / n, 1.4 * kPi / n, 1.9 * kPi / n}) {
      double d = 2 * r * std::cos(theta);
      std::vector<Vec3d> c = {{0, 0, 0}};
      for (int k = 0; k < n; ++k) c.push_back({d * std::cos(2 * kPi * k / n), d * std::sin(2 * kPi * k / n), 0});
      std::vector<double> rr(c.size(), r);
      SphereUnionArea a = sphere_union_area(c, rr);
      double unit = 4 * kPi - n * cap_area(std::cos(theta));
      if (theta > kPi / n) unit += n * lens_area(theta, theta, 2 * kPi / n);
      expect_rel(a.per_sphere_A2[0], unit * r * r, 1e-11, "ring center");
      // Ring members by the independent integration (tilted so slices are generic).
      std::vector<Vec3d> ct = c;
      for (Vec3d& p : ct) p = rotate(p, {1, 0.3, 0}, 0.7);
      expect_rel(a.per_sphere_A2[1], sliced_area(ct, rr, 1, 40000), 3e-6, "ring member");
    }
  }
}

TEST(SphereUnionArea, HugeAndTinyRadii) {
  // A 1e-3 A sphere on the surface of a 1e4 A sphere, and the reverse proportions.
  const double R = 1e4, t = 1e-3, d = R - 0.3e-3;
  SphereUnionArea a = sphere_union_area({{0, 0, 0}, {0, d, 0}}, {R, t});
  expect_rel(a.per_sphere_A2[0], two_sphere_exposed(R, t, d), 1e-12, "huge");
  expect_rel(a.per_sphere_A2[1], two_sphere_exposed(t, R, d), 1e-9, "tiny");
}

TEST(SphereUnionArea, RandomClusterAgainstSlicing) {
  Cluster cl = random_cluster(12345, 60);
  SphereUnionArea a = sphere_union_area(cl.c, cl.r);
  double total = 0;
  int partly = 0;
  for (size_t i = 0; i < cl.c.size(); ++i) {
    double ref = sliced_area(cl.c, cl.r, i, 20000);
    total += ref;
    double full = 4 * kPi * cl.r[i] * cl.r[i];
    EXPECT_NEAR(a.per_sphere_A2[i], ref, 2e-5 * full) << "sphere " << i;
    if (a.per_sphere_A2[i] > 0.01 * full && a.per_sphere_A2[i] < 0.99 * full) ++partly;
  }
  EXPECT_GT(partly, 30);  // the cluster really is overlapping
  expect_rel(a.total_A2, total, 5e-6, "cluster total");
}

TEST(SphereUnionArea, RotationTranslationInvariance) {
  Cluster cl = random_cluster(777, 50);
  SphereUnionArea a = sphere_union_area(cl.c, cl.r);
  for (Vec3d offset : {Vec3d{0, 0, 0}, Vec3d{1e5, -1e5, 1e5}, Vec3d{-3.3e5, 2e4, 7}}) {
    std::vector<Vec3d> c = cl.c;
    for (Vec3d& p : c) p = rotate(p, {0.4, -0.2, 0.9}, 1.1) + offset;
    SphereUnionArea b = sphere_union_area(c, cl.r);
    expect_rel(b.total_A2, a.total_A2, 1e-9, "rigid motion");
    for (size_t i = 0; i < c.size(); ++i)
      EXPECT_NEAR(b.per_sphere_A2[i], a.per_sphere_A2[i], 1e-8 * 4 * kPi * cl.r[i] * cl.r[i]) << i;
  }
}

TEST(SphereUnionArea, PermutationInvariance) {
  Cluster cl = random_cluster(4242, 50);
  SphereUnionArea a = sphere_union_area(cl.c, cl.r);
  std::vector<size_t> perm(cl.c.size());
  std::iota(perm.begin(), perm.end(), 0);
  std::shuffle(perm.begin(), perm.end(), std::mt19937(9));
  std::vector<Vec3d> c;
  std::vector<double> r;
  for (size_t p : perm) {
    c.push_back(cl.c[p]);
    r.push_back(cl.r[p]);
  }
  SphereUnionArea b = sphere_union_area(c, r);
  expect_rel(b.total_A2, a.total_A2, 1e-12, "permuted total");
  for (size_t k = 0; k < perm.size(); ++k)
    EXPECT_NEAR(b.per_sphere_A2[k], a.per_sphere_A2[perm[k]], 1e-12 * 4 * kPi * r[k] * r[k]) << k;
}

TEST(SphereUnionArea, LargeLatticeNoNaNAndBounded) {
  // A dense cubic lattice (many coincident vertices by symmetry) stays finite and within
  // [0, 4 pi r^2].
  std::vector<Vec3d> c;
  std::vector<double> r;
  for (int x = 0; x < 8; ++x)
    for (int y = 0; y < 8; ++y)
      for (int z = 0; z < 8; ++z) {
        c.push_back({x * 1.0, y * 1.0, z * 1.0});
        r.push_back(0.9);
      }
  SphereUnionArea a = sphere_union_area(c, r);
  for (size_t i = 0; i < c.size(); ++i) {
    ASSERT_TRUE(std::isfinite(a.per_sphere_A2[i]));
    EXPECT_GE(a.per_sphere_A2[i], 0.0);
    EXPECT_LE(a.per_sphere_A2[i], 4 * kPi * 0.81 + 1e-12);
  }
  // Interior lattice points: six face neighbors at 1 (cos theta = 1/1.8), covering the
  // sphere (theta = 56.3 deg > 54.7 deg).
  EXPECT_LE(a.per_sphere_A2[size_t((3 * 8 + 3) * 8 + 3)], 1e-12);
  // A corner sphere against the independent integration, slicing along a generic axis
  // (slices aligned with the lattice hit its tangency latitudes and converge erratically).
  std::vector<Vec3d> ct = c;
  for (Vec3d& p : ct) p = rotate(p, {1, 0.3, 0.2}, 0.7);
  expect_rel(a.per_sphere_A2[0], sliced_area(ct, r, 0, 40000), 1e-6, "lattice corner");
}

TEST(SphereUnionArea, RejectsBadInput) {
  const double nan = std::nan("");
  EXPECT_THROW(sphere_union_area({{0, 0, 0}, {nan, 0, 0}}, {1, 1}), InputError);
  EXPECT_THROW(sphere_union_area({{0, 0, HUGE_VAL}}, {1}), InputError);
  EXPECT_THROW(sphere_union_area({{0, 0, 0}, {1, 0, 0}}, {1, 0}), InputError);
  EXPECT_THROW(sphere_union_area({{0, 0, 0}}, {-1}), InputError);
  EXPECT_THROW(sphere_union_area({{0, 0, 0}}, {nan}), InputError);
  EXPECT_THROW(sphere_union_area({{0, 0, 0}}, {1, 2}), InputError);
  try {
    sphere_union_area({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}}, {1, 1, 0});
    FAIL() << "no throw";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("sphere 2"), std::string::npos) << e.what();
  }
}
