// Exact area and volume of the Solvent Excluded Surface (cpu_ref/exact/ses_area.h) against closed
// forms derived here by hand (Pappus for the saddle, disk integration along the axis for
// two-atom volumes, Gauss-Bonnet with explicit angles for the caps, lenses and spherical
// triangles), against the union-of-spheres area (probe 0), and against an independent
// numerical integration of the volume: a midpoint grid over space, where a point belongs
// to the SES body iff no probe position is closer than p, computed from the exposed points
// of the SAS surface by brute force (no code shared with the library).
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "common/base/error.h"
#include "cpu_ref/exact/ses_area.h"
#include "cpu_ref/exact/sphere_union_area.h"
#include "common/chem/structure_io.h"
#include "tests/exact/brute_ses.h"
#include "tests/support/test_paths.h"

using namespace ocular;
using ocular::test::BruteSes;

namespace {

constexpr double kPi = 3.14159265358979323846;

void expect_rel(double got, double want, double rel, const std::string& what) {
  EXPECT_TRUE(std::isfinite(got)) << what;
  EXPECT_LE(std::fabs(got - want), rel * std::fabs(want))
      << what << ": got " << got << " want " << want << " rel " << (got - want) / want;
}

// ---- two atoms (closed forms) ----
//
// Meridian half-plane: axis x through c1 = 0 and c2 = d, y = distance from the axis. The
// probe center rolls on the circle where the SAS spheres (R_k = r_k + p) meet: x_q =
// (R1^2 + d^2 - R2^2) / (2 d), y_q = rho = sqrt(R1^2 - x_q^2). Let a1 = x_q / R1 and
// a2 = (d - x_q) / R2 (cosines of the SAS caps that each sphere loses).
//  - Convex: atom k keeps the vdW sphere minus the cap seen from c_k under the same angle
//    as the SAS cap: area 2 pi r_k^2 (1 + a_k) (cap area 2 pi r^2 (1 - cos)).
//  - Saddle: the probe circle's arc from the contact with atom 1, q + p (c1 - q) / R1, to
//    the contact with atom 2. Points q + p (sin f, -cos f): f = 0 points at the axis, the
//    contacts are at sin f1 = -x_q / R1 = -a1 and sin f2 = (d - x_q) / R2 = a2. Pappus:
//    area = 2 pi * integral of y ds = 2 pi p * integral (rho - p cos f) df
//         = 2 pi p [rho (f2 - f1) - p (sin f2 - sin f1)].
//    Spindle (rho < p): the points with y < 0, |f| < fc = acos(rho / p), are cut off (they
//    lie inside the probe on the other side of the ring): the integral skips (-fc, fc).
//  - Volume: pi * integral of y(x)^2 dx over the upper profile: the vdW circle of atom 1
//    from x = -r1 to the contact x_K1 = r1 a1, the probe circle y = rho - sqrt(p^2 - u^2),
//    u = x - x_q, from x_K1 to x_K2 = d - r2 a2 (only where y > 0 in the spindle case), the
//    circle of atom 2 to x = d + r2. Antiderivatives: sphere: r^2 x - x^3 / 3; probe:
//    (rho^2 + p^2) u - u^3 / 3 - rho (u sqrt(p^2 - u^2) + p^2 asin(u / p)).
struct TwoAtoms {
  double area, volume, saddle;
};

TwoAtoms two_atoms_closed_form(double r1, double r2, double d, double p) {
  const double R1 = r1 + p, R2 = r2 + p;
  const double xq = (R1 * R1 + d * d - R2 * R2) / (2 * d);
  const double rho = std::sqrt(R1 * R1 - xq * xq);
  const double a1 = xq / R1, a2 = (d - xq) / R2;
  const double f1 = -std::asin(a1), f2 = std::asin(a2);
  auto G = [&](double lo, double hi) { return hi > lo ? rho * (hi - lo) - p * (std::sin(hi) - std::sin(lo)) : 0.0; };
  double saddle;
  double fc = rho < p ? std::acos(rho / p) : 0;
  saddle = 2 * kPi * p * (G(f1, std::min(f2, -fc)) + G(std::max(f1, fc), f2));
  const double convex = 2 * kPi * r1 * r1 * (1 + a1) + 2 * kPi * r2 * r2 * (1 + a2);
  auto sph = [](double r, double x) { return r * r * x - x * x * x / 3; };
  auto tor = [&](double u) {
    return (rho * rho + p * p) * u - u * u * u / 3 - rho * (u * std::sqrt(p * p - u * u) + p * p * std::asin(u / p));
  };
  const double xK1 = r1 * a1, xK2 = d - r2 * a2;
  double vol = kPi * (sph(r1, xK1) - sph(r1, -r1));
  vol += kPi * (sph(r2, r2) - sph(r2, xK2 - d));
  double u1 = xK1 - xq, u2 = xK2 - xq;
  if (rho < p) {
    double uc = std::sqrt(p * p - rho * rho);  // cusps at u = +-uc
    vol += kPi * ((tor(std::min(u2, -uc)) - tor(u1)) + (tor(u2) - tor(std::max(u1, uc))));
  } else {
    vol += kPi * (tor(u2) - tor(u1));
  }
  return {convex + saddle, vol, saddle};
}

std::vector<Vec3d> equilateral(double L) {
  double c = L / std::sqrt(3.0);
  return {{c, 0, 0}, {-0.5 * c, 0.5 * L, 0}, {-0.5 * c, -0.5 * L, 0}};
}

// ---- three equal atoms (radius r) on an equilateral triangle of side L (closed form) ----
//
// SAS radius R, circumradius c = L / sqrt 3; the two triple points q+- lie on the normal
// through the centroid at height h = sqrt(R^2 - c^2) (they exist for R > c).
//  - Convex (per atom, unit SAS sphere): the sphere minus two caps with cos t = a = L / (2R),
//    axes gamma = 60 degrees apart, which overlap in a lens. Gauss-Bonnet on the lens (two
//    small-circle arcs of half-angle w about their axes, geodesic curvature cot t, so each
//    arc contributes 2 w cos t; two vertices with exterior angle psi = the angle between the
//    directions from the vertex to the two axes): lens = 2 pi - 4 w cos t - 2 psi, with the
//    spherical law of cosines in the triangle (axis 1, axis 2, vertex):
//      cos psi = (cos gamma - cos^2 t) / sin^2 t,  cos w = (cos t - cos t cos gamma) / (sin t sin gamma).
//    Exposed = 4 pi - 2 * 2 pi (1 - a) + lens; convex area = r^2 * exposed.
//  - Saddle (per pair): the ring around the midpoint M of the pair, radius rho = sqrt(R^2 -
//    L^2 / 4); the triple points are seen from M at +-beta from the in-plane direction toward
//    the third atom, tan beta = h / |M - centroid| = h / (L / (2 sqrt 3)); the arc between
//    them on that side lies inside the third SAS sphere, the rest (2 pi - 2 beta) is exposed.
//    Meridian contact angles +-f0, sin f0 = (L/2) / R: area = (2 pi - 2 beta) p [2 rho f0 - 2 p sin f0].
//  - Concave (two probes): the spherical triangle of the directions u_k = (c_k - q) / R, equal
//    sides with cos s = u1.u2 = 1 - L^2 / (2 R^2); its angles (law of cosines) cos A = (cos s -
//    cos^2 s) / sin^2 s = cos s / (1 + cos s); area p^2 (3A - pi).
//    If h < p the two probe balls overlap: each probe sphere loses the cap inside the other
//    ball, cos k = h / p (the radical plane is the atoms' plane), area 2 pi p^2 (1 - h / p),
//    when the cap lies inside the triangle (checked: its angular distance from each edge).
struct ThreeAtoms {
  double convex, saddle, concave;
  bool cap_inside;
};

ThreeAtoms three_atoms_closed_form(double r, double L, double p) {
  const double R = r + p, c = L / std::sqrt(3.0), h = std::sqrt(R * R - c * c);
  const double a = L / (2 * R), t = std::acos(a), gamma = kPi / 3;
  const double psi = std::acos((std::cos(gamma) - a * a) / (std::sin(t) * std::sin(t)));
  const double w = std::acos((a - a * std::cos(gamma)) / (std::sin(t) * std::sin(gamma)));
  const double lens = 2 * kPi - 4 * w * a - 2 * psi;
  const double exposed = 4 * kPi - 4 * kPi * (1 - a) + lens;
  const double rho = std::sqrt(R * R - L * L / 4);
  const double beta = std::atan(h / (L / (2 * std::sqrt(3.0))));
  const double f0 = std::asin(L / (2 * R));
  const double saddle = 3 * (2 * kPi - 2 * beta) * p * (2 * rho * f0 - 2 * p * std::sin(f0));
  const double cs = 1 - L * L / (2 * R * R);
  const double A = std::acos(cs / (1 + cs));
  double concave = 2 * p * p * (3 * A - kPi);
  bool inside = true;
  if (h < p) {
    concave -= 2 * 2 * kPi * p * p * (1 - h / p);
    // Angular distance from the cap axis (straight down, toward the other probe) to the
    // edge great circle through u1, u2 must exceed the cap's angular radius acos(h / p).
    std::vector<Vec3d> cc = equilateral(L);
    Vec3d q{0, 0, h};
    Vec3d u1 = normalize(cc[0] - q), u2 = normalize(cc[1] - q);
    Vec3d m = normalize(cross(u1, u2));
    double dist = std::asin(std::fabs(dot(m, Vec3d{0, 0, -1})));
    inside = dist > std::acos(h / p);
  }
  return {3 * r * r * exposed, saddle, concave, inside};
}

std::vector<Vec3d> rotate_translate(const std::vector<Vec3d>& c, const Vec3d& off) {
  // Rotation by a fixed unit quaternion.
  const double qw = 0.6, qx = 0.48, qy = -0.64, qz = 0.0;  // 0.36+0.2304+0.4096 = 1
  std::vector<Vec3d> out;
  for (const Vec3d& v : c) {
    Vec3d u{qx, qy, qz};
    Vec3d t = cross(u, v) * 2.0;
    out.push_back(v + t * qw + cross(u, t) + off);
  }
  return out;
}

}  // namespace

