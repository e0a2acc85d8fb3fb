// The Solvent Excluded Surface (Richards 1977; Connolly 1983) as a backend-neutral
// primitive: the atoms of one "ses" representation and the probe radius. Both backends
// lower exactly this; how they find the patches (double-precision Contour-Buildup with
// exact ray tests in ref: cpu_ref/exact/ses_contour_buildup.h + cpu_ref/render/ses_patch_geometry.h;
// OpenCL Contour-Buildup + GLSL ray casting in single precision in rt) is theirs.
//
// Coloring and atom ids of a surface point (both backends, so the AOVs compare): a convex
// patch takes its atom; a saddle patch the atom on its side of the ring's plane (meridian
// angle theta < 0: atom i, else atom j; the split used for per-atom areas); a concave patch
// the touching atom whose contact direction is nearest to the point.
#pragma once
#include <cstdint>
#include <vector>

#include "common/base/color.h"
#include "common/base/vec3.h"

namespace ocular {

struct SesAtom {
  Vec3d center;     // A, world space
  double radius_A;  // van der Waals radius (times the representation's radius_scale), > 0
  Rgb color;        // linear albedo
  int32_t atom_id;  // global atom index

  bool operator==(const SesAtom& o) const {
    return center == o.center && radius_A == o.radius_A && color == o.color && atom_id == o.atom_id;
  }
};

struct SesSurfacePrim {
  std::vector<SesAtom> atoms;
  double probe_A = 1.4;  // probe radius, >= 0 (0: the van der Waals surface)

  // Exact equality (common/base/last_built.h: an unchanged surface is not rebuilt).
  bool operator==(const SesSurfacePrim& o) const { return probe_A == o.probe_A && atoms == o.atoms; }

  // The union of the atoms' SAS spheres (radius + probe): the SES lies inside it.
  Bounds3d bounds() const {
    Bounds3d b;
    for (const SesAtom& a : atoms) b.add_sphere(a.center, a.radius_A + probe_A);
    return b;
  }
};

}  // namespace ocular
