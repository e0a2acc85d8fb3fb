// The report's "areas" section: exact union-of-spheres areas of the scene's own
// surfaces (closed form for two atoms), FreeSASA as the peer on the same atoms and radii
// (when installed), and no entry for representations without such a surface.
#include "validate/areas/surface_areas.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>

#include "common/scene/default_scene.h"
#include "common/scene/representation.h"
#include "common/chem/structure_io.h"
#include "tests/support/test_paths.h"
#include "validate/areas/pymol_peer.h"
#include "validate/areas/surface_measure.h"
#include "common/base/error.h"
#include "common/chem/protor_radii.h"
#include "cpu_ref/exact/sphere_union_area.h"

namespace ocular::validate {
namespace {

constexpr double PI = 3.14159265358979323846;

// Two carbon atoms 2.0 A apart (Bondi radius 1.70 A).
Scene two_carbons(ReprType type) {
  const std::string pdb =
      "ATOM      1  C1  UNK A   1       0.000   0.000   0.000  1.00  0.00           C\n"
      "ATOM      2  C2  UNK A   1       2.000   0.000   0.000  1.00  0.00           C\n"
      "END\n";
  Scene s;
  s.structures.resize(1);
  s.structures[0].path = "two.pdb";
  s.structures[0].data = std::make_shared<const Structure>(load_structure_from_memory(pdb, "two.pdb"));
  Representation r;
  r.type = type;
  s.representations = {r};
  return s;
}

// Two equal spheres of radius R at distance d: each loses a cap of height R - d/2.
double two_sphere_union(double R, double d) { return 2 * (4 * PI * R * R - 2 * PI * R * (R - d / 2)); }

TEST(SurfaceAreas, ExactAreaOfTheScenesOwnRadii) {
  AreaOptions no_peer;
  no_peer.peer = false;
  const nlohmann::json vdw = surface_areas(two_carbons(ReprType::Spacefill), no_peer);
  ASSERT_EQ(vdw.size(), 1u);
  EXPECT_EQ(vdw[0]["surface"], "vdw");
  EXPECT_EQ(vdw[0]["atoms"], 2);
  const double R = double(1.70f);  // radii are stored as float
  EXPECT_NEAR(vdw[0]["exact_A2"].get<double>(), two_sphere_union(R, 2.0), 1e-10);
  EXPECT_TRUE(vdw[0]["peer"].is_null());
  const nlohmann::json sas = surface_areas(two_carbons(ReprType::Sas), no_peer);
  EXPECT_EQ(sas[0]["surface"], "sas");
  EXPECT_NEAR(sas[0]["exact_A2"].get<double>(), two_sphere_union(R + 1.4, 2.0), 1e-9);
  // Sticks define no union-of-spheres surface.
  EXPECT_TRUE(surface_areas(two_carbons(ReprType::Sticks), no_peer).empty());
}

TEST(SurfaceAreas, FreeSasaPeerOnTheSameAtoms) {
  if (std::system("command -v freesasa >/dev/null 2>&1") != 0) GTEST_SKIP() << "freesasa is not installed";
  Scene s = scene_for_structure(test::scenes_dir() + "/structures/1crn.pdb", ReprType::Sas);
  load_scene_structures(s);
  AreaOptions o;
  o.peer_slices = 200;
  const nlohmann::json a = surface_areas(s, o);
  ASSERT_EQ(a.size(), 1u);
  ASSERT_FALSE(a[0]["peer"].is_null()) << a[0].value("peer_note", "");
  const double rel = a[0]["peer"]["rel_diff"].get<double>();
  EXPECT_LT(std::abs(rel), 1e-4) << rel;  // Lee-Richards at 200 slices: ~1e-5
  EXPECT_NE(rel, 0.0);                    // a different method: not bit-identical
  // The van der Waals surface goes through FreeSASA's smallest probe.
  Scene v = scene_for_structure(test::scenes_dir() + "/structures/1crn.pdb", ReprType::Spacefill);
  load_scene_structures(v);
  const nlohmann::json b = surface_areas(v, o);
  ASSERT_FALSE(b[0]["peer"].is_null()) << b[0].value("peer_note", "");
  EXPECT_LT(std::abs(b[0]["peer"]["rel_diff"].get<double>()), 1e-4);
}

// An ses representation: the exact area of two atoms in closed form (two spherical caps
// plus the saddle by Pappus), the level-set estimates approaching it as the voxel halves,
// and the PyMOL peer when installed.
TEST(SurfaceAreas, SesExactLevelSetAndPeer) {
  AreaOptions o;
  o.peer = true;
  const nlohmann::json a = surface_areas(two_carbons(ReprType::Ses), o);
  ASSERT_EQ(a.size(), 1u);
  EXPECT_EQ(a[0]["surface"], "ses");
  EXPECT_EQ(a[0]["atoms"], 2);
  // Closed form: atoms r at distance d, probe p; R = r + p, a = d / (2 R) (the cap's cosine on
  // each SAS sphere); convex: 2 * 2 pi r^2 (1 + a); saddle over theta in [-t0, t0], t0 =
  // asin(a), rho = R sqrt(1 - a^2): 2 pi p [rho 2 t0 - p 2 sin t0].
  const double r = double(1.70f), p = 1.4, d = 2.0, R = r + p, ca = d / (2 * R);
  const double rho = R * std::sqrt(1 - ca * ca), t0 = std::asin(ca);
  const double exact = 2 * 2 * PI * r * r * (1 + ca) + 2 * PI * p * (rho * 2 * t0 - p * 2 * std::sin(t0));
  EXPECT_NEAR(a[0]["exact_A2"].get<double>(), exact, 1e-9 * exact);
  EXPECT_GT(a[0]["volume_A3"].get<double>(), 0);
  ASSERT_EQ(a[0]["level_set"].size(), 2u);
  const double e1 = std::abs(a[0]["level_set"][0]["rel_diff"].get<double>());
  const double e2 = std::abs(a[0]["level_set"][1]["rel_diff"].get<double>());
  EXPECT_LT(e2, e1);
  EXPECT_LT(e2, 0.02);
  if (pymol_python().empty()) {
    EXPECT_TRUE(a[0]["peer"].is_null());
  } else {
    ASSERT_FALSE(a[0]["peer"].is_null()) << a[0].value("peer_note", "");
    EXPECT_EQ(a[0]["peer"]["name"], "pymol");
    EXPECT_LT(std::abs(a[0]["peer"]["rel_diff"].get<double>()), 0.1);
  }
}

}  // namespace
}  // namespace ocular::validate