TEST(SesArea, EmptyAndOneAtom) {
  EXPECT_EQ(ses_area({}, {}, 1.4).total_A2, 0.0);
  for (double p : {0.0, 0.01, 1.4, 10.0}) {
    SesArea s = ses_area({{1, 2, 3}}, {1.7}, p);
    expect_rel(s.total_A2, 4 * kPi * 1.7 * 1.7, 1e-12, "one atom area");
    expect_rel(s.volume_A3, 4.0 / 3 * kPi * 1.7 * 1.7 * 1.7, 1e-12, "one atom volume");
  }
}

TEST(SesArea, TwoAtomsClosedForms) {
  struct Case { double r1, r2, d, p; const char* what; };
  const Case cases[] = {
      {1.5, 1.5, 2.0, 1.4, "overlapping vdW spheres"},
      {1.5, 1.5, 3.0, 1.4, "touching vdW spheres, the probe cannot pass"},
      {1.5, 1.5, 4.0, 1.4, "apart, the probe cannot pass"},
      {1.5, 1.5, 5.4, 1.4, "spindle torus: rho < p"},
      {1.2, 2.0, 3.1, 1.4, "unequal radii"},
      {1.2, 2.0, 5.9, 1.4, "unequal radii, spindle"},
      {1.7, 1.5, 1.5, 0.3, "small probe"},
      {1.7, 1.5, 4.5, 10.0, "large probe"},
  };
  for (const Case& k : cases) {
    TwoAtoms want = two_atoms_closed_form(k.r1, k.r2, k.d, k.p);
    SesArea got = ses_area({{0, 0, 0}, {k.d, 0, 0}}, {k.r1, k.r2}, k.p);
    expect_rel(got.total_A2, want.area, 1e-9, std::string(k.what) + " area");
    expect_rel(got.volume_A3, want.volume, 1e-9, std::string(k.what) + " volume");
    expect_rel(got.saddle_A2, want.saddle, 1e-9, std::string(k.what) + " saddle");
    EXPECT_EQ(got.saddle_patches, 1u) << k.what;
    EXPECT_EQ(got.concave_patches, 0u) << k.what;
    // Any direction of the axis, and a far offset.
    SesArea rot = ses_area(rotate_translate({{0, 0, 0}, {k.d, 0, 0}}, {1e5, -2e5, 3e4}), {k.r1, k.r2}, k.p);
    expect_rel(rot.total_A2, want.area, 1e-9, std::string(k.what) + " rotated area");
    expect_rel(rot.volume_A3, want.volume, 1e-9, std::string(k.what) + " rotated volume");
  }
  // The spindle case is one.
  SesArea sp = ses_area({{0, 0, 0}, {5.4, 0, 0}}, {1.5, 1.5}, 1.4);
  EXPECT_EQ(sp.spindle_saddles, 1u);
}

