// The Gaussian density on a grid, the reference way: TBB on the CPU into a sparse
// OpenVDB FloatGrid, an atomic .vdb writer, and the isosurface mesh by OpenVDB's
// volumeToMesh.
//
// Voxel (i, j, k) holds D at the point of density_grid_layout (common/scene/gaussian_surface.h),
// origin + H (i, j, k); the grid's transform is linear with voxel size H, translated by
// that origin, so OpenVDB's index space is the layout's (i, j, k) and its world space is A.
// Only voxels inside some atom's cutoff sphere are active (the truncated D is 0 elsewhere:
// the background). Each value is the truncated sum in double precision, in a fixed atom
// order, stored as float: the grid does not depend on the thread count.
#pragma once
#include <openvdb/openvdb.h>

#include <cstdint>
#include <string>

#include "common/scene/gaussian_surface.h"
#include "common/base/triangle_mesh.h"

namespace ocular {

struct VdbDensity {
  openvdb::FloatGrid::Ptr grid;  // name "density", class fog volume
  DensityGridLayout layout;
  uint64_t active_voxels = 0;
  uint64_t vdb_bytes = 0;        // grid->memUsage()
  uint64_t dense_bytes = 0;      // nx ny nz 4: the same samples as a dense float grid
  double seconds = 0;
};

// The largest grid (points) compute_density_vdb accepts before allocating anything.
constexpr int64_t kMaxVdbGridPoints = int64_t(1) << 31;

// InputError (from density_grid_layout) when the grid would exceed max_points points.
VdbDensity compute_density_vdb(const GaussianSurfacePrim& surface, int64_t max_points = kMaxVdbGridPoints);

// Writes `grid` to `path` as a .vdb file through a temporary name in the same folder
// (renamed on success; nothing is left behind on failure). InputError when it cannot be
// written.
void write_density_vdb(const openvdb::FloatGrid& grid, const std::string& path);

struct VdbMeshStats {
  double density_seconds = 0, mesh_seconds = 0;
  uint64_t vdb_bytes = 0, dense_bytes = 0;
};

// The isosurface D = isovalue of the grid by openvdb::tools::volumeToMesh (uniform, no
// adaptivity), quads split into triangles, wound counterclockwise seen from outside
// (D < isovalue); per-vertex normals from the analytic gradient (outward, -grad D / |grad D|),
// colors the density-weighted mean of the atoms' colors, atom ids the atom of largest
// term (cpu_ref/exact/gaussian_implicit.h). Positions are relative to mesh.origin_A (the
// center of the surface's bounds).
TriangleMesh mesh_density_vdb(const VdbDensity& density, const GaussianSurfacePrim& surface);
// compute_density_vdb + mesh_density_vdb.
TriangleMesh gaussian_mesh_vdb(const GaussianSurfacePrim& surface, VdbMeshStats* stats = nullptr,
                               int64_t max_points = kMaxVdbGridPoints);

}  // namespace ocular
