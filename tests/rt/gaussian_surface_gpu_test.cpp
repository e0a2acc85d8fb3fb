// The rt backend's Gaussian surface (gpu/compute/gaussian_density.h, gpu/compute/marching_cubes.h,
// gpu/compute/gaussian_surface_mesher.h) on PoCL in CI: the density map against a direct CPU
// double-precision sum, thread coarsening and a 1e5 A offset leaving it unchanged, the
// single-atom surface against its closed form (area 4 pi R^2, vertices on the sphere,
// outward normals, closed), empty surfaces. Skips without OpenCL unless OCULAR_REQUIRE_GPU=1.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <utility>

#include "common/scene/default_scene.h"
#include "common/base/error.h"
#include "common/scene/representation.h"
#include "common/base/triangle_mesh.h"
#include "gpu/compute/cl_context.h"
#include "gpu/compute/gaussian_density.h"
#include "gpu/compute/gaussian_surface_mesher.h"
#include "tests/support/cl_test_support.h"
#include "tests/support/gpu_test_support.h"
#include "tests/support/test_paths.h"

using namespace ocular;
using namespace ocular::rt;

namespace {

const double kPi = 3.14159265358979323846;


ClContext& cl() { return test::shared_cl_context(); }

GaussianSurfacePrim crambin_surface(double spacing) {
  Scene s = scene_for_structure(test::scenes_dir() + "/structures/1crn.pdb", ReprType::Gaussian);
  load_scene_structures(s);
  s.representations[0].grid_spacing_A = spacing;
  SceneGeometry g = build_geometry(s);
  return g.gaussian_surfaces.at(0);
}

// Direct double-precision sum at grid point (i, j, k), and the part of it from terms
// within float rounding of the cutoff (where float and double may disagree on keeping it).
std::pair<double, double> cpu_density(const GaussianSurfacePrim& s, const DensityGridLayout& L, int64_t i, int64_t j,
                                      int64_t k) {
  const Vec3d p = L.point(i, j, k);
  const double half_cut2 = 0.5 * s.cutoff_sigmas * s.cutoff_sigmas;
  double d = 0, ambiguous = 0;
  for (const GaussianAtom& a : s.atoms) {
    const Vec3d r = p - a.center;
    const double t = dot(r, r) / (2 * a.alpha_A * a.alpha_A);
    if (std::fabs(t - half_cut2) < 1e-4 * half_cut2) ambiguous += std::exp(-t);
    if (t <= half_cut2) d += std::exp(-t);
  }
  return {d, ambiguous};
}

// Max relative error of the device density against the CPU sum over every `stride`-th point.
double max_relative_error(const GaussianSurfacePrim& s, const DensityGridHost& h, int64_t stride, size_t* checked) {
  const DensityGridLayout& L = h.layout;
  double worst = 0;
  *checked = 0;
  for (int64_t n = 0; n < L.point_count(); n += stride) {
    const int64_t i = n % L.nx, j = (n / L.nx) % L.ny, k = n / (L.nx * L.ny);
    const auto [d, amb] = cpu_density(s, L, i, j, k);
    const double err = std::fabs(double(h.density[size_t(n)]) - d);
    if (amb > 0 && err <= amb) continue;  // a term at the cutoff kept by one and not the other
    const double rel = (err - amb) / std::max(d, 1e-6);
    worst = std::max(worst, rel);
    ++*checked;
  }
  return worst;
}

GaussianSurfacePrim single_atom(double alpha, double iso, double spacing, Vec3d c = {0.3, -0.2, 0.1}) {
  GaussianSurfacePrim s;
  s.atoms.push_back({c, alpha, Rgb(0.2f, 0.5f, 0.8f), 42});
  s.isovalue = iso;
  s.grid_spacing_A = spacing;
  return s;
}

TEST(GaussianDensityGpu, MatchesCpuDoubleSumOnCrambin) {
  REQUIRE_CL();
  const GaussianSurfacePrim s = crambin_surface(1.0);
  GaussianDensity dens(cl());
  dens.compute(s);
  const DensityGridHost h = dens.read_back();
  ASSERT_GT(h.layout.point_count(), 10000);
  size_t checked = 0;
  const double rel = max_relative_error(s, h, 7, &checked);
  EXPECT_GT(checked, size_t(h.layout.point_count() / 8));
  EXPECT_LT(rel, 2e-5) << "max relative error over " << checked << " points";
  // The attribute volumes: every point a term reaches names an atom of the surface.
  size_t named = 0;
  for (size_t n = 0; n < h.density.size(); ++n) {
    ASSERT_EQ(h.density[n] > 0, h.atom_index[n] >= 0) << n;
    if (h.atom_index[n] >= 0) {
      ASSERT_LT(size_t(h.atom_index[n]), s.atoms.size());
      ++named;
    }
  }
  EXPECT_GT(named, h.density.size() / 4);
}

TEST(GaussianDensityGpu, CoarseningDoesNotChangeTheResult) {
  REQUIRE_CL();
  const GaussianSurfacePrim s = crambin_surface(1.3);  // nx not a multiple of 8 or 16
  GaussianDensity dens(cl());
  GaussianDensityOptions o;
  o.coarsening = 1;
  dens.compute(s, o);
  const DensityGridHost ref = dens.read_back();
  for (int c : {2, 4, 8, 16}) {
    o.coarsening = c;
    dens.compute(s, o);
    const DensityGridHost h = dens.read_back();
    ASSERT_EQ(h.density.size(), ref.density.size());
    size_t diff = 0;
    for (size_t n = 0; n < h.density.size(); ++n)
      if (h.density[n] != ref.density[n] || h.atom_index[n] != ref.atom_index[n] ||
          h.color_srgb8[n] != ref.color_srgb8[n])
        ++diff;
    EXPECT_EQ(diff, 0u) << "coarsening " << c;
  }
  o.coarsening = 3;
  EXPECT_THROW(dens.compute(s, o), InputError);
}

TEST(GaussianDensityGpu, OffsetBy1e5KeepsTheDensity) {
  REQUIRE_CL();
  const GaussianSurfacePrim s = crambin_surface(1.0);
  GaussianSurfacePrim far = s;
  const Vec3d off{1e5, -1e5, 1e5};
  for (GaussianAtom& a : far.atoms) a.center = a.center + off;
  GaussianDensity dens(cl());
  dens.compute(s);
  const DensityGridHost a = dens.read_back();
  dens.compute(far);
  const DensityGridHost b = dens.read_back();
  ASSERT_EQ(a.layout.nx, b.layout.nx);
  ASSERT_EQ(a.layout.ny, b.layout.ny);
  ASSERT_EQ(a.layout.nz, b.layout.nz);
  double worst = 0;
  for (size_t n = 0; n < a.density.size(); ++n)
    worst = std::max(worst, std::fabs(double(a.density[n]) - double(b.density[n])) / std::max(1e-3, double(a.density[n])));
  // Relative positions differ by the double rounding of 1e5 + x (~1e-11 A): the float
  // inputs are the same up to one ulp, so the density is the same to float rounding.
  EXPECT_LT(worst, 1e-5);
  size_t checked = 0;
  EXPECT_LT(max_relative_error(far, b, 31, &checked), 2e-5);
}

TEST(GaussianDensityGpu, TooLargeGridIsRefusedUpFront) {
  REQUIRE_CL();
  GaussianSurfacePrim s = single_atom(1.5, 0.5, 1e-3);
  GaussianDensity dens(cl());
  try {
    dens.compute(s);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("GiB"), std::string::npos) << e.what();
  }
}