TEST(SesArea, TwoAtomsPerAtomSplit) {
  // Per atom: the convex cap of its own sphere plus its side of the saddle, split at f = 0
  // (the radical plane of the two SAS spheres, which holds the probe ring):
  //   atom 1: 2 pi r1^2 (1 + a1) + 2 pi p G(f1, min(0, -fc)); atom 2 symmetric.
  const double r1 = 1.2, r2 = 2.0, p = 1.4;
  for (double d : {3.1, 5.9}) {
    const double R1 = r1 + p, R2 = r2 + p;
    const double xq = (R1 * R1 + d * d - R2 * R2) / (2 * d), rho = std::sqrt(R1 * R1 - xq * xq);
    const double a1 = xq / R1, a2 = (d - xq) / R2, f1 = -std::asin(a1), f2 = std::asin(a2);
    const double fc = rho < p ? std::acos(rho / p) : 0;
    auto G = [&](double lo, double hi) { return hi > lo ? rho * (hi - lo) - p * (std::sin(hi) - std::sin(lo)) : 0.0; };
    SesArea s = ses_area({{0, 0, 0}, {0, 0, d}}, {r1, r2}, p);
    expect_rel(s.per_atom_A2[0], 2 * kPi * r1 * r1 * (1 + a1) + 2 * kPi * p * G(f1, std::min(0.0, -fc)), 1e-9,
               "atom 1 d=" + std::to_string(d));
    expect_rel(s.per_atom_A2[1], 2 * kPi * r2 * r2 * (1 + a2) + 2 * kPi * p * G(std::max(0.0, fc), f2), 1e-9,
               "atom 2 d=" + std::to_string(d));
  }
}

