#include "cpu_ref/grids/vdb_density.h"
#include "common/base/timer.h"

#include <openvdb/io/File.h>
#include <openvdb/tools/VolumeToMesh.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_sort.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <utility>
#include <vector>

#include "common/base/atomic_file.h"
#include "common/base/error.h"
#include "cpu_ref/exact/gaussian_implicit.h"

namespace ocular {

namespace {

using Leaf = openvdb::FloatTree::LeafNodeType;
constexpr int kLeafDim = int(Leaf::DIM);  // 8


void check_atoms(const GaussianSurfacePrim& s) {
  if (!(s.cutoff_sigmas > 0) || !std::isfinite(s.cutoff_sigmas))
    throw InputError("Gaussian surface: cutoff_sigmas must be a positive number");
  for (const GaussianAtom& a : s.atoms)
    if (!(a.alpha_A > 0) || !std::isfinite(a.alpha_A) || !is_finite(a.center))
      throw InputError("Gaussian surface: atom " + std::to_string(a.atom_id) +
                       " has a non-finite position or a Gaussian width that is not positive");
}

openvdb::math::Transform::Ptr layout_transform(double h, const Vec3d& translation) {
  openvdb::math::Transform::Ptr xf = openvdb::math::Transform::createLinearTransform(h);
  xf->postTranslate(openvdb::Vec3d(translation.x, translation.y, translation.z));
  return xf;
}

}  // namespace

VdbDensity compute_density_vdb(const GaussianSurfacePrim& s, int64_t max_points) {
  const auto t0 = std::chrono::steady_clock::now();
  openvdb::initialize();
  check_atoms(s);
  VdbDensity out;
  out.layout = density_grid_layout(s, max_points);  // refuses absurd sizes before allocating
  const DensityGridLayout& L = out.layout;
  const double h = L.spacing_A;
  out.grid = openvdb::FloatGrid::create(0.0f);
  out.grid->setName("density");
  out.grid->setGridClass(openvdb::GRID_FOG_VOLUME);
  out.grid->setTransform(layout_transform(h, L.origin_A));
  out.grid->insertMeta("isovalue", openvdb::DoubleMetadata(s.isovalue));
  out.grid->insertMeta("cutoff_sigmas", openvdb::DoubleMetadata(s.cutoff_sigmas));
  out.grid->insertMeta("spacing_A", openvdb::DoubleMetadata(h));
  out.dense_bytes = uint64_t(L.point_count()) * 4;
  if (L.point_count() == 0) {
    out.vdb_bytes = out.grid->memUsage();
    out.seconds = seconds_since(t0);
    return out;
  }

  // (leaf, atom) pairs: every leaf (8^3 voxels) that the index box of an atom's cutoff
  // sphere touches. Sorted by leaf, then atom: each leaf sums its atoms in index order.
  const int64_t n[3] = {L.nx, L.ny, L.nz};
  const int64_t lx = (L.nx + kLeafDim - 1) / kLeafDim, ly = (L.ny + kLeafDim - 1) / kLeafDim;
  struct Range { int64_t lo[3], hi[3]; };
  std::vector<Range> range(s.atoms.size());
  std::vector<std::pair<uint64_t, uint32_t>> pairs;
  for (size_t a = 0; a < s.atoms.size(); ++a) {
    const GaussianAtom& at = s.atoms[a];
    const double rc = s.cutoff_sigmas * at.alpha_A;
    Range& r = range[a];
    bool any = true;
    for (int ax = 0; ax < 3; ++ax) {
      r.lo[ax] = std::max<int64_t>(0, int64_t(std::ceil((at.center[ax] - rc - L.origin_A[ax]) / h)));
      r.hi[ax] = std::min<int64_t>(n[ax] - 1, int64_t(std::floor((at.center[ax] + rc - L.origin_A[ax]) / h)));
      any = any && r.lo[ax] <= r.hi[ax];
    }
    if (!any) continue;
    for (int64_t k = r.lo[2] / kLeafDim; k <= r.hi[2] / kLeafDim; ++k)
      for (int64_t j = r.lo[1] / kLeafDim; j <= r.hi[1] / kLeafDim; ++j)
        for (int64_t i = r.lo[0] / kLeafDim; i <= r.hi[0] / kLeafDim; ++i)
          pairs.emplace_back(uint64_t((k * ly + j) * lx + i), uint32_t(a));
  }
  tbb::parallel_sort(pairs.begin(), pairs.end());
  std::vector<size_t> group_begin;
  for (size_t p = 0; p < pairs.size(); ++p)
    if (p == 0 || pairs[p].first != pairs[p - 1].first) group_begin.push_back(p);
  group_begin.push_back(pairs.size());
  const size_t groups = group_begin.size() - 1;

  std::vector<Leaf*> leaves(groups, nullptr);
  tbb::parallel_for(size_t(0), groups, [&](size_t g) {
    const uint64_t key = pairs[group_begin[g]].first;
    const int64_t li = int64_t(key % uint64_t(lx)), lj = int64_t((key / uint64_t(lx)) % uint64_t(ly)),
                  lk = int64_t(key / uint64_t(lx * ly));
    const int64_t base[3] = {li * kLeafDim, lj * kLeafDim, lk * kLeafDim};
    double acc[kLeafDim][kLeafDim][kLeafDim] = {};
    bool on[kLeafDim][kLeafDim][kLeafDim] = {};
    bool any = false;
    double d2[3][kLeafDim], ex[3][kLeafDim];
    for (size_t p = group_begin[g]; p < group_begin[g + 1]; ++p) {
      const uint32_t a = pairs[p].second;
      const GaussianAtom& at = s.atoms[a];
      const double rc = s.cutoff_sigmas * at.alpha_A, rc2 = rc * rc, k2 = 0.5 / (at.alpha_A * at.alpha_A);
      int lo[3], hi[3];
      for (int ax = 0; ax < 3; ++ax) {
        lo[ax] = int(std::max<int64_t>(range[a].lo[ax], base[ax]) - base[ax]);
        hi[ax] = int(std::min<int64_t>(range[a].hi[ax], base[ax] + kLeafDim - 1) - base[ax]);
        for (int v = lo[ax]; v <= hi[ax]; ++v) {
          const double x = L.origin_A[ax] + double(base[ax] + v) * h - at.center[ax];
          d2[ax][v] = x * x;
          ex[ax][v] = std::exp(-k2 * x * x);
        }
      }
      for (int i = lo[0]; i <= hi[0]; ++i)
        for (int j = lo[1]; j <= hi[1]; ++j) {
          const double dij = d2[0][i] + d2[1][j], eij = ex[0][i] * ex[1][j];
          for (int k = lo[2]; k <= hi[2]; ++k) {
            if (dij + d2[2][k] > rc2) continue;
            acc[i][j][k] += eij * ex[2][k];
            on[i][j][k] = true;
            any = true;
          }
        }
    }
    if (!any) return;
    Leaf* leaf = new Leaf(openvdb::Coord(int(base[0]), int(base[1]), int(base[2])), 0.0f, false);
    for (int i = 0; i < kLeafDim; ++i)
      for (int j = 0; j < kLeafDim; ++j)
        for (int k = 0; k < kLeafDim; ++k)
          if (on[i][j][k])
            leaf->setValueOn(openvdb::Coord(int(base[0]) + i, int(base[1]) + j, int(base[2]) + k), float(acc[i][j][k]));
    leaves[g] = leaf;
  });
  openvdb::FloatTree& tree = out.grid->tree();
  for (Leaf* leaf : leaves)
    if (leaf) tree.addLeaf(leaf);  // the tree owns it now
  out.active_voxels = out.grid->activeVoxelCount();
  out.vdb_bytes = out.grid->memUsage();
  out.seconds = seconds_since(t0);
  return out;
}

void write_density_vdb(const openvdb::FloatGrid& grid, const std::string& path) {
  openvdb::initialize();
  AtomicFile file(path);
  try {
    openvdb::io::File f(file.temp_path());
    openvdb::GridCPtrVec grids;
    grids.push_back(grid.copy());
    f.write(grids);
    f.close();
  } catch (const std::exception& e) {
    throw InputError(path + ": cannot write the density grid (" + e.what() + ")");
  }
  file.commit();
}

TriangleMesh mesh_density_vdb(const VdbDensity& density, const GaussianSurfacePrim& s) {
  TriangleMesh mesh;
  if (!density.grid || density.layout.point_count() == 0 || s.atoms.empty()) return mesh;
  const Vec3d center = s.bounds().center();
  mesh.origin_A = center;
  // Mesh a shallow copy (shared tree) whose world frame is relative to `center`, so the
  // float points keep their precision far from the origin.
  openvdb::FloatGrid::Ptr local = density.grid->copy();
  local->setTransform(layout_transform(density.layout.spacing_A, density.layout.origin_A - center));
  std::vector<openvdb::Vec3s> points;
  std::vector<openvdb::Vec3I> tris;
  std::vector<openvdb::Vec4I> quads;
  openvdb::tools::volumeToMesh(*local, points, tris, quads, s.isovalue, 0.0);
  mesh.positions.resize(points.size());
  for (size_t v = 0; v < points.size(); ++v) mesh.positions[v] = Vec3f{points[v].x(), points[v].y(), points[v].z()};
  // volumeToMesh winds its polygons counterclockwise seen from the side of values
  // above the isovalue (the inside of a density; measured by the signed volume in
  // tests/grids/vdb_density_test.cpp): reverse them so they are counterclockwise from outside.
  mesh.indices.reserve(3 * tris.size() + 6 * quads.size());
  for (const openvdb::Vec3I& t : tris) {
    mesh.indices.insert(mesh.indices.end(), {t[0], t[2], t[1]});
  }
  for (const openvdb::Vec4I& q : quads) {
    mesh.indices.insert(mesh.indices.end(), {q[0], q[2], q[1]});
    mesh.indices.insert(mesh.indices.end(), {q[0], q[3], q[2]});
  }
  // Normals, colors and atoms from the analytic sum (point queries only: isovalue 0
  // skips building the ray-walk grid of the exact surface).
  GaussianSurfacePrim field = s;
  field.isovalue = 0;
  const GaussianImplicit gi(field, center);
  mesh.normals.resize(points.size());
  mesh.colors.resize(points.size());
  mesh.atom_ids.resize(points.size());
  tbb::parallel_for(size_t(0), points.size(), [&](size_t v) {
    const Vec3f& p = mesh.positions[v];
    const GaussianSample smp = gi.sample(Vec3d{double(p.x), double(p.y), double(p.z)});
    const Vec3d n = smp.outward_normal({0, 0, 1});
    mesh.normals[v] = Vec3f{float(n.x), float(n.y), float(n.z)};
    mesh.colors[v] = smp.color;
    mesh.atom_ids[v] = smp.atom_id;
  });
  return mesh;
}

TriangleMesh gaussian_mesh_vdb(const GaussianSurfacePrim& s, VdbMeshStats* stats, int64_t max_points) {
  const VdbDensity d = compute_density_vdb(s, max_points);
  const auto t0 = std::chrono::steady_clock::now();
  TriangleMesh m = mesh_density_vdb(d, s);
  if (stats) {
    stats->density_seconds = d.seconds;
    stats->mesh_seconds = seconds_since(t0);
    stats->vdb_bytes = d.vdb_bytes;
    stats->dense_bytes = d.dense_bytes;
  }
  return m;
}

}  // namespace ocular