struct SphereCheck {
  double area = 0, max_radial_error = 0, min_normal_dot = 1;
  size_t triangles = 0, boundary_edges = 0, nonmanifold_edges = 0;
  long euler = 0;
};

SphereCheck check_single_atom(double alpha, double iso, double spacing, Vec3d c = {0.3, -0.2, 0.1}) {
  GaussianSurfaceMesher m(cl());
  const GaussianSurfaceMesh r = m.build(single_atom(alpha, iso, spacing, c));
  SphereCheck k;
  const TriangleMesh& mesh = r.mesh;
  k.area = mesh_area_A2(mesh);
  k.triangles = mesh.triangle_count();
  const double R = single_atom_isosurface_radius_A(alpha, iso);
  for (size_t v = 0; v < mesh.vertex_count(); ++v) {
    const Vec3d p = mesh.world_position(v) - c;
    k.max_radial_error = std::max(k.max_radial_error, std::fabs(length(p) - R));
    const Vec3d n{mesh.normals[v].x, mesh.normals[v].y, mesh.normals[v].z};
    k.min_normal_dot = std::min(k.min_normal_dot, dot(n, normalize(p)));
  }
  // Closedness: every undirected edge in exactly two triangles, once in each direction.
  std::map<std::pair<uint32_t, uint32_t>, int> directed;
  for (size_t t = 0; t < mesh.triangle_count(); ++t)
    for (int e = 0; e < 3; ++e) ++directed[{mesh.indices[3 * t + e], mesh.indices[3 * t + (e + 1) % 3]}];
  size_t undirected = 0;
  for (const auto& [e, n] : directed) {
    const auto it = directed.find({e.second, e.first});
    if (n != 1 || it == directed.end() || it->second != 1) ++k.nonmanifold_edges;
    if (it == directed.end()) ++k.boundary_edges;
    if (e.first < e.second || it == directed.end()) ++undirected;
  }
  k.euler = long(mesh.vertex_count()) - long(undirected) + long(mesh.triangle_count());
  // Triangle orientation: counterclockwise from outside means the face normal points out.
  for (size_t t = 0; t < mesh.triangle_count(); ++t) {
    const Vec3d a = mesh.world_position(mesh.indices[3 * t]), b = mesh.world_position(mesh.indices[3 * t + 1]),
                cc = mesh.world_position(mesh.indices[3 * t + 2]);
    const Vec3d fn = cross(b - a, cc - a);
    if (length(fn) > 1e-9) k.min_normal_dot = std::min(k.min_normal_dot, dot(normalize(fn), normalize((a + b + cc) / 3.0 - c)));
  }
  return k;
}