TEST(SesArea, TwoAtomsTooFarForATorus) {
  // d >= R1 + R2: the SAS spheres do not meet, the SES is the two spheres.
  for (double d : {5.8, 6.0, 9.0}) {
    SesArea s = ses_area({{0, 0, 0}, {0, 0, d}}, {1.5, 1.5}, 1.4);
    expect_rel(s.total_A2, 2 * 4 * kPi * 2.25, 1e-12, "apart area");
    expect_rel(s.volume_A3, 2 * 4.0 / 3 * kPi * 3.375, 1e-12, "apart volume");
    EXPECT_EQ(s.saddle_patches, 0u);
  }
}

TEST(SesArea, TwoAtomsVolumeAgainstGrid) {
  // The disk-integration closed form against the brute-force grid (checks the cusp cut).
  for (double d : {3.0, 5.4}) {
    std::vector<Vec3d> c{{0, 0, 0}, {d, 0.1, -0.2}};
    BruteSes b(c, {1.5, 1.5}, 1.4);
    double grid = b.volume(120);
    double exact = ses_area(c, {1.5, 1.5}, 1.4).volume_A3;
    EXPECT_NEAR(grid, exact, 2e-3 * exact) << "d = " << d;
  }
}

TEST(SesArea, BuriedAtom) {
  // Atom 2's SAS sphere lies inside atom 1's (R2 + d <= R1): atom 2 adds nothing.
  SesArea s = ses_area({{0, 0, 0}, {0.5, 0, 0}}, {2.0, 1.0}, 1.4);
  expect_rel(s.total_A2, 4 * kPi * 4.0, 1e-12, "buried area");
  expect_rel(s.volume_A3, 4.0 / 3 * kPi * 8.0, 1e-12, "buried volume");
  EXPECT_EQ(s.per_atom_A2[1], 0.0);
  EXPECT_EQ(s.buried_atoms, 1u);
}

