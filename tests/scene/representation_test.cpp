// Representations: what primitives each one makes, with which radii and colors, and
// that bonds are computed only when a representation needs them.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>

#include "common/scene/color_scheme.h"
#include "common/scene/default_scene.h"
#include "common/chem/element_data.h"
#include "common/chem/protor_radii.h"
#include "common/base/error.h"
#include "common/scene/representation.h"
#include "common/render/framing.h"
#include "common/chem/selection.h"
#include "common/chem/structure_io.h"
#include "common/base/triangle_mesh.h"
#include "tests/support/test_paths.h"

namespace ocular {
namespace {

Scene crambin(ReprType t) {
  Scene s = scene_for_structure(test::scenes_dir() + "/structures/1crn.pdb", t);
  load_scene_structures(s);
  return s;
}

TEST(Representation, SpacefillIsOneVdwSpherePerAtom) {
  Scene s = crambin(ReprType::Spacefill);
  GeometryStats st;
  SceneGeometry g = build_geometry(s, &st);
  const Structure& m = *s.structures[0].data;
  ASSERT_EQ(g.spheres.size(), m.atom_count());
  EXPECT_TRUE(g.cylinders.empty());
  EXPECT_FALSE(st.bonds_computed);  // nothing asked for bonds
  for (size_t i = 0; i < m.atom_count(); ++i) {
    EXPECT_EQ(g.spheres[i].atom_id, int32_t(i));
    EXPECT_DOUBLE_EQ(g.spheres[i].radius, m.vdw_radius_A[i]);
  }
}

TEST(Representation, SasAddsTheProbe) {
  Scene s = crambin(ReprType::Sas);
  s.representations[0].probe_radius_A = 1.4;
  SceneGeometry g = build_geometry(s);
  const Structure& m = *s.structures[0].data;
  for (size_t i = 0; i < m.atom_count(); ++i) EXPECT_NEAR(g.spheres[i].radius, m.vdw_radius_A[i] + 1.4, 1e-6);
  s.representations[0].probe_radius_A = -1;
  EXPECT_THROW(build_geometry(s), InputError);
}

TEST(Representation, SticksAreTwoHalfCylindersPerBond) {
  Scene s = crambin(ReprType::Sticks);
  GeometryStats st;
  SceneGeometry g = build_geometry(s, &st);
  ASSERT_TRUE(st.bonds_computed);
  ASSERT_GT(st.bonds, 300u);
  EXPECT_EQ(g.cylinders.size(), 2 * st.bonds);
  const Structure& m = *s.structures[0].data;
  EXPECT_EQ(g.spheres.size(), m.atom_count());  // joints (or isolated-atom markers)
  for (size_t k = 0; k + 1 < g.cylinders.size(); k += 2) {
    const CylinderPrim &a = g.cylinders[k], &b = g.cylinders[k + 1];
    EXPECT_EQ(a.p1, b.p0);                      // they meet at the bond midpoint
    EXPECT_FALSE(a.cap0 || a.cap1 || b.cap0 || b.cap1);  // closed by the joint spheres
    EXPECT_EQ(a.color, g.spheres[size_t(a.atom_id)].color);  // each half in its atom's color
    EXPECT_EQ(b.color, g.spheres[size_t(b.atom_id)].color);
    EXPECT_DOUBLE_EQ(a.radius, 0.2);
  }
}

TEST(Representation, BallAndStickBallsCoverStickEnds) {
  Scene s = crambin(ReprType::BallAndStick);
  s.representations[0].ball_scale = 0.05;  // tiny balls are clamped to the stick radius
  SceneGeometry g = build_geometry(s);
  for (const SpherePrim& b : g.spheres) EXPECT_GE(b.radius, s.representations[0].stick_radius_A);
}

TEST(Representation, SelectionAndEmptySelectionWarning) {
  Scene s = crambin(ReprType::Spacefill);
  s.representations[0].selection = "element S";
  SceneGeometry g = build_geometry(s);
  EXPECT_EQ(g.spheres.size(), 6u);  // crambin's six cysteine sulfurs
  s.representations[0].selection = "chain Z";
  GeometryStats st;
  g = build_geometry(s, &st);
  EXPECT_TRUE(g.empty());
  ASSERT_EQ(st.warnings.size(), 1u);
  EXPECT_NE(st.warnings[0].find("chain Z"), std::string::npos);
}

TEST(Representation, ColorSchemes) {
  Scene s = crambin(ReprType::Spacefill);
  const Structure& m = *s.structures[0].data;
  std::vector<uint8_t> all(m.atom_count(), 1);
  ColorSpec spec;
  spec.scheme = ColorScheme::Element;
  auto c = atom_colors(m, all, spec);
  for (size_t i = 0; i < m.atom_count(); ++i)
    if (m.element[i] == 8) {  // oxygen: CPK red
      EXPECT_GT(c[i].r, 0.5f);
      EXPECT_LT(c[i].g, 0.1f);
    }
  spec.scheme = ColorScheme::ResidueIndex;
  c = atom_colors(m, all, spec);
  EXPECT_GT(c.front().b, 0.9f);  // first residue blue
  EXPECT_GT(c.back().r, 0.9f);   // last residue red
  spec.scheme = ColorScheme::BFactor;
  c = atom_colors(m, all, spec);
  size_t lo = size_t(std::min_element(m.b_factor.begin(), m.b_factor.end()) - m.b_factor.begin());
  size_t hi = size_t(std::max_element(m.b_factor.begin(), m.b_factor.end()) - m.b_factor.begin());
  EXPECT_EQ(c[lo], spec.low);
  EXPECT_EQ(c[hi], spec.high);
  spec.scheme = ColorScheme::Uniform;
  spec.uniform = Rgb(0.25f, 0.5f, 0.75f);
  c = atom_colors(m, all, spec);
  EXPECT_TRUE(std::all_of(c.begin(), c.end(), [&](const Rgb& x) { return x == spec.uniform; }));
}

TEST(Representation, AtomIdsAreGlobalAcrossStructures) {
  Scene s = crambin(ReprType::Spacefill);
  s.structures.push_back(s.structures[0]);
  Representation r2 = s.representations[0];
  r2.structure = 1;
  s.representations.push_back(r2);
  SceneGeometry g = build_geometry(s);
  const int32_t n = int32_t(s.structures[0].data->atom_count());
  ASSERT_EQ(g.spheres.size(), size_t(2 * n));
  EXPECT_EQ(g.spheres[size_t(n)].atom_id, n);
}

TEST(Representation, AutoFramingFitsTheFrameSelection) {
  Scene s = crambin(ReprType::Spacefill);
  SceneGeometry g = build_geometry(s);
  Camera all = make_camera(s, g);
  s.camera.frame_selection = "resid 1-5";
  Camera part = make_camera(s, g);
  // Framing a few residues brings the camera closer to them than framing the protein.
  const Structure& m = *s.structures[0].data;
  Bounds3d pb;
  for (const SpherePrim& sp : g.spheres) {
    int seq = m.residues[m.residue[size_t(sp.atom_id)]].seq_num;
    if (seq >= 1 && seq <= 5) pb.add_sphere(sp.center, sp.radius);
  }
  ASSERT_FALSE(pb.empty());
  EXPECT_LT(length(part.eye() - pb.center()), 0.8 * length(all.eye() - g.bounds().center()));
  // Both look along the default view direction (0, 0, -1).
  EXPECT_NEAR(part.forward().z, -1.0, 1e-12);
  EXPECT_NEAR(all.forward().z, -1.0, 1e-12);
}

TEST(Representation, DefaultSceneIsEmbeddedCrambin) {
  Scene s = default_scene();
  ASSERT_TRUE(s.structures[0].data);
  EXPECT_EQ(s.structures[0].data->atom_count(), 327u);
  EXPECT_EQ(s.representations[0].type, ReprType::Spacefill);
  EXPECT_EQ(s.ao.method, AoMethod::Ray);
}

}  // namespace
}  // namespace ocular

