// The OpenVDB level-set SES (cpu_ref/grids/ses_level_set.h) against closed forms written here:
// one atom (the SES is the van der Waals sphere), two atoms (two convex caps and the
// toroidal saddle between them, area and volume), probe 0 and small probes against the
// exact union-of-spheres area, a buried atom, a molecule 1e5 A from the origin, and bad input.
//
// Measured convergence (tests/grids/ses_level_set_test.cpp's geometry, half width 3):
//   one atom r = 1.7, probe 1.4: mesh area error -3.3e-2, -7.9e-3, -1.9e-3 at voxel 0.4,
//   0.2, 0.1 A (second order); levelSetArea +6.7e-3, +2.0e-3, +2.8e-4.
//   two atoms (1.7, 1.5, d = 2.6), probe 1.4: mesh area -2.6e-2, -6.4e-3, -1.5e-3, -4.5e-4
//   at 0.4 ... 0.05 A (second order); levelSetArea -2.0e-3, +5.6e-5, -3.0e-4, -1.7e-4 (no
//   clean order: an O(1e-4) floor); levelSetVolume +4.3e-2, +1.2e-2, +4.1e-3, +1.6e-3.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "common/base/error.h"
#include "cpu_ref/exact/sphere_union_area.h"
#include "cpu_ref/grids/ses_level_set.h"

