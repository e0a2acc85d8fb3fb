// The Gaussian density surface ("QuickSurf": Krone, Stone, Ertl, Schulten, EuroVis 2012)
// as a backend-neutral primitive: the atoms of one representation and the parameters
// that define the surface. Both backends lower exactly this; how they find the surface
// (grid + marching cubes in rt, exact root finding on the analytic sum in ref) is theirs.
//
// Definition: D(p) = sum_i exp(-|p - c_i|^2 / (2 alpha_i^2)), alpha_i = radius_scale times
// the van der Waals radius of atom i; the surface is the level set D(p) = isovalue, its
// outside is D < isovalue. Each term is truncated at |p - c_i| > cutoff_sigmas * alpha_i,
// where it is below exp(-cutoff_sigmas^2 / 2) (3.4e-4 for the default 4): the truncated
// D differs from the full sum by less than that times the number of atoms whose cutoff
// sphere does not contain p but whose tail reaches it — in practice a few neighbors, so
// the surface moves by about that error divided by |grad D| (far below 0.01 A at the
// defaults). Both backends use the truncated sum (gaussian_truncation_error states it).
// A single atom's surface is the sphere of radius alpha * sqrt(-2 ln isovalue)
// (isovalue in (0, 1)); isovalue <= 0 or above max D gives an empty surface.
#pragma once
#include <cstdint>
#include <vector>

#include "common/base/color.h"
#include "common/base/vec3.h"

namespace ocular {

struct GaussianAtom {
  Vec3d center;     // A, world space
  double alpha_A;   // Gaussian width (A), > 0
  Rgb color;        // linear albedo
  int32_t atom_id;  // global atom index

  bool operator==(const GaussianAtom& o) const {
    return center == o.center && alpha_A == o.alpha_A && color == o.color && atom_id == o.atom_id;
  }
};

struct GaussianSurfacePrim {
  std::vector<GaussianAtom> atoms;
  double isovalue = 0.5;        // > 0
  double grid_spacing_A = 1.0;  // H of the grid methods (rt marching cubes, ref VDB mesh)
  double cutoff_sigmas = 4.0;   // truncation radius in units of alpha_i

  // Exact equality (common/base/last_built.h: an unchanged surface is not rebuilt).
  bool operator==(const GaussianSurfacePrim& o) const {
    return isovalue == o.isovalue && grid_spacing_A == o.grid_spacing_A && cutoff_sigmas == o.cutoff_sigmas &&
           atoms == o.atoms;
  }

  // The union of the atoms' cutoff spheres (the truncated D is 0 outside it).
  Bounds3d bounds() const;
  // The largest cutoff radius, cutoff_sigmas * max alpha_i (A).
  double max_cutoff_A() const;
};

// exp(-cutoff_sigmas^2 / 2): the largest value of one truncated term.
double gaussian_truncation_error(double cutoff_sigmas);

// The radius of one atom's isosurface, alpha * sqrt(-2 ln isovalue); 0 when isovalue >= 1
// (no surface), +inf when isovalue <= 0.
double single_atom_isosurface_radius_A(double alpha_A, double isovalue);

// A uniform grid of sample points covering a Gaussian surface, shared by the grid
// methods so that they sample the same points: point (i, j, k) = origin + H (i, j, k),
// 0 <= i < nx etc. It covers bounds() plus one cell on every side.
struct DensityGridLayout {
  Vec3d origin_A;
  double spacing_A = 1.0;
  int64_t nx = 0, ny = 0, nz = 0;
  int64_t point_count() const { return nx * ny * nz; }
  Vec3d point(int64_t i, int64_t j, int64_t k) const {
    return origin_A + Vec3d{double(i), double(j), double(k)} * spacing_A;
  }
};

// Throws InputError, before anything is allocated, when the grid would hold more than
// max_points points ("a 4000 x 4000 x 4000 grid at 0.01 A spacing would need 238 GiB
// (4 bytes a point); the limit is ..."), or when the spacing is not positive.
DensityGridLayout density_grid_layout(const GaussianSurfacePrim& surface, int64_t max_points,
                                      int bytes_per_point_for_message = 4);

}  // namespace ocular
