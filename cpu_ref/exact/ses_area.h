// Exact area and volume of the Solvent Excluded Surface from its patches
// (cpu_ref/exact/ses_contour_buildup.h). Atom i: center c_i, radius r_i; probe p; R_i = r_i + p.
//
//  - Convex patch of atom i: the exposed region of its SAS sphere, mapped radially onto the
//    van der Waals sphere: area r_i^2 * (unit-sphere area of the SAS region, by Stokes
//    with one global 1-form on its boundary arcs, as in cpu_ref/exact/sphere_union_area.cpp).
//  - Saddle patch over an exposed arc of angle phi of the ring (i, j) (center t, radius
//    rho, axis n): by Pappus, area = phi * p * integral over the meridian arc of the
//    distance to the axis, (rho - p cos theta) d theta, theta from theta_i to theta_j
//    (the contact directions; theta = 0 points at the axis):
//        phi p [rho (theta_j - theta_i) - p (sin theta_j - sin theta_i)].
//    Spindle (rho < p): the part |theta| < acos(rho / p) (beyond the axis) is cut off.
//  - Concave patch of a fixed probe: the geodesic polygon of its contact directions on
//    the probe sphere, area p^2 (sum of angles - (k - 2) pi), minus the caps that the
//    balls of fixed probes closer than 2 p cut from it (their union, exactly, with the
//    same Stokes technique on the arcs of the caps and of the polygon's edges).
//    A patch that a probe rolling over an arc, or rolling freely on an atom, clips (the
//    singular configurations: no closed form) is integrated to 1e-12 of the unit sphere
//    (cpu_ref/exact/ses_concave_clip.h); the saddles and convex patches need no clipping.
//  - Volume by the divergence theorem: V = 1/3 * sum over patches of the integral of
//    (x - O).n dA (outward normal, O = centroid of the centers), each in closed form; and
//    the closure check, the integral of n dA (zero for a closed surface).
//  - Per atom: the convex patch to its atom; a saddle split between its two atoms at
//    theta = 0, the radical plane of the two SAS spheres (which holds the probe ring); a
//    concave patch in equal parts (a third each for a triangle) to its touching atoms.
#pragma once
#include <cstddef>
#include <vector>

#include "cpu_ref/exact/ses_contour_buildup.h"
#include "common/base/vec3.h"

namespace ocular {

struct SesArea {
  std::vector<double> per_atom_A2;
  double total_A2 = 0;
  double volume_A3 = 0;
  double convex_A2 = 0, saddle_A2 = 0, concave_A2 = 0;
  size_t saddle_patches = 0;      // exposed ring arcs (a full ring counts as one)
  size_t concave_patches = 0;     // fixed probes
  size_t spindle_saddles = 0;     // rings with rho < p that have exposed arcs
  size_t overlapping_probes = 0;  // fixed probes with another fixed probe closer than 2 p
  size_t cocircular_probes = 0;   // fixed probes touching more than 3 atoms
  size_t clipped_probes = 0;      // concave patches clipped by moving probes (integrated)
  size_t buried_atoms = 0;
  // Integral of the outward normal over the whole surface: the zero vector for a closed
  // surface (to rounding), whatever the molecule. A hole or a patch counted twice shows
  // here, and makes the volume depend on the origin of the divergence theorem.
  Vec3d normal_integral_A2;
};

// Throws InputError as ses_contour_buildup does, and where the closure check fails (the
// normal integrating to more than 1e-7 of the area: never seen, a bug if it happens).
SesArea ses_area(const std::vector<Vec3d>& centers, const std::vector<double>& radii, double probe_A);
SesArea ses_area_from_patches(const SesPatches& patches, const std::vector<Vec3d>& centers,
                              const std::vector<double>& radii);

}  // namespace ocular