namespace ocular {
namespace {

// Two atoms, radii r1, r2, centers distance d apart on the axis, probe p, with the SAS
// spheres (R_i = r_i + p) intersecting (d < R1 + R2, no hole between them) and the
// saddle's center circle wider than the probe (rho > p, no spindle torus).
//
// Axial coordinate a from atom 1's center. The SAS circle lies at
//   x1 = (d^2 + R1^2 - R2^2) / (2 d), x2 = d - x1,  radius rho = sqrt(R1^2 - x1^2).
// A probe on that circle (center P = (x1, rho) in a meridian half-plane) touches atom 1 at
// c1 + r1 (P - c1) / R1 (axial r1 x1 / R1) and atom 2 at axial d - r2 x2 / R2.
// Convex caps: the part of sphere i beyond its contact circle, height r_i (1 + x_i / R_i):
//   A_cap,i = 2 pi r_i^2 (1 + x_i / R_i).
// Saddle: the arc of the probe circle between the contact points, facing the axis. With
// theta the angle from the inward radial direction (0, -1) of P, points are
//   a = x1 + p sin(theta), radius from the axis r(theta) = rho - p cos(theta),
// from theta1 = -atan2(x1, rho) (toward c1) to theta2 = atan2(x2, rho) (toward c2). Surface
// of revolution (Pappus, element 2 pi r(theta) p dtheta):
//   A_saddle = 2 pi p [rho (theta2 - theta1) - p (sin theta2 - sin theta1)].
// Volume: pi integral of r(a)^2 da along the profile: sphere 1 from a = -r1 to r1 x1 / R1,
// sphere 2 symmetrically, and the saddle with da = p cos(theta) dtheta:
//   V_saddle = pi p integral (rho - p cos)^2 cos dtheta
//            = pi p [rho^2 sin - 2 rho p (theta/2 + sin(2 theta)/4) + p^2 (sin - sin^3/3)].
struct ClosedForm {
  double area, volume;
};
ClosedForm two_atom_ses(double r1, double r2, double d, double p) {
  const double R1 = r1 + p, R2 = r2 + p;
  const double x1 = (d * d + R1 * R1 - R2 * R2) / (2 * d), x2 = d - x1;
  const double rho = std::sqrt(R1 * R1 - x1 * x1);
  EXPECT_GT(rho, p) << "spindle torus: the closed form does not apply";
  const double t1 = -std::atan2(x1, rho), t2 = std::atan2(x2, rho);
  const double caps = 2 * M_PI * r1 * r1 * (1 + x1 / R1) + 2 * M_PI * r2 * r2 * (1 + x2 / R2);
  const double saddle = 2 * M_PI * p * (rho * (t2 - t1) - p * (std::sin(t2) - std::sin(t1)));
  // Sphere of radius r, axial from -r to b: pi (r^2 b - b^3/3 + 2 r^3 / 3).
  auto sphere_part = [](double r, double b) { return M_PI * (r * r * b - b * b * b / 3 + 2 * r * r * r / 3); };
  auto F = [&](double t) {
    const double s = std::sin(t);
    return rho * rho * s - 2 * rho * p * (t / 2 + std::sin(2 * t) / 4) + p * p * (s - s * s * s / 3);
  };
  const double vol = sphere_part(r1, r1 * x1 / R1) + sphere_part(r2, r2 * x2 / R2) + M_PI * p * (F(t2) - F(t1));
  return {caps + saddle, vol};
}

double rel(double x, double ref) { return x / ref - 1; }

const double kR1 = 1.7, kR2 = 1.5, kD = 2.6;

TEST(SesLevelSet, ClosedFormMeetsTheExactUnionAsTheProbeVanishes) {
  // The derivation above, checked against an independent code: p -> 0 gives the two vdW
  // spheres' union area (cpu_ref/exact/sphere_union_area.h).
  const SphereUnionArea u = sphere_union_area({{0, 0, 0}, {kD, 0, 0}}, {kR1, kR2});
  EXPECT_NEAR(two_atom_ses(kR1, kR2, kD, 1e-7).area, u.total_A2, 1e-5);
  // And the SES is smaller than the vdW union (the saddle bridges the groove), larger
  // than the sphere of the same volume.
  const ClosedForm c = two_atom_ses(kR1, kR2, kD, 1.4);
  EXPECT_LT(c.area, u.total_A2);
  EXPECT_GT(c.area, std::cbrt(36 * M_PI * c.volume * c.volume));
}

TEST(SesLevelSet, OneAtomIsItsVdwSphereAndConvergesAtSecondOrder) {
  const double r = 1.7, a = 4 * M_PI * r * r, v = 4.0 / 3.0 * M_PI * r * r * r;
  const SesLevelSet c = ses_level_set({{0.3, -0.2, 0.1}}, {r}, 1.4, 0.4);
  const SesLevelSet f = ses_level_set({{0.3, -0.2, 0.1}}, {r}, 1.4, 0.2);
  std::printf("one atom: mesh area %+.2e %+.2e, levelSetArea %+.2e %+.2e, volume %+.2e %+.2e (voxel 0.4, 0.2); %.2f s\n",
              rel(c.mesh_area_A2, a), rel(f.mesh_area_A2, a), rel(c.area_A2, a), rel(f.area_A2, a),
              rel(c.volume_A3, v), rel(f.volume_A3, v), f.seconds);
  // (A wrong offset sign or no offset would give the SAS sphere, 4 pi 3.1^2 or 4 pi 4.5^2.)
  EXPECT_LT(std::fabs(rel(c.mesh_area_A2, a)), 4e-2);
  EXPECT_LT(std::fabs(rel(f.mesh_area_A2, a)), 1e-2);
  EXPECT_GT(std::fabs(rel(c.mesh_area_A2, a)) / std::fabs(rel(f.mesh_area_A2, a)), 3.0);  // measured 4.2
  EXPECT_LT(std::fabs(rel(f.area_A2, a)), 5e-3);
  EXPECT_LT(std::fabs(rel(f.volume_A3, v)), 2e-2);
  EXPECT_LT(std::fabs(rel(f.mesh_volume_A3, v)), 2e-2);
  EXPECT_EQ(f.grid->getGridClass(), openvdb::GRID_LEVEL_SET);
  EXPECT_EQ(f.grid->getName(), "ses");
  EXPECT_GT(f.bytes, 0u);
}

TEST(SesLevelSet, TwoAtomsConvergeToTheCapsAndSaddle) {
  const ClosedForm cf = two_atom_ses(kR1, kR2, kD, 1.4);
  const SesLevelSet c = ses_level_set({{0, 0, 0}, {kD, 0, 0}}, {kR1, kR2}, 1.4, 0.4);
  const SesLevelSet f = ses_level_set({{0, 0, 0}, {kD, 0, 0}}, {kR1, kR2}, 1.4, 0.2);
  std::printf("two atoms (closed form %.4f A2, %.4f A3): mesh area %+.2e %+.2e, levelSetArea %+.2e %+.2e, "
              "volume %+.2e %+.2e, mesh volume %+.2e %+.2e\n",
              cf.area, cf.volume, rel(c.mesh_area_A2, cf.area), rel(f.mesh_area_A2, cf.area), rel(c.area_A2, cf.area),
              rel(f.area_A2, cf.area), rel(c.volume_A3, cf.volume), rel(f.volume_A3, cf.volume),
              rel(c.mesh_volume_A3, cf.volume), rel(f.mesh_volume_A3, cf.volume));
  EXPECT_LT(std::fabs(rel(c.mesh_area_A2, cf.area)), 3.5e-2);
  EXPECT_LT(std::fabs(rel(f.mesh_area_A2, cf.area)), 1e-2);
  EXPECT_GT(std::fabs(rel(c.mesh_area_A2, cf.area)) / std::fabs(rel(f.mesh_area_A2, cf.area)), 3.0);  // measured 4.0
  EXPECT_LT(std::fabs(rel(f.area_A2, cf.area)), 2e-3);
  EXPECT_LT(std::fabs(rel(f.volume_A3, cf.volume)), 2e-2);
  EXPECT_LT(std::fabs(rel(f.mesh_volume_A3, cf.volume)), 2e-2);
  // Not the vdW union: the saddle is there (the vdW union area is 7% larger).
  const double vdw = sphere_union_area({{0, 0, 0}, {kD, 0, 0}}, {kR1, kR2}).total_A2;
  EXPECT_LT(f.mesh_area_A2, vdw * 0.97);
}

TEST(SesLevelSet, RebuildMethodMeetsTheSameClosedForm) {
  // The second route (levelSetRebuild with a deep interior band, no PDE) on the same two
  // atoms. Measured: levelSetArea -5.6e-2, -1.5e-2, -3.8e-3 and mesh area -7.0e-2, -1.9e-2,
  // -4.8e-3 at voxel 0.4, 0.2, 0.1 A (second order, from below: two meshings).
  const ClosedForm cf = two_atom_ses(kR1, kR2, kD, 1.4);
  SesLevelSetOptions o;
  o.method = SesOffsetMethod::kRebuild;
  const SesLevelSet f = ses_level_set({{0, 0, 0}, {kD, 0, 0}}, {kR1, kR2}, 1.4, 0.2, 3, o);
  std::printf("rebuild, two atoms at 0.2 A: mesh area %+.2e, levelSetArea %+.2e, volume %+.2e\n",
              rel(f.mesh_area_A2, cf.area), rel(f.area_A2, cf.area), rel(f.volume_A3, cf.volume));
  EXPECT_LT(std::fabs(rel(f.mesh_area_A2, cf.area)), 3e-2);
  EXPECT_LT(std::fabs(rel(f.area_A2, cf.area)), 3e-2);
  EXPECT_LT(std::fabs(rel(f.volume_A3, cf.volume)), 2e-2);
}

TEST(SesLevelSet, ProbeZeroIsTheVdwUnionAndASmallProbeItsClosedForm) {
  const std::vector<Vec3d> c = {{0, 0, 0}, {2.2, 0.3, 0}, {0.9, 1.8, 0.6}, {0.6, 0.5, 2.1}};
  const std::vector<double> r = {1.7, 1.55, 1.52, 1.8};
  const double vdw = sphere_union_area(c, r).total_A2;
  const SesLevelSet s = ses_level_set(c, r, 0.0, 0.1);
  std::printf("probe 0: mesh area %+.2e, levelSetArea %+.2e vs the exact vdW union\n", rel(s.mesh_area_A2, vdw),
              rel(s.area_A2, vdw));
  // (Measured -9.8e-3 and -8.6e-3: the vdW union's creases are cut by the voxels, a
  // first-order error.)
  EXPECT_LT(std::fabs(rel(s.mesh_area_A2, vdw)), 2e-2);
  EXPECT_LT(std::fabs(rel(s.area_A2, vdw)), 2e-2);
  // Probe 0.3 A on two atoms: closer to the vdW union than with 1.4, and on its closed form.
  const ClosedForm cf = two_atom_ses(kR1, kR2, kD, 0.3);
  const SesLevelSet t = ses_level_set({{0, 0, 0}, {kD, 0, 0}}, {kR1, kR2}, 0.3, 0.1);
  const SesLevelSet f14 = ses_level_set({{0, 0, 0}, {kD, 0, 0}}, {kR1, kR2}, 1.4, 0.4);
  const double vdw2 = sphere_union_area({{0, 0, 0}, {kD, 0, 0}}, {kR1, kR2}).total_A2;
  std::printf("probe 0.3: mesh area %+.2e, levelSetArea %+.2e vs the closed form\n", rel(t.mesh_area_A2, cf.area),
              rel(t.area_A2, cf.area));
  EXPECT_LT(std::fabs(rel(t.mesh_area_A2, cf.area)), 1e-2);  // measured -4.2e-3
  EXPECT_LT(std::fabs(rel(t.area_A2, cf.area)), 1e-2);       // measured -3.1e-3
  EXPECT_LT(std::fabs(t.mesh_area_A2 - vdw2), std::fabs(f14.mesh_area_A2 - vdw2));
}

TEST(SesLevelSet, BuriedAtomChangesNothing) {
  // An atom whose SAS sphere (0.5 + 1.4) lies inside the union of the others' SAS spheres
  // leaves the accessible region, hence the SES, unchanged; its own rasterized sphere still
  // enters the band (its distance is below the others' near the saddle).
  const SesLevelSet a = ses_level_set({{0, 0, 0}, {kD, 0, 0}}, {kR1, kR2}, 1.4, 0.4);
  const SesLevelSet b = ses_level_set({{0, 0, 0}, {kD, 0, 0}, {1.3, 0.4, 0}}, {kR1, kR2, 0.5}, 1.4, 0.4);
  EXPECT_NEAR(b.mesh_area_A2, a.mesh_area_A2, 1e-3 * a.mesh_area_A2);
  EXPECT_NEAR(b.area_A2, a.area_A2, 1e-3 * a.area_A2);
  EXPECT_NEAR(b.volume_A3, a.volume_A3, 1e-3 * a.volume_A3);
}

TEST(SesLevelSet, FarFromTheOriginGivesTheSameSurface) {
  const Vec3d off{1e5, -1e5, 1e5};
  const SesLevelSet a = ses_level_set({{0, 0, 0}, {kD, 0, 0}}, {kR1, kR2}, 1.4, 0.4);
  const SesLevelSet b = ses_level_set({off, off + Vec3d{kD, 0, 0}}, {kR1, kR2}, 1.4, 0.4);
  EXPECT_NEAR(b.mesh_area_A2, a.mesh_area_A2, 1e-6 * a.mesh_area_A2);
  EXPECT_NEAR(b.area_A2, a.area_A2, 1e-6 * a.area_A2);
  EXPECT_NEAR(b.volume_A3, a.volume_A3, 1e-6 * a.volume_A3);
  // The world frame: index (0,0,0) is the atoms' center, 1e5 A away.
  const openvdb::Vec3d w = b.grid->indexToWorld(openvdb::Coord(0, 0, 0));
  EXPECT_NEAR(w.x(), off.x + kD / 2, 1e-9);
  EXPECT_NEAR(w.y(), off.y, 1e-9);
  EXPECT_NEAR(w.z(), off.z, 1e-9);
  // The far end of atom 1's cap (axial -r1) is on the surface: |phi| within a voxel.
  const openvdb::Vec3d q = b.grid->worldToIndex(openvdb::Vec3d(off.x - kR1, off.y, off.z));
  const float phi = b.grid->tree().getValue(openvdb::Coord(int(std::lround(q.x())), int(std::lround(q.y())),
                                                           int(std::lround(q.z()))));
  EXPECT_LT(std::fabs(phi), 0.4f);
}

TEST(SesLevelSet, RefusesBadInput) {
  const std::vector<Vec3d> c = {{0, 0, 0}};
  const std::vector<double> r = {1.7};
  EXPECT_THROW(ses_level_set({}, {}, 1.4, 0.5), InputError);
  EXPECT_THROW(ses_level_set(c, {1.7, 1.5}, 1.4, 0.5), InputError);
  EXPECT_THROW(ses_level_set({{0, NAN, 0}}, r, 1.4, 0.5), InputError);
  EXPECT_THROW(ses_level_set(c, {0.0}, 1.4, 0.5), InputError);
  EXPECT_THROW(ses_level_set(c, {INFINITY}, 1.4, 0.5), InputError);
  EXPECT_THROW(ses_level_set(c, r, -1, 0.5), InputError);
  EXPECT_THROW(ses_level_set(c, r, NAN, 0.5), InputError);
  EXPECT_THROW(ses_level_set(c, r, 1.4, 0), InputError);
  EXPECT_THROW(ses_level_set(c, r, 1.4, NAN), InputError);
  EXPECT_THROW(ses_level_set(c, r, 1.4, 0.5, 2), InputError);
  EXPECT_THROW(ses_level_set(c, r, 1.4, 5.0), InputError);  // voxel > SAS radius 3.1
  try {
    ses_level_set(c, r, 1.4, 1e-4);  // ~1.3e14 voxels
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("would need"), std::string::npos) << m;
    EXPECT_NE(m.find("GiB"), std::string::npos) << m;
  }
}

}  // namespace
}  // namespace ocular