namespace ocular::validate {
namespace {

// The one measuring routine (what `ocular area` and the report's "areas" both print):
// the representation's atoms and radii, the exact area equal to the union-of-spheres area
// of exactly those spheres, per-atom areas summing to it, and the SES with its volume.
TEST(SurfaceMeasure, RepresentationAtomsRadiiAndExactAreas) {
  Scene s = scene_for_structure(test::scenes_dir() + "/structures/1crn.pdb", ReprType::Sas);
  s.representations[0].radii = "protor";
  s.representations[0].selection = "not hetero and not hydrogen";
  s.representations[0].probe_radius_A = 1.4;
  load_scene_structures(s);
  const Structure& m = *s.structures[0].data;
  MeasureOptions mo;
  mo.per_atom = true;
  const SurfaceMeasure sas = measure_surface(s, 0, mo);
  EXPECT_EQ(sas.surface, SurfaceKind::Sas);
  ASSERT_EQ(sas.atoms.size(), 327u);  // crambin without hydrogens
  const AtomRadii protor = assign_protor_radii(m);
  std::vector<Vec3d> c;
  std::vector<double> r;
  for (size_t k = 0; k < sas.atoms.size(); ++k) {
    EXPECT_EQ(sas.radii_A[k], protor.radius_A[sas.atoms[k]]);
    c.push_back(m.position[sas.atoms[k]]);
    r.push_back(protor.radius_A[sas.atoms[k]] + 1.4);
  }
  EXPECT_EQ(sas.exact_A2, sphere_union_area(c, r).total_A2);  // the same spheres, the same bits
  double sum = 0;
  for (double a : sas.per_atom_A2) sum += a;
  EXPECT_NEAR(sum, sas.exact_A2, 1e-9 * sas.exact_A2);
  EXPECT_EQ(sas.peer_note, "not asked for");

  s.representations[0].type = ReprType::Ses;
  const SurfaceMeasure ses = measure_surface(s, 0, mo);
  EXPECT_EQ(ses.surface, SurfaceKind::Ses);
  EXPECT_GT(ses.ses.volume_A3, 0);
  EXPECT_LT(ses.exact_A2, sas.exact_A2);  // the SES lies inside the SAS
  sum = 0;
  for (double a : ses.per_atom_A2) sum += a;
  EXPECT_NEAR(sum, ses.exact_A2, 1e-9 * ses.exact_A2);

  s.representations[0].type = ReprType::Sticks;
  EXPECT_THROW(measure_surface(s, 0, mo), InputError);
}

}  // namespace
}  // namespace ocular::validate
