// The sparse OpenVDB density grid against the analytic truncated sum (written here
// independently), its memory against a dense grid, the atomic .vdb writer, and the
// volumeToMesh isosurface of one atom against the sphere of radius alpha sqrt(-2 ln I).
#include <gtest/gtest.h>
#include <openvdb/io/File.h>

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "common/base/error.h"
#include "common/chem/structure_io.h"
#include "cpu_ref/grids/vdb_density.h"
#include "tests/support/test_paths.h"

namespace ocular {
namespace {

namespace fs = std::filesystem;

double analytic(const GaussianSurfacePrim& s, const Vec3d& p, bool* inside_some_cutoff) {
  double sum = 0;
  *inside_some_cutoff = false;
  for (const GaussianAtom& a : s.atoms) {
    const double r = length(p - a.center);
    if (r <= s.cutoff_sigmas * a.alpha_A) {
      sum += std::exp(-r * r / (2 * a.alpha_A * a.alpha_A));
      *inside_some_cutoff = true;
    }
  }
  return sum;
}

// Distance from p to the nearest cutoff sphere (to skip voxels on a cutoff within rounding).
double cutoff_margin(const GaussianSurfacePrim& s, const Vec3d& p) {
  double m = HUGE_VAL;
  for (const GaussianAtom& a : s.atoms) m = std::min(m, std::fabs(length(p - a.center) - s.cutoff_sigmas * a.alpha_A));
  return m;
}

GaussianSurfacePrim protein(const std::string& name, double spacing) {
  const Structure st = load_structure(test::scenes_dir() + "/structures/" + name);
  GaussianSurfacePrim g;
  g.isovalue = 0.5;
  g.grid_spacing_A = spacing;
  for (size_t i = 0; i < st.atom_count(); ++i)
    g.atoms.push_back({st.position[i], double(st.vdw_radius_A[i]), Rgb(0.5f, 0.5f, 0.5f), int32_t(i)});
  return g;
}

GaussianSurfacePrim one_atom(const Vec3d& c, double alpha, double iso, double spacing) {
  GaussianSurfacePrim g;
  g.atoms.push_back({c, alpha, Rgb(0.1f, 0.8f, 0.2f), 5});
  g.isovalue = iso;
  g.grid_spacing_A = spacing;
  return g;
}

TEST(VdbDensity, ValuesAreTheAnalyticSumAtVoxelPositions) {
  GaussianSurfacePrim s;
  s.atoms = {{{0.1, 0.2, -0.3}, 1.2, Rgb(1, 0, 0), 0},
             {{1.9, -0.4, 0.5}, 0.8, Rgb(0, 1, 0), 1},
             {{-0.7, 1.6, 1.1}, 1.5, Rgb(0, 0, 1), 2}};
  s.grid_spacing_A = 0.4;
  s.cutoff_sigmas = 3.0;
  const VdbDensity d = compute_density_vdb(s);
  const DensityGridLayout& L = d.layout;
  ASSERT_GT(L.point_count(), 1000);
  auto acc = d.grid->getConstAccessor();
  int64_t on = 0, off = 0, on_cutoff = 0;
  for (int64_t k = 0; k < L.nz; ++k)
    for (int64_t j = 0; j < L.ny; ++j)
      for (int64_t i = 0; i < L.nx; ++i) {
        const Vec3d p = L.point(i, j, k);
        const openvdb::Coord c{int(i), int(j), int(k)};
        const openvdb::Vec3d w = d.grid->indexToWorld(c);
        ASSERT_NEAR(w.x(), p.x, 1e-12);
        ASSERT_NEAR(w.y(), p.y, 1e-12);
        ASSERT_NEAR(w.z(), p.z, 1e-12);
        if (cutoff_margin(s, p) < 1e-9) {  // on a cutoff sphere (grid-aligned): either state
          ++on_cutoff;
          continue;
        }
        bool inside;
        const double expect = analytic(s, p, &inside);
        ASSERT_EQ(acc.isValueOn(c), inside) << i << "," << j << "," << k;
        if (inside) {
          ++on;
          ASSERT_NEAR(acc.getValue(c), expect, 1.2e-7 * expect) << i << "," << j << "," << k;
        } else {
          ++off;
          ASSERT_EQ(acc.getValue(c), 0.0f);
        }
      }
  EXPECT_GT(on, 1000);
  EXPECT_GT(off, 1000);  // the corners of the box lie beyond every cutoff
  EXPECT_GE(d.active_voxels, uint64_t(on));
  EXPECT_LE(d.active_voxels, uint64_t(on + on_cutoff));
  EXPECT_EQ(d.dense_bytes, uint64_t(L.point_count()) * 4);
}

TEST(VdbDensity, ProteinGridIsSparserThanDense) {
  for (const double h : {0.5, 1.0}) {
    const GaussianSurfacePrim s = protein("1crn.pdb", h);
    const VdbDensity d = compute_density_vdb(s);
    std::printf("1CRN H = %.2f A: %lld x %lld x %lld, VDB %.2f MiB (%llu active voxels) vs dense %.2f MiB, %.3f s\n", h,
                (long long)d.layout.nx, (long long)d.layout.ny, (long long)d.layout.nz, d.vdb_bytes / 1048576.0,
                (unsigned long long)d.active_voxels, d.dense_bytes / 1048576.0, d.seconds);
    // At 1 A the whole 1CRN grid has only 67k points: the VDB's fixed cost (its internal
    // nodes) is larger than the dense array (0.50 vs 0.26 MiB, measured); at 0.5 A it wins.
    if (h == 0.5) {
      EXPECT_LT(d.vdb_bytes, d.dense_bytes);
    }
    EXPECT_LT(d.active_voxels, uint64_t(d.layout.point_count()));
    // Spot checks against the analytic sum.
    auto acc = d.grid->getConstAccessor();
    for (int64_t q = 0; q < 200; ++q) {
      const int64_t i = (q * 7919) % d.layout.nx, j = (q * 104729) % d.layout.ny, k = (q * 1299709) % d.layout.nz;
      const Vec3d p = d.layout.point(i, j, k);
      if (cutoff_margin(s, p) < 1e-9) continue;
      bool inside;
      const double expect = analytic(s, p, &inside);
      const openvdb::Coord c{int(i), int(j), int(k)};
      ASSERT_EQ(acc.isValueOn(c), inside);
      ASSERT_NEAR(acc.getValue(c), expect, 1.2e-7 * expect + 1e-12);
    }
  }
}

TEST(VdbDensity, RefusesAbsurdGridsUpFront) {
  GaussianSurfacePrim s = protein("1crn.pdb", 0.001);
  try {
    compute_density_vdb(s);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("GiB"), std::string::npos) << e.what();
  }
  s.grid_spacing_A = 0;
  EXPECT_THROW(compute_density_vdb(s), InputError);
}

TEST(VdbDensity, WritesAReadableFileAtomically) {
  const std::string dir = test::make_temp_dir("vdb_density");
  const GaussianSurfacePrim s = one_atom({1, 2, 3}, 1.0, 0.5, 0.25);
  const VdbDensity d = compute_density_vdb(s);
  const std::string path = dir + "/density.vdb";
  write_density_vdb(*d.grid, path);
  ASSERT_TRUE(fs::exists(path));
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);  // no temporary left
  openvdb::io::File f(path);
  f.open();
  openvdb::GridBase::Ptr base = f.readGrid("density");
  f.close();
  openvdb::FloatGrid::Ptr g = openvdb::gridPtrCast<openvdb::FloatGrid>(base);
  ASSERT_TRUE(g);
  EXPECT_EQ(g->activeVoxelCount(), d.grid->activeVoxelCount());
  const openvdb::Coord c = g->transform().worldToIndexCellCentered(openvdb::Vec3d(1, 2, 3));
  EXPECT_EQ(g->getConstAccessor().getValue(c), d.grid->getConstAccessor().getValue(c));
  EXPECT_NEAR(g->getConstAccessor().getValue(c), 1.0, 0.05);
  EXPECT_NEAR(g->voxelSize().x(), 0.25, 1e-15);
  // A folder that does not exist: InputError, nothing written.
  const std::string bad = dir + "/missing/density.vdb";
  EXPECT_THROW(write_density_vdb(*d.grid, bad), InputError);
  EXPECT_FALSE(fs::exists(dir + "/missing"));
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
  fs::remove_all(dir);
}