TEST(SesArea, ProbeZeroIsTheVdwUnion) {
  Structure st = load_structure(test::scenes_dir() + "/structures/1crn.pdb");
  std::vector<double> r(st.vdw_radius_A.begin(), st.vdw_radius_A.end());
  SphereUnionArea u = sphere_union_area(st.position, r);
  SesArea s = ses_area(st.position, r, 0.0);
  expect_rel(s.total_A2, u.total_A2, 1e-9, "probe 0 vs union");
  for (size_t i = 0; i < r.size(); ++i) EXPECT_NEAR(s.per_atom_A2[i], u.per_sphere_A2[i], 1e-9 * 4 * kPi * r[i] * r[i]);
  // A tiny probe is close to it (the difference is O(p)).
  SesArea t = ses_area(st.position, r, 1e-6);
  EXPECT_NEAR(t.total_A2, u.total_A2, 1e-3 * u.total_A2);
  // Two overlapping spheres: the union's volume is the two balls minus the lens (caps of
  // height h_k = r_k - x_k: pi h^2 (3r - h) / 3).
  double r1 = 1.5, r2 = 1.8, d = 2.1;
  double x1 = (r1 * r1 + d * d - r2 * r2) / (2 * d), x2 = d - x1;
  double h1 = r1 - x1, h2 = r2 - x2;
  double lens = kPi * h1 * h1 * (3 * r1 - h1) / 3 + kPi * h2 * h2 * (3 * r2 - h2) / 3;
  double vol = 4.0 / 3 * kPi * (r1 * r1 * r1 + r2 * r2 * r2) - lens;
  expect_rel(ses_area({{0, 0, 0}, {0, d, 0}}, {r1, r2}, 0.0).volume_A3, vol, 1e-12, "probe 0 lens volume");
}

TEST(SesArea, ThreeAtomsEquilateral) {
  // L = 3.5: two separate concave triangles; L = 4.5 and 5.0: the two probes overlap
  // (h < p), each triangle loses the cap inside the other ball.
  for (double L : {3.0, 3.5, 4.5, 5.0}) {
    const double r = 1.5, p = 1.4;
    ThreeAtoms want = three_atoms_closed_form(r, L, p);
    ASSERT_TRUE(want.cap_inside) << L;
    std::vector<Vec3d> c = equilateral(L);
    SesArea got = ses_area(c, {r, r, r}, p);
    expect_rel(got.convex_A2, want.convex, 1e-9, "convex L=" + std::to_string(L));
    expect_rel(got.saddle_A2, want.saddle, 1e-9, "saddle L=" + std::to_string(L));
    expect_rel(got.concave_A2, want.concave, 1e-9, "concave L=" + std::to_string(L));
    expect_rel(got.total_A2, want.convex + want.saddle + want.concave, 1e-9, "total L=" + std::to_string(L));
    EXPECT_EQ(got.concave_patches, 2u);
    EXPECT_EQ(got.overlapping_probes, L > 4 ? 2u : 0u);
    // Volume against the independent grid integration.
    BruteSes b(c, {r, r, r}, p);
    double grid = b.volume(110);
    EXPECT_NEAR(got.volume_A3, grid, 3e-3 * grid) << "volume L=" << L;
    // Invariance: rotation + 1e5 A offset, permutation.
    SesArea moved = ses_area(rotate_translate(c, {-1e5, 1e5, 7e4}), {r, r, r}, p);
    expect_rel(moved.total_A2, got.total_A2, 1e-9, "moved area");
    expect_rel(moved.volume_A3, got.volume_A3, 1e-9, "moved volume");
    SesArea perm = ses_area({c[2], c[0], c[1]}, {r, r, r}, p);
    expect_rel(perm.total_A2, got.total_A2, 1e-12, "permuted area");
    expect_rel(perm.per_atom_A2[0], got.per_atom_A2[2], 1e-12, "permuted per atom");
  }
}

