#include "common/scene/gaussian_surface.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "common/base/error.h"
#include "common/base/resource_limits.h"

namespace ocular {

Bounds3d GaussianSurfacePrim::bounds() const {
  Bounds3d b;
  for (const GaussianAtom& a : atoms) b.add_sphere(a.center, cutoff_sigmas * a.alpha_A);
  return b;
}

double GaussianSurfacePrim::max_cutoff_A() const {
  double m = 0;
  for (const GaussianAtom& a : atoms) m = std::max(m, a.alpha_A);
  return cutoff_sigmas * m;
}

double gaussian_truncation_error(double cutoff_sigmas) { return std::exp(-0.5 * cutoff_sigmas * cutoff_sigmas); }

double single_atom_isosurface_radius_A(double alpha_A, double isovalue) {
  if (isovalue >= 1) return 0;
  if (!(isovalue > 0)) return HUGE_VAL;
  return alpha_A * std::sqrt(-2.0 * std::log(isovalue));
}

DensityGridLayout density_grid_layout(const GaussianSurfacePrim& s, int64_t max_points, int bytes_per_point) {
  if (!(s.grid_spacing_A > 0) || !std::isfinite(s.grid_spacing_A))
    throw InputError("Gaussian surface: grid spacing must be a positive number of A");
  DensityGridLayout g;
  g.spacing_A = s.grid_spacing_A;
  const Bounds3d b = s.bounds();
  if (b.empty()) return g;  // no atoms: an empty grid
  const double h = s.grid_spacing_A;
  g.origin_A = b.lo - Vec3d{h, h, h};
  const Vec3d ext = b.extent() + Vec3d{2 * h, 2 * h, 2 * h};
  const double n[3] = {std::floor(ext.x / h) + 1, std::floor(ext.y / h) + 1, std::floor(ext.z / h) + 1};
  const double total = n[0] * n[1] * n[2];
  if (!(total <= double(max_points))) {
    char buf[320];
    std::snprintf(buf, sizeof buf,
                  "Gaussian surface: a %.0f x %.0f x %.0f grid at %g A spacing would need %.3g GiB (%d bytes a "
                  "point); the limit is %.3g GiB: use a larger grid spacing",
                  n[0], n[1], n[2], h, total * bytes_per_point / 1073741824.0, bytes_per_point,
                  double(max_points) * bytes_per_point / 1073741824.0);
    throw InputError(buf);
  }
  // The grid and as much again for what is made from it (the mesh, the level set).
  char what[160];
  std::snprintf(what, sizeof what, "Gaussian surface: a %.0f x %.0f x %.0f grid at %g A spacing", n[0], n[1], n[2], h);
  check_memory(2.0 * total * double(bytes_per_point), what);
  g.nx = int64_t(n[0]);
  g.ny = int64_t(n[1]);
  g.nz = int64_t(n[2]);
  return g;
}

}  // namespace ocular