TEST(GaussianSurfaceGpu, SingleAtomIsASphereOfTheClosedFormRadius) {
  REQUIRE_CL();
  const double alpha = 1.7, iso = 0.5, R = single_atom_isosurface_radius_A(alpha, iso);
  double prev_err = 1e9;
  for (double h : {R / 5, R / 10, R / 20}) {
    const SphereCheck k = check_single_atom(alpha, iso, h);
    const double exact = 4 * kPi * R * R, rel = std::fabs(k.area - exact) / exact;
    SCOPED_TRACE("H = " + std::to_string(h));
    EXPECT_LT(rel, h == R / 5 ? 0.03 : 0.01) << "area " << k.area << " vs " << exact;
    EXPECT_LT(rel, prev_err) << "the area error must shrink as H halves";
    prev_err = rel;
    EXPECT_LT(k.max_radial_error, 0.25 * h * h / R + 1e-3) << "vertices off the sphere";
    EXPECT_GT(k.min_normal_dot, 0.9) << "normals must point outward";
    EXPECT_EQ(k.boundary_edges, 0u);
    EXPECT_EQ(k.nonmanifold_edges, 0u);
    EXPECT_EQ(k.euler, 2) << "a sphere";
  }
}

TEST(GaussianSurfaceGpu, FarFromTheOriginTheMeshIsTheSame) {
  REQUIRE_CL();
  const SphereCheck near = check_single_atom(1.5, 0.5, 0.3);
  const SphereCheck far = check_single_atom(1.5, 0.5, 0.3, {1e5 + 0.3, -1e5 - 0.2, 1e5 + 0.1});
  EXPECT_EQ(near.triangles, far.triangles);
  EXPECT_NEAR(near.area, far.area, 1e-4 * near.area);
  EXPECT_LT(far.max_radial_error, 0.25 * 0.3 * 0.3 / 1.5 + 1e-3);
}