struct MeshCheck {
  double area = 0, volume = 0, worst_normal = 1;
  bool winding_ok = true;
};

MeshCheck check_sphere_mesh(const TriangleMesh& m, const Vec3d& c) {
  MeshCheck r;
  for (size_t t = 0; t < m.triangle_count(); ++t) {
    const Vec3d a = m.world_position(m.indices[3 * t]) - c, b = m.world_position(m.indices[3 * t + 1]) - c,
                d = m.world_position(m.indices[3 * t + 2]) - c;
    const Vec3d n = cross(b - a, d - a);
    r.area += 0.5 * length(n);
    r.volume += dot(a, cross(b, d)) / 6.0;
    if (dot(n, (a + b + d)) <= 0) r.winding_ok = false;
  }
  for (size_t v = 0; v < m.vertex_count(); ++v) {
    const Vec3d radial = normalize(m.world_position(v) - c);
    const Vec3d n{m.normals[v].x, m.normals[v].y, m.normals[v].z};
    r.worst_normal = std::min(r.worst_normal, dot(n, radial));
  }
  return r;
}

TEST(VdbDensity, SingleAtomMeshConvergesToTheSphere) {
  const double alpha = 1.5, iso = 0.5;
  const double R = alpha * std::sqrt(-2 * std::log(iso));
  const double exact = 4 * M_PI * R * R;
  for (const Vec3d c : {Vec3d{0.3, 0.1, -0.2}, Vec3d{1e5, -2e4, 3e4}}) {
    double prev_err = HUGE_VAL;
    for (const int div : {5, 10, 20}) {
      const GaussianSurfacePrim s = one_atom(c, alpha, iso, R / div);
      const TriangleMesh m = gaussian_mesh_vdb(s);
      ASSERT_GT(m.triangle_count(), 50u);
      ASSERT_EQ(m.normals.size(), m.vertex_count());
      ASSERT_EQ(m.atom_ids.size(), m.vertex_count());
      const MeshCheck k = check_sphere_mesh(m, c);
      const double err = std::fabs(k.area - exact) / exact;
      std::printf("one atom at (%g, %g, %g), H = R/%d: %zu triangles, area %.5f vs 4 pi R^2 %.5f (rel. error %.3g), "
                  "volume %.5f vs %.5f\n",
                  c.x, c.y, c.z, div, m.triangle_count(), k.area, exact, err, k.volume, 4 * M_PI * R * R * R / 3);
      if (div == 5) {
        EXPECT_LT(err, 0.03);
      }
      EXPECT_LT(err, prev_err);
      prev_err = err;
      EXPECT_TRUE(k.winding_ok);           // counterclockwise seen from outside
      EXPECT_GT(k.volume, 0);
      EXPECT_GT(k.worst_normal, 0.9999);   // analytic normals: radial and outward
      EXPECT_EQ(m.atom_ids[0], 5);
      EXPECT_NEAR(m.colors[0].g, 0.8f, 1e-6);
    }
  }
}

TEST(VdbDensity, EmptySurfacesGiveEmptyMeshes) {
  EXPECT_EQ(gaussian_mesh_vdb(one_atom({0, 0, 0}, 1.0, 1.2, 0.25)).triangle_count(), 0u);  // isovalue > max D
  GaussianSurfacePrim none;
  EXPECT_EQ(gaussian_mesh_vdb(none).triangle_count(), 0u);
  EXPECT_EQ(compute_density_vdb(none).active_voxels, 0u);
}

}  // namespace
}  // namespace ocular
