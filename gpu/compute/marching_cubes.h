// Marching cubes in OpenCL on a Gaussian density map that is already on the device
// (gpu/compute/gaussian_density.h): classify cubes with the lookup tables
// (gpu/compute/kernels/marching_cubes_tables.h) -> exclusive scan of the active flags ->
// compact the active cubes -> exclusive scan of their vertex counts -> emit triangles
// (gpu/compute/kernels/marching_cubes.cl). Vertex positions by linear interpolation on the cube
// edges, normals -grad D / |grad D| from central differences of the density (interpolated
// along the edge), colors interpolated from the color volume and the atom of the inside
// end's dominant contributor (when the density has attributes).
//
// Output: a TriangleMesh with origin_A = the grid origin and positions relative to it,
// triangles counterclockwise seen from outside (D < isovalue). The device emits three
// vertices per triangle; with weld_vertices (default) the host merges the vertices of
// the same cube edge (they are bitwise equal), so that the mesh is indexed and every
// edge of a closed surface is shared by exactly two triangles.
// Empty result (no error): isovalue <= 0 (D >= 0 > isovalue everywhere: every corner is
// inside), isovalue >= max D, an empty grid.
#pragma once
#include <CL/opencl.hpp>

#include <cstdint>
#include <vector>

#include "common/base/triangle_mesh.h"
#include "gpu/compute/cl_context.h"
#include "gpu/compute/exclusive_scan.h"
#include "gpu/compute/gaussian_density.h"

namespace ocular::rt {

struct MarchingCubesOptions {
  bool weld_vertices = true;
};

struct MarchingCubesStats {
  size_t cubes = 0, active_cubes = 0, triangles = 0, vertices = 0;
  double device_s = 0;    // classify, scans, compact, emit
  double readback_s = 0;  // vertices to the host
  double weld_s = 0;      // host welding (0 without)
};

class MarchingCubes {
 public:
  explicit MarchingCubes(const ClContext& cl);  // builds the kernels (cached per context)

  // The isosurface D = isovalue of `density` (computed: density.layout() is its grid).
  // `atom_index` (optional): per vertex, the index into the surface's atoms of the atom
  // it belongs to (-1 without attributes); mesh.atom_ids is left empty (the caller maps
  // the indices to atom ids). DeviceError on OpenCL failures.
  TriangleMesh extract(const GaussianDensity& density, double isovalue, const MarchingCubesOptions& options = {},
                       std::vector<int32_t>* atom_index = nullptr, MarchingCubesStats* stats = nullptr);

 private:
  void ensure(cl::Buffer& b, size_t& cap, size_t bytes);

  const ClContext& cl_;
  ExclusiveScan scan_;
  cl::Kernel classify_, compact_, emit_;
  cl::Buffer cases_, flags_, active_, counts_, positions_, normals_, colors_, atoms_, keys_, dummy_;
  size_t cases_cap_ = 0, flags_cap_ = 0, active_cap_ = 0, counts_cap_ = 0, positions_cap_ = 0, normals_cap_ = 0,
         colors_cap_ = 0, atoms_cap_ = 0, keys_cap_ = 0;
};

}  // namespace ocular::rt
