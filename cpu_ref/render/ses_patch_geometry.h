// The reference backend's Solvent Excluded Surface: the exact patches of the double-
// precision Contour-Buildup (cpu_ref/exact/ses_contour_buildup.h), intersected exactly by rays.
// One primitive per patch, lowered as Embree user geometry (cpu_ref/render/embree_scene.h):
//  - convex patch of atom k: its van der Waals sphere (exact ray-sphere, cpu_ref/render/ray_sphere.h);
//    a hit counts where its radial projection onto the SAS sphere lies outside every SAS
//    sphere that cuts k's (the cap test dot(u, n_j) <= a_j, with the cutting atoms of the
//    decomposition);
//  - saddle patch (one exposed arc of a probe ring): the torus quartic in a frame centered
//    on the ring, with the ray origin moved to the ray's closest approach to the ring
//    center (coefficients of the size of the torus, not of the scene), restricted to the
//    ray's chord through the patch's bounding sphere, roots by isolation
//    (cpu_ref/render/quartic_roots.h: never misses a crossing; why that solver: there); a root
//    counts where its azimuth lies in the arc, its meridian angle between the two contacts
//    and it belongs to the tube circle at its own azimuth (for spindle tori: not to the
//    part beyond the axis, which is not surface);
//  - concave patch of a fixed probe: both ray-sphere roots of the probe sphere, nearest
//    first; a root counts inside the geodesic polygon of the contact directions and
//    outside the balls of the overlapping fixed probes (the singularity rule of
//    ses_area.h) and, for a patch that moving probes clip, farther than p from every arc
//    and face listed for it (cpu_ref/exact/ses_concave_clip.h: the same rule as its area).
// Normals are exact: from the atom center (convex), toward the rolling probe's center
// (saddle), toward the fixed probe (concave) -- outward from the molecule. Colors and
// atom ids follow common/scene/ses_surface.h. Everything in the scene's local frame (world
// minus the shift given), double precision.
#pragma once
#include <cstdint>
#include <vector>

#include "common/base/color.h"
#include "cpu_ref/exact/ses_concave_clip.h"
#include "cpu_ref/exact/ses_contour_buildup.h"
#include "common/scene/ses_surface.h"
#include "common/base/vec3.h"

namespace ocular {

struct SesPatchHit {
  double t = 0;
  Vec3d normal;  // unit, outward from the molecule
  Rgb color;
  int32_t atom_id = -1;
};

struct SesPatchCounts {
  size_t convex = 0, saddle = 0, concave = 0, spindle = 0;
};

class SesPatchGeometry {
 public:
  // Runs the Contour-Buildup (InputError for bad input; see ses_contour_buildup.h).
  SesPatchGeometry(const SesSurfacePrim& surface, const Vec3d& shift);

  size_t primitive_count() const { return kinds_.size(); }
  Bounds3d local_bounds(size_t prim) const;
  // Nearest hit of patch `prim` with t in (tmin, tmax); dir unit length, local frame.
  bool intersect(size_t prim, const Vec3d& org, const Vec3d& dir, double tmin, double tmax, SesPatchHit* hit) const;
  const SesPatchCounts& counts() const { return counts_; }
  double build_seconds() const { return build_seconds_; }

 private:
  enum class Kind : uint8_t { Convex, Saddle, Concave };
  bool hit_convex(uint32_t k, const Vec3d& org, const Vec3d& dir, double tmin, double tmax, SesPatchHit* hit) const;
  bool hit_saddle(uint32_t s, const Vec3d& org, const Vec3d& dir, double tmin, double tmax, SesPatchHit* hit) const;
  bool hit_concave(uint32_t c, const Vec3d& org, const Vec3d& dir, double tmin, double tmax, SesPatchHit* hit) const;
  bool on_concave(uint32_t ci, const Vec3d& x) const;

  struct SaddleArc { uint32_t saddle; double t1, t2; };
  std::vector<Kind> kinds_;
  std::vector<uint32_t> index_;       // per primitive: atom / saddle / concave index
  std::vector<Vec3d> centers_;        // local frame
  std::vector<double> radii_, sas_;
  std::vector<Rgb> colors_;
  std::vector<int32_t> atom_ids_;
  SesPatches patches_;                // centers shifted to the local frame
  std::vector<SaddleArc> saddle_arcs_;  // one primitive per exposed ring arc
  std::vector<Bounds3d> saddle_bounds_;
  struct EdgePlane { Vec3d n; double length; };  // cross(d_k, d_k+1) of a contact polygon
  std::vector<uint32_t> concave_begin_;         // per concave patch: its edges / contacts
  std::vector<EdgePlane> concave_edges_;
  std::vector<Vec3d> concave_dirs_;             // unit contact directions, same order
  std::vector<uint32_t> concave_clip_;          // per concave patch: index into clip_, or UINT32_MAX
  std::vector<ConcaveClipFeatures> clip_;       // the patches that moving probes clip
  SesPatchCounts counts_;
  double build_seconds_ = 0;
};

}  // namespace ocular