namespace ocular {
namespace {

TEST(Representation, GaussianIsOneSurfaceOfAllSelectedAtoms) {
  Scene s = crambin(ReprType::Gaussian);
  s.representations[0].radius_scale = 0.8;
  s.representations[0].isovalue = 0.3;
  s.representations[0].grid_spacing_A = 0.5;
  s.representations[0].selection = "backbone";
  GeometryStats st;
  const SceneGeometry g = build_geometry(s, &st);
  EXPECT_TRUE(g.spheres.empty());
  EXPECT_TRUE(g.cylinders.empty());
  EXPECT_FALSE(st.bonds_computed);
  ASSERT_EQ(g.gaussian_surfaces.size(), 1u);
  const GaussianSurfacePrim& surf = g.gaussian_surfaces[0];
  const Structure& m = *s.structures[0].data;
  const std::vector<uint8_t> mask = evaluate_selection(m, "backbone");
  ASSERT_EQ(surf.atoms.size(), size_t(std::count(mask.begin(), mask.end(), uint8_t(1))));
  EXPECT_EQ(surf.isovalue, 0.3);
  EXPECT_EQ(surf.grid_spacing_A, 0.5);
  EXPECT_EQ(surf.cutoff_sigmas, 4.0);
  for (const GaussianAtom& a : surf.atoms) {
    ASSERT_TRUE(mask[size_t(a.atom_id)]);
    EXPECT_DOUBLE_EQ(a.alpha_A, 0.8 * m.vdw_radius_A[size_t(a.atom_id)]);
    EXPECT_EQ(a.center, m.position[size_t(a.atom_id)]);
  }
  // Bounds: the cutoff spheres.
  const Bounds3d b = g.bounds();
  for (const GaussianAtom& a : surf.atoms) {
    EXPECT_LE(b.lo.x, a.center.x - 4.0 * a.alpha_A + 1e-12);
    EXPECT_GE(b.hi.z, a.center.z + 4.0 * a.alpha_A - 1e-12);
  }
}

TEST(Representation, GaussianNonPositiveIsovalueIsAnEmptySurfaceStated) {
  Scene s = crambin(ReprType::Gaussian);
  s.representations[0].isovalue = 0.0;
  GeometryStats st;
  const SceneGeometry g = build_geometry(s, &st);
  EXPECT_TRUE(g.empty());
  ASSERT_EQ(st.warnings.size(), 1u);
  EXPECT_NE(st.warnings[0].find("surface is empty"), std::string::npos);
  s.representations[0].isovalue = std::nan("");
  EXPECT_THROW(build_geometry(s), InputError);
  s.representations[0].isovalue = 0.5;
  s.representations[0].grid_spacing_A = -1;
  EXPECT_THROW(build_geometry(s), InputError);
}

TEST(GaussianSurface, SingleAtomRadiusTruncationAndGridLayout) {
  EXPECT_NEAR(single_atom_isosurface_radius_A(1.5, 0.5), 1.5 * std::sqrt(2 * std::log(2.0)), 1e-15);
  EXPECT_EQ(single_atom_isosurface_radius_A(1.5, 1.0), 0.0);
  EXPECT_EQ(single_atom_isosurface_radius_A(1.5, 0.0), HUGE_VAL);
  EXPECT_NEAR(gaussian_truncation_error(4.0), std::exp(-8.0), 1e-18);
  GaussianSurfacePrim p;
  p.atoms.push_back({Vec3d{1e5, 0, 0}, 1.0, Rgb{1, 1, 1}, 0});
  p.grid_spacing_A = 0.5;
  const DensityGridLayout l = density_grid_layout(p, int64_t(1) << 31);
  // Cutoff sphere radius 4, one cell of padding on each side: [-4.5, 4.5] around the atom.
  EXPECT_DOUBLE_EQ(l.origin_A.x, 1e5 - 4.5);
  EXPECT_EQ(l.nx, 19);
  EXPECT_EQ(l.point_count(), 19 * 19 * 19);
  EXPECT_DOUBLE_EQ(l.point(18, 0, 0).x, 1e5 + 4.5);
  // Too fine a grid is refused up front, with the size it would need.
  p.grid_spacing_A = 1e-4;
  try {
    density_grid_layout(p, int64_t(1) << 31);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("grid at 0.0001 A spacing would need"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("GiB"), std::string::npos) << e.what();
  }
}

TEST(TriangleMesh, AreaOfATetrahedronAndOffsets) {
  TriangleMesh m;
  m.origin_A = {1e5, -1e5, 3};
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  m.indices = {0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3};
  // Three right triangles of area 1/2 and an equilateral one of side sqrt(2).
  EXPECT_NEAR(mesh_area_A2(m), 1.5 + std::sqrt(3.0) / 2, 1e-12);
  TriangleMesh empty;
  EXPECT_EQ(mesh_area_A2(empty), 0.0);
}

}  // namespace
}  // namespace ocular

