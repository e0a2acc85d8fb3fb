// The Gaussian density map of a QuickSurf surface (common/scene/gaussian_surface.h) in OpenCL,
// on the shared DensityGridLayout (density_grid_layout()), kept on the device for the
// marching cubes (gpu/compute/marching_cubes.h) and readable on the host (tests, tools).
//
// Method (gpu/compute/kernels/gaussian_density.cl): gather per grid point over a uniform
// acceleration grid of atoms (cell edge = the largest cutoff radius; atoms sorted by cell
// on the host with a counting sort, cell start offsets), OCULAR_COARSEN consecutive
// points along x per work-item reusing the y/z distance terms. float32 on the device,
// coordinates relative to the grid origin (computed in double on the host).
//
// Attribute volumes (optional, `attributes`): per point the density-weighted color
// sum w_i c_i / sum w_i (sRGB-encoded RGBA8, 8 bits a channel: the vertex colors are
// interpolated from it) and the index, into GaussianSurfacePrim::atoms, of the atom of
// largest contribution w_i (-1 where none reaches). Together 8 bytes a point beside the
// 4 of the density.
//
// Not thread-safe: one object per thread; device buffers are kept and reused while they
// are large enough.
#pragma once
#include <CL/opencl.hpp>

#include <cstdint>
#include <vector>

#include "common/scene/gaussian_surface.h"
#include "gpu/compute/cl_context.h"

namespace ocular::rt {

struct GaussianDensityOptions {
  int coarsening = 8;       // grid points per work-item along x: 1, 2, 4, 8 or 16
  bool attributes = true;   // also the color and atom volumes
};

struct GaussianDensityTimings {
  double setup_s = 0;    // host: layout, cell sort, packing, upload
  double kernel_s = 0;   // the density kernel
};

// Host copy of a density map (x fastest: index = i + nx (j + ny k)).
struct DensityGridHost {
  DensityGridLayout layout;
  std::vector<float> density;
  std::vector<uint32_t> color_srgb8;   // RGBA8 (R in the low byte), empty without attributes
  std::vector<int32_t> atom_index;     // empty without attributes
};

// The most grid points the rt backend accepts on this device: min(2^30, the device's
// largest allocation / 4 bytes).
int64_t max_density_points(const ClContext& cl);

class GaussianDensity {
 public:
  explicit GaussianDensity(const ClContext& cl);  // `cl` must outlive this object

  // D on density_grid_layout(surface, max_density_points(cl)) (InputError when too
  // large or for a bad spacing; DeviceError for OpenCL failures; InputError for
  // non-finite or non-positive atom widths). An empty surface gives an empty layout.
  void compute(const GaussianSurfacePrim& surface, const GaussianDensityOptions& options = {},
               GaussianDensityTimings* timings = nullptr);

  const DensityGridLayout& layout() const { return layout_; }
  bool has_attributes() const { return attributes_; }
  const cl::Buffer& density_buffer() const { return density_; }
  const cl::Buffer& color_buffer() const { return colors_out_; }
  const cl::Buffer& atom_buffer() const { return atoms_out_; }
  DensityGridHost read_back() const;
  const ClContext& context() const { return cl_; }

 private:
  void ensure(cl::Buffer& b, size_t& cap, size_t bytes);

  const ClContext& cl_;
  DensityGridLayout layout_;
  bool attributes_ = false;
  cl::Buffer atoms_, colors_, atom_ids_, cell_start_, density_, colors_out_, atoms_out_;
  size_t atoms_cap_ = 0, colors_cap_ = 0, atom_ids_cap_ = 0, cell_cap_ = 0, density_cap_ = 0, colors_out_cap_ = 0,
         atoms_out_cap_ = 0;
  std::vector<cl_float4> atoms_host_, colors_host_;
  std::vector<cl_int> ids_host_;
  std::vector<cl_uint> cell_host_;
};

}  // namespace ocular::rt