TEST(SesArea, Crambin) {
  Structure st = load_structure(test::scenes_dir() + "/structures/1crn.pdb");
  std::vector<double> r(st.vdw_radius_A.begin(), st.vdw_radius_A.end());
  const double p = 1.4;
  auto t0 = std::chrono::steady_clock::now();
  SesArea s = ses_area(st.position, r, p);
  double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  double vdw = sphere_union_area(st.position, r).total_A2;
  std::vector<double> rs;
  for (double x : r) rs.push_back(x + p);
  SphereUnionArea sas = sphere_union_area(st.position, rs);
  std::printf("1CRN: %zu atoms, SES area %.4f A^2 (convex %.2f saddle %.2f concave %.2f), volume %.3f A^3, "
              "%zu saddles (%zu spindle), %zu probes (%zu overlapping), vdW %.2f, SAS %.2f, %.3f s\n",
              r.size(), s.total_A2, s.convex_A2, s.saddle_A2, s.concave_A2, s.volume_A3, s.saddle_patches,
              s.spindle_saddles, s.concave_patches, s.overlapping_probes, vdw, sas.total_A2, sec);
  // Checks: finite; the SES area below the vdW union's area (the probe smooths over the
  // crevices: usual for proteins, not a theorem) and above the convex patches alone, which
  // must equal the SAS per-atom areas scaled by (r / (r + p))^2 (an independent routine).
  double convex_bound = 0;
  for (size_t i = 0; i < r.size(); ++i) convex_bound += sas.per_sphere_A2[i] * r[i] * r[i] / (rs[i] * rs[i]);
  EXPECT_TRUE(std::isfinite(s.total_A2) && std::isfinite(s.volume_A3));
  EXPECT_GT(s.total_A2, convex_bound);
  EXPECT_LT(s.total_A2, vdw);
  expect_rel(s.convex_A2, convex_bound, 1e-9, "convex = scaled SAS");
  double sum = 0;
  for (double a : s.per_atom_A2) { EXPECT_GE(a, 0); sum += a; }
  expect_rel(sum, s.total_A2, 1e-12, "per-atom sum");
  // Volume between the vdW union's volume (probe 0) and the volume of the SAS spheres'
  // union (the SES body lies inside the SAS body): both from probe-0 runs.
  double vdw_vol = ses_area(st.position, r, 0.0).volume_A3;
  double sas_vol = ses_area(st.position, rs, 0.0).volume_A3;
  EXPECT_GT(s.volume_A3, vdw_vol);
  EXPECT_LT(s.volume_A3, sas_vol);
  // Invariance under rotation + offset.
  SesArea m = ses_area(rotate_translate(st.position, {1e5, 1e5, -1e5}), r, p);
  expect_rel(m.total_A2, s.total_A2, 1e-9, "1CRN moved area");
  expect_rel(m.volume_A3, s.volume_A3, 1e-9, "1CRN moved volume");
}

