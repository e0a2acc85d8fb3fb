// The rt backend's Gaussian surface as a triangle mesh: the OpenCL density map
// (gpu/compute/gaussian_density.h) followed by the OpenCL marching cubes (gpu/compute/marching_cubes.h)
// at the surface's isovalue on its DensityGridLayout. What `ocular area --surface
// gaussian`, mesh export and the rt renderer use.
#pragma once
#include <cstdint>
#include <memory>
#include <vector>

#include "common/scene/gaussian_surface.h"
#include "common/base/triangle_mesh.h"
#include "gpu/compute/cl_context.h"
#include "gpu/compute/gaussian_density.h"
#include "gpu/compute/marching_cubes.h"

namespace ocular::rt {

struct GaussianMeshOptions {
  bool weld_vertices = true;   // indexed mesh with shared vertices (else 3 per triangle)
  bool attributes = true;      // vertex colors and atom ids
  int coarsening = 8;          // density grid points per work-item along x
};

struct GaussianMeshStats {
  DensityGridLayout layout;      // the grid sampled
  double density_s = 0;          // density map: host setup + kernel
  double mc_s = 0;               // marching cubes: device steps + readback + weld
  GaussianDensityTimings density;
  MarchingCubesStats mc;
  size_t triangles() const { return mc.triangles; }
};

struct GaussianSurfaceMesh {
  TriangleMesh mesh;                // atom_ids filled (global ids) with attributes
  std::vector<int32_t> atom_index;  // per vertex: index into surface.atoms (-1 without attributes)
  GaussianMeshStats stats;
};

class GaussianSurfaceMesher {
 public:
  explicit GaussianSurfaceMesher(const ClContext& cl);  // `cl` must outlive the mesher
  // InputError for a bad surface (spacing, widths, a grid too large for the device),
  // DeviceError for OpenCL failures. An empty surface (no atoms, isovalue <= 0 or above
  // max D) gives an empty mesh.
  GaussianSurfaceMesh build(const GaussianSurfacePrim& surface, const GaussianMeshOptions& options = {});

 private:
  const ClContext& cl_;
  GaussianDensity density_;
  MarchingCubes mc_;
};

}  // namespace ocular::rt