namespace ocular {
namespace {

// The radius set of a representation reaches every primitive: ProtOr radii (FreeSASA's)
// instead of the element table, a radius file, and one error naming an unreadable file.
TEST(Representation, RadiiSetsReachThePrimitives) {
  Scene s = crambin(ReprType::Spacefill);
  const Structure& m = *s.structures[0].data;
  s.representations[0].radii = "protor";
  const SceneGeometry g = build_geometry(s);
  const AtomRadii protor = assign_protor_radii(m);
  ASSERT_EQ(g.spheres.size(), m.atom_count());
  size_t differ = 0;
  for (size_t i = 0; i < m.atom_count(); ++i) {
    EXPECT_EQ(g.spheres[i].radius, protor.radius_A[i]);
    differ += protor.radius_A[i] != double(m.vdw_radius_A[i]);
  }
  EXPECT_GT(differ, m.atom_count() / 2);  // ProtOr is not the element table

  const std::string dir = test::make_temp_dir("representation_radii");
  {
    std::ofstream f(dir + "/radii.txt");
    f << "* CA 3.0\n* N 1.0\n* C 1.0\n* O 1.0\n* CB 1.0\n";
  }
  s.representations[0].radii = dir + "/radii.txt";
  s.representations[0].selection = "name CA";
  const SceneGeometry h = build_geometry(s);
  ASSERT_FALSE(h.spheres.empty());
  for (const SpherePrim& p : h.spheres) EXPECT_EQ(p.radius, 3.0);

  s.representations[0].radii = "no-such-radii.txt";
  try {
    build_geometry(s);
    ADD_FAILURE() << "a missing radius file must be refused";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no-such-radii.txt"), std::string::npos) << e.what();
  }
}

}  // namespace

// GroEL has 14 chains (21 with GroES), a capsid 60 and more: no two chains share a color,
// and neighbours in the file differ clearly (OKLab-free check: linear RGB distance).
TEST(Representation, ChainColorsDoNotRepeat) {
  std::vector<Rgb> c;
  for (size_t i = 0; i < 120; ++i) c.push_back(chain_color(i));
  auto dist = [](const Rgb& a, const Rgb& b) {
    return std::sqrt(double((a.r - b.r) * (a.r - b.r) + (a.g - b.g) * (a.g - b.g) + (a.b - b.b) * (a.b - b.b)));
  };
  double closest = 1e9;
  for (size_t i = 0; i < c.size(); ++i)
    for (size_t j = i + 1; j < c.size(); ++j) closest = std::min(closest, dist(c[i], c[j]));
  EXPECT_GT(closest, 1e-3);
  for (size_t i = 0; i + 1 < c.size(); ++i) EXPECT_GT(dist(c[i], c[i + 1]), 0.05) << i;
  for (const Rgb& k : c) EXPECT_TRUE(k.r >= 0 && k.r <= 1 && k.g >= 0 && k.g <= 1 && k.b >= 0 && k.b <= 1);
}

}  // namespace ocular