TEST(SesArea, CollinearAtoms) {
  // Three atoms on a line, spacing D. For D = 3: the outer SAS spheres (6 apart, 2R = 5.8)
  // do not meet; for D = 2.5 they do, but their circle lies inside the middle SAS sphere
  // (parallel circles, the smaller cap inside the larger). Either way the SES is two pair
  // tori sharing the middle atom, whose sphere the two pair closed forms both count:
  // total = 2 pair - 4 pi r^2, volume = 2 pair - 4/3 pi r^3.
  const double r = 1.5, p = 1.4;
  for (double D : {2.5, 3.0}) {
    TwoAtoms pair = two_atoms_closed_form(r, r, D, p);
    SesArea s = ses_area({{0, 0, 0}, {0, D, 0}, {0, 2 * D, 0}}, {r, r, r}, p);
    expect_rel(s.total_A2, 2 * pair.area - 4 * kPi * r * r, 1e-9, "collinear area D=" + std::to_string(D));
    expect_rel(s.volume_A3, 2 * pair.volume - 4.0 / 3 * kPi * r * r * r, 1e-9, "collinear volume");
    EXPECT_EQ(s.saddle_patches, 2u);
    EXPECT_EQ(s.concave_patches, 0u);
  }
}

TEST(SesArea, CocircularSquare) {
  // Four equal atoms on a square of side L: every three of them have the same triple
  // points q+- = (0, 0, +-h), h = sqrt(R^2 - L^2 / 2): one probe touches all four (a
  // spherical quadrilateral, emitted once per side). Closed form:
  //  - concave: the quadrilateral of u_k = (c_k - q) / R, sides cos s = 1 - L^2 / (2 R^2),
  //    diagonals cos D = 1 - L^2 / R^2; its angle A from the triangle (u1, u2, u4): cos D =
  //    cos^2 s + sin^2 s cos A; area p^2 (4A - 2 pi); minus, for h < p, the cap 2 pi p^2 (1 - h/p).
  //  - saddle: the four side rings (radius sqrt(R^2 - L^2 / 4)), blocked between q+ and q-
  //    on the inner side: exposed 2 pi - 2 beta, tan beta = h / (L / 2); contact angles +-f0,
  //    sin f0 = L / (2R). The diagonal rings touch the surface at q+- only (length 0).
  //  - convex (per atom): the two side caps (cos t = L / (2R), axes 90 degrees apart) overlap
  //    in a lens (same Gauss-Bonnet as the equilateral case); the diagonal cap passes through
  //    the same two points and lies inside their union.
  const double r = 1.5, p = 1.4;
  for (double L : {3.0, 3.6}) {
    const double R = r + p, h = std::sqrt(R * R - L * L / 2);
    const double cs = 1 - L * L / (2 * R * R), cD = 1 - L * L / (R * R);
    const double A = std::acos((cD - cs * cs) / (1 - cs * cs));
    double concave = 2 * p * p * (4 * A - 2 * kPi);
    if (h < p) concave -= 2 * 2 * kPi * p * p * (1 - h / p);
    const double rho = std::sqrt(R * R - L * L / 4), beta = std::atan(h / (L / 2)), f0 = std::asin(L / (2 * R));
    const double saddle = 4 * (2 * kPi - 2 * beta) * p * (2 * rho * f0 - 2 * p * std::sin(f0));
    const double a = L / (2 * R), t = std::acos(a), gamma = kPi / 2;
    const double psi = std::acos((std::cos(gamma) - a * a) / (std::sin(t) * std::sin(t)));
    const double w = std::acos((a - a * std::cos(gamma)) / (std::sin(t) * std::sin(gamma)));
    const double lens = 2 * kPi - 4 * w * a - 2 * psi;
    const double convex = 4 * r * r * (4 * kPi - 4 * kPi * (1 - a) + lens);
    std::vector<Vec3d> c{{L / 2, L / 2, 0}, {-L / 2, L / 2, 0}, {-L / 2, -L / 2, 0}, {L / 2, -L / 2, 0}};
    SesArea s = ses_area(c, {r, r, r, r}, p);
    EXPECT_EQ(s.cocircular_probes, 2u) << L;
    EXPECT_EQ(s.concave_patches, 2u) << L;
    expect_rel(s.concave_A2, concave, 1e-9, "square concave L=" + std::to_string(L));
    expect_rel(s.saddle_A2, saddle, 1e-9, "square saddle");
    expect_rel(s.convex_A2, convex, 1e-9, "square convex");
    // Volume against the grid; a tiny distortion changes the result continuously.
    BruteSes b(c, {r, r, r, r}, p);
    EXPECT_NEAR(s.volume_A3, b.volume(100), 3e-3 * s.volume_A3) << L;
    std::vector<Vec3d> c2 = c;
    c2[0].x += 1e-7;
    SesArea s2 = ses_area(c2, {r, r, r, r}, p);
    EXPECT_NEAR(s2.total_A2, s.total_A2, 1e-4);
    EXPECT_NEAR(s2.volume_A3, s.volume_A3, 1e-4);
  }
}

