#include "gpu/compute/gaussian_density.h"
#include "common/base/timer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>

#include "common/base/error.h"
#include "gpu/compute/cl_program.h"

namespace ocular::rt {

namespace {


}  // namespace

int64_t max_density_points(const ClContext& cl) {
  cl_ulong max_alloc = 0;
  try {
    max_alloc = cl.device().getInfo<CL_DEVICE_MAX_MEM_ALLOC_SIZE>();
  } catch (const cl::Error& e) {
    throw DeviceError("OpenCL: querying CL_DEVICE_MAX_MEM_ALLOC_SIZE failed: " + cl_error_name(e.err()));
  }
  return std::min<int64_t>(int64_t(1) << 30, int64_t(max_alloc / 4));
}

GaussianDensity::GaussianDensity(const ClContext& cl) : cl_(cl) {}

void GaussianDensity::ensure(cl::Buffer& b, size_t& cap, size_t bytes) {
  bytes = std::max<size_t>(bytes, 16);
  if (bytes <= cap) return;
  const size_t c = (std::max(bytes, cap + cap / 2) + 63) / 64 * 64;
  b = cl::Buffer(cl_.context(), CL_MEM_READ_WRITE, c);
  cap = c;
}

void GaussianDensity::compute(const GaussianSurfacePrim& s, const GaussianDensityOptions& o,
                              GaussianDensityTimings* t) {
  const int C = o.coarsening;
  if (C != 1 && C != 2 && C != 4 && C != 8 && C != 16)
    throw InputError("Gaussian density: coarsening must be 1, 2, 4, 8 or 16 (got " + std::to_string(C) + ")");
  if (!(s.cutoff_sigmas > 0) || !std::isfinite(s.cutoff_sigmas))
    throw InputError("Gaussian density: cutoff_sigmas must be a positive number");
  for (const GaussianAtom& a : s.atoms)
    if (!(a.alpha_A > 0) || !std::isfinite(a.alpha_A) || !is_finite(a.center))
      throw InputError("Gaussian density: atom " + std::to_string(a.atom_id) +
                       " has a non-finite position or a width that is not a positive number");
  if (s.atoms.size() >= (size_t(1) << 31)) throw InputError("Gaussian density: more than 2^31 atoms");
  GaussianDensityTimings tm;
  const auto t0 = Clock::now();
  layout_ = density_grid_layout(s, max_density_points(cl_));  // InputError when too large
  attributes_ = o.attributes;
  if (layout_.point_count() == 0) {
    if (t) *t = tm;
    return;
  }

  // Acceleration grid over the density grid's extent, cell edge = largest cutoff.
  const double cell = std::max(s.max_cutoff_A(), 1e-6);
  const double H = layout_.spacing_A;
  const double ext[3] = {double(layout_.nx - 1) * H, double(layout_.ny - 1) * H, double(layout_.nz - 1) * H};
  // At most max(8 cells per atom, 2^16) cells, whatever the extent or the spacing (two
  // atoms 8000 A apart would otherwise ask for 1024^3): the cell edge grows until the
  // grid fits; the kernel's one-cell neighbourhood stays exact as long as edge >= cutoff.
  const double max_cells = std::max(8.0 * double(s.atoms.size()), 65536.0);
  double edge = cell;
  int cd[3];
  for (;;) {
    double cells = 1;
    for (int a = 0; a < 3; ++a) {
      cd[a] = int(std::min(1024.0, std::floor(ext[a] / edge) + 1));
      cells *= cd[a];
    }
    if (cells <= max_cells) break;
    edge *= 1.25;
  }
  // With the caps the cells may be larger than the cutoff; then the kernel's one-cell
  // neighbourhood would miss atoms: use the larger cell edge that the caps imply.
  double cell_A = cell;
  for (int a = 0; a < 3; ++a) cell_A = std::max(cell_A, ext[a] / double(cd[a]) * (1 + 1e-9));
  const size_t ncells = size_t(cd[0]) * size_t(cd[1]) * size_t(cd[2]);
  const Vec3d org = layout_.origin_A;
  const size_t n = s.atoms.size();
  std::vector<uint32_t> cell_of(n);
  cell_host_.assign(ncells + 1, 0);
  for (size_t i = 0; i < n; ++i) {
    const Vec3d r = s.atoms[i].center - org;
    int c[3];
    for (int a = 0; a < 3; ++a) c[a] = std::clamp(int(std::floor(r[a] / cell_A)), 0, cd[a] - 1);
    cell_of[i] = uint32_t(c[0] + size_t(cd[0]) * (c[1] + size_t(cd[1]) * c[2]));
    ++cell_host_[cell_of[i] + 1];
  }
  for (size_t c = 0; c < ncells; ++c) cell_host_[c + 1] += cell_host_[c];
  std::vector<uint32_t> fill(cell_host_.begin(), cell_host_.end() - 1);
  atoms_host_.resize(n);
  colors_host_.resize(o.attributes ? n : 0);
  ids_host_.resize(o.attributes ? n : 0);
  for (size_t i = 0; i < n; ++i) {  // stable: atoms of a cell keep their input order
    const GaussianAtom& a = s.atoms[i];
    const uint32_t slot = fill[cell_of[i]]++;
    const Vec3d r = a.center - org;
    cl_float4& v = atoms_host_[slot];
    v.s[0] = float(r.x);
    v.s[1] = float(r.y);
    v.s[2] = float(r.z);
    v.s[3] = float(1.0 / (2.0 * a.alpha_A * a.alpha_A));
    if (o.attributes) {
      colors_host_[slot].s[0] = a.color.r;
      colors_host_[slot].s[1] = a.color.g;
      colors_host_[slot].s[2] = a.color.b;
      colors_host_[slot].s[3] = 0;
      ids_host_[slot] = cl_int(i);
    }
  }

  const size_t points = size_t(layout_.point_count());
  const char* step = "allocating buffers";
  try {
    std::string opts = "-DOCULAR_COARSEN=" + std::to_string(C);
    if (o.attributes) opts += " -DOCULAR_DENSITY_ATTRIBUTES";
    cl::Kernel k = make_kernel(build_program(cl_, "gaussian_density.cl", opts), "gaussian_density");
    ensure(atoms_, atoms_cap_, n * sizeof(cl_float4));
    ensure(cell_start_, cell_cap_, cell_host_.size() * sizeof(cl_uint));
    ensure(density_, density_cap_, points * sizeof(cl_float));
    if (o.attributes) {
      ensure(colors_, colors_cap_, n * sizeof(cl_float4));
      ensure(atom_ids_, atom_ids_cap_, n * sizeof(cl_int));
      ensure(colors_out_, colors_out_cap_, points * sizeof(cl_uint));
      ensure(atoms_out_, atoms_out_cap_, points * sizeof(cl_int));
    }
    step = "uploading atoms";
    cl::CommandQueue& q = cl_.queue();
    q.enqueueWriteBuffer(atoms_, CL_FALSE, 0, n * sizeof(cl_float4), atoms_host_.data());
    q.enqueueWriteBuffer(cell_start_, CL_FALSE, 0, cell_host_.size() * sizeof(cl_uint), cell_host_.data());
    if (o.attributes) {
      q.enqueueWriteBuffer(colors_, CL_FALSE, 0, n * sizeof(cl_float4), colors_host_.data());
      q.enqueueWriteBuffer(atom_ids_, CL_FALSE, 0, n * sizeof(cl_int), ids_host_.data());
    }
    q.finish();
    tm.setup_s = seconds_since(t0);
    step = "running the density kernel";
    const auto t1 = Clock::now();
    cl_int4 cdims, dims;
    cdims.s[0] = cd[0], cdims.s[1] = cd[1], cdims.s[2] = cd[2], cdims.s[3] = 0;
    dims.s[0] = cl_int(layout_.nx), dims.s[1] = cl_int(layout_.ny), dims.s[2] = cl_int(layout_.nz), dims.s[3] = 0;
    int arg = 0;
    arg = set_args_at(k, arg, atoms_, cell_start_, cdims, cl_float(cell_A), cl_float(H), dims,
                      cl_float(0.5 * s.cutoff_sigmas * s.cutoff_sigmas), density_);
    if (o.attributes) {
      arg = set_args_at(k, arg, colors_, atom_ids_, colors_out_, atoms_out_);
    }
    // Work-groups of 8 x 8 x 1 runs (a tile of one z slice).
    const size_t runs = size_t((layout_.nx + C - 1) / C);
    const size_t gx = (runs + 7) / 8 * 8, gy = size_t(layout_.ny + 7) / 8 * 8;
    q.enqueueNDRangeKernel(k, cl::NullRange, cl::NDRange(gx, gy, size_t(layout_.nz)), cl::NDRange(8, 8, 1));
    q.finish();
    tm.kernel_s = seconds_since(t1);
  } catch (const cl::Error& e) {
    try {
      cl_.queue().finish();
    } catch (const cl::Error&) {
    }
    throw DeviceError(std::string("OpenCL: Gaussian density failed while ") + step + " (" + std::to_string(points) +
                      " grid points, " + std::to_string(n) + " atoms): " + cl_error_name(e.err()));
  }
  if (t) *t = tm;
}

DensityGridHost GaussianDensity::read_back() const {
  DensityGridHost h;
  h.layout = layout_;
  const size_t points = size_t(layout_.point_count());
  h.density.resize(points);
  if (attributes_) {
    h.color_srgb8.resize(points);
    h.atom_index.resize(points);
  }
  if (points == 0) return h;
  try {
    cl::CommandQueue& q = cl_.queue();
    q.enqueueReadBuffer(density_, CL_FALSE, 0, points * sizeof(float), h.density.data());
    if (attributes_) {
      q.enqueueReadBuffer(colors_out_, CL_FALSE, 0, points * sizeof(uint32_t), h.color_srgb8.data());
      q.enqueueReadBuffer(atoms_out_, CL_FALSE, 0, points * sizeof(int32_t), h.atom_index.data());
    }
    q.finish();
  } catch (const cl::Error& e) {
    throw DeviceError("OpenCL: reading the Gaussian density back failed: " + cl_error_name(e.err()));
  }
  return h;
}

}  // namespace ocular::rt