TEST(GaussianSurfaceGpu, ColorsAndAtomIdsComeFromTheAtoms) {
  REQUIRE_CL();
  GaussianSurfacePrim s = single_atom(1.5, 0.5, 0.5);
  GaussianSurfacePrim two = s;
  two.atoms.push_back({{4.0, 0, 0}, 1.5, Rgb(0.9f, 0.1f, 0.0f), 7});
  GaussianSurfaceMesher m(cl());
  const GaussianSurfaceMesh r = m.build(two);
  ASSERT_GT(r.mesh.vertex_count(), 0u);
  ASSERT_EQ(r.mesh.colors.size(), r.mesh.vertex_count());
  ASSERT_EQ(r.mesh.atom_ids.size(), r.mesh.vertex_count());
  size_t far_left = 0;
  for (size_t v = 0; v < r.mesh.vertex_count(); ++v) {
    const Vec3d p = r.mesh.world_position(v);
    const int32_t id = r.mesh.atom_ids[v];
    ASSERT_TRUE(id == 42 || id == 7);
    if (p.x < -0.5) {  // well inside atom 42's half
      ++far_left;
      EXPECT_EQ(id, 42);
      // The color is the density-weighted blend (8-bit sRGB volume, interpolated).
      double w[2], sum = 0;
      for (int a = 0; a < 2; ++a) {
        const Vec3d r = p - two.atoms[size_t(a)].center;
        w[a] = std::exp(-dot(r, r) / (2 * 1.5 * 1.5));
        sum += w[a];
      }
      EXPECT_NEAR(r.mesh.colors[v].r, (w[0] * 0.2 + w[1] * 0.9) / sum, 0.005);
      EXPECT_NEAR(r.mesh.colors[v].b, (w[0] * 0.8 + w[1] * 0.0) / sum, 0.005);
    }
    if (p.x > 4.5) {
      EXPECT_EQ(id, 7);
    }
  }
  EXPECT_GT(far_left, 10u);
}

TEST(GaussianSurfaceGpu, EmptySurfacesGiveNoTrianglesAndNoError) {
  REQUIRE_CL();
  GaussianSurfaceMesher m(cl());
  EXPECT_EQ(m.build(single_atom(1.5, 1.5, 0.5)).mesh.triangle_count(), 0u);   // above max D = 1
  EXPECT_EQ(m.build(single_atom(1.5, -0.5, 0.5)).mesh.triangle_count(), 0u);  // D > isovalue everywhere
  EXPECT_EQ(m.build(GaussianSurfacePrim{}).mesh.triangle_count(), 0u);        // no atoms
  // Crambin at an isovalue above its maximum density.
  GaussianSurfacePrim s = crambin_surface(1.0);
  s.isovalue = 50;
  const GaussianSurfaceMesh r = m.build(s);
  EXPECT_EQ(r.mesh.triangle_count(), 0u);
  EXPECT_GT(r.stats.mc.cubes, 0u);
  EXPECT_EQ(r.stats.mc.active_cubes, 0u);
}

TEST(GaussianSurfaceGpu, CrambinMeshIsClosedAndWeldingKeepsTheArea) {
  REQUIRE_CL();
  const GaussianSurfacePrim s = crambin_surface(1.0);
  GaussianSurfaceMesher m(cl());
  const GaussianSurfaceMesh welded = m.build(s);
  GaussianMeshOptions o;
  o.weld_vertices = false;
  const GaussianSurfaceMesh soup = m.build(s, o);
  ASSERT_GT(welded.mesh.triangle_count(), 1000u);
  EXPECT_EQ(welded.mesh.triangle_count(), soup.mesh.triangle_count());
  EXPECT_EQ(soup.mesh.vertex_count(), 3 * soup.mesh.triangle_count());
  EXPECT_LT(welded.mesh.vertex_count(), soup.mesh.vertex_count() / 4);
  EXPECT_DOUBLE_EQ(mesh_area_A2(welded.mesh), mesh_area_A2(soup.mesh));
  std::map<std::pair<uint32_t, uint32_t>, int> directed;
  const TriangleMesh& mesh = welded.mesh;
  for (size_t t = 0; t < mesh.triangle_count(); ++t)
    for (int e = 0; e < 3; ++e) ++directed[{mesh.indices[3 * t + e], mesh.indices[3 * t + (e + 1) % 3]}];
  size_t bad = 0;
  for (const auto& [e, n] : directed) {
    const auto it = directed.find({e.second, e.first});
    if (n != 1 || it == directed.end() || it->second != 1) ++bad;
  }
  EXPECT_EQ(bad, 0u) << "every edge in two triangles, once in each direction";
}

}  // namespace