TEST(SesArea, CoincidentAndTangentAtoms) {
  // Two identical atoms count once; SAS spheres exactly tangent do not cut (no torus).
  SesArea one = ses_area({{1, 1, 1}}, {1.6}, 1.4);
  SesArea two = ses_area({{1, 1, 1}, {1, 1, 1}}, {1.6, 1.6}, 1.4);
  expect_rel(two.total_A2, one.total_A2, 1e-12, "coincident area");
  expect_rel(two.volume_A3, one.volume_A3, 1e-12, "coincident volume");
  SesArea t = ses_area({{0, 0, 0}, {6.0, 0, 0}}, {1.5, 1.6}, 1.45);
  expect_rel(t.total_A2, 4 * kPi * (1.5 * 1.5 + 1.6 * 1.6), 1e-12, "tangent SAS area");
  // Nearly tangent: the torus appears continuously (its area -> 0).
  SesArea nt = ses_area({{0, 0, 0}, {6.0 - 1e-9, 0, 0}}, {1.5, 1.6}, 1.45);
  EXPECT_NEAR(nt.total_A2, t.total_A2, 1e-3);
}

TEST(SesArea, CrambinProbeSweep) {
  // Probe 0.01 .. 5 A: finite, per-atom areas >= 0, volume increasing with the probe (a
  // theorem: every placement of a larger probe is a union of placements of a smaller one,
  // so the larger probe's excluded body contains the smaller's). The area decreases here
  // for crambin (crevices filled); that is a property of this structure, not a theorem
  // (two atoms' SES area grows with p toward their convex hull's; 1CRN's does from ~7 A).
  Structure st = load_structure(test::scenes_dir() + "/structures/1crn.pdb");
  std::vector<double> r(st.vdw_radius_A.begin(), st.vdw_radius_A.end());
  double prev_area = HUGE_VAL, prev_vol = 0;
  for (double p : {0.01, 0.1, 0.5, 1.0, 1.4, 2.0, 3.0, 5.0}) {
    SesArea s = ses_area(st.position, r, p);
    ASSERT_TRUE(std::isfinite(s.total_A2) && std::isfinite(s.volume_A3)) << p;
    EXPECT_LT(s.total_A2, prev_area) << p;
    EXPECT_GT(s.volume_A3, prev_vol) << p;
    for (double a : s.per_atom_A2) ASSERT_TRUE(a >= 0 && std::isfinite(a)) << p;
    prev_area = s.total_A2;
    prev_vol = s.volume_A3;
  }
}

TEST(SesArea, RejectsBadInput) {
  EXPECT_THROW(ses_area({{0, 0, 0}}, {1.0, 2.0}, 1.4), InputError);
  EXPECT_THROW(ses_area({{0, 0, NAN}}, {1.0}, 1.4), InputError);
  EXPECT_THROW(ses_area({{0, 0, 0}}, {0.0}, 1.4), InputError);
  EXPECT_THROW(ses_area({{0, 0, 0}}, {1.0}, -1), InputError);
  EXPECT_THROW(ses_area({{0, 0, 0}}, {1.0}, INFINITY), InputError);
}
