// Backend-neutral primitives that representations produce from structures
// (representation.h). Both backends lower exactly this; neither sees Structure.
#pragma once
#include <cstdint>
#include <vector>

#include "common/base/color.h"
#include "common/scene/gaussian_surface.h"
#include "common/scene/ses_surface.h"
#include "common/base/vec3.h"

namespace ocular {

struct SpherePrim {
  Vec3d center;      // Angstrom, world space
  double radius;     // Angstrom
  Rgb color;         // linear albedo
  int32_t atom_id;   // global atom index (>= 0)

  bool operator==(const SpherePrim& o) const {
    return center == o.center && radius == o.radius && color == o.color && atom_id == o.atom_id;
  }
};

// A finite cylinder from p0 to p1. An end with cap == false is open: the stick
// representations close it with a sphere of the same radius at the atom.
struct CylinderPrim {
  Vec3d p0, p1;
  double radius;
  Rgb color;
  int32_t atom_id;
  bool cap0 = false, cap1 = false;

  bool operator==(const CylinderPrim& o) const {
    return p0 == o.p0 && p1 == o.p1 && radius == o.radius && color == o.color && atom_id == o.atom_id &&
           cap0 == o.cap0 && cap1 == o.cap1;
  }
};

struct SceneGeometry {
  std::vector<SpherePrim> spheres;
  std::vector<CylinderPrim> cylinders;
  std::vector<GaussianSurfacePrim> gaussian_surfaces;  // one per "gaussian" representation
  std::vector<SesSurfacePrim> ses_surfaces;            // one per "ses" representation

  // Exact equality (common/base/last_built.h).
  bool operator==(const SceneGeometry& o) const {
    return spheres == o.spheres && cylinders == o.cylinders && gaussian_surfaces == o.gaussian_surfaces &&
           ses_surfaces == o.ses_surfaces;
  }
  bool empty() const {
    return spheres.empty() && cylinders.empty() && gaussian_surfaces.empty() && ses_surfaces.empty();
  }
  // Bounds of everything drawn; a Gaussian surface contributes its atoms' cutoff spheres.
  Bounds3d bounds() const {
    Bounds3d b;
    for (const auto& s : spheres) b.add_sphere(s.center, s.radius);
    for (const auto& c : cylinders) { b.add_sphere(c.p0, c.radius); b.add_sphere(c.p1, c.radius); }
    for (const auto& g : gaussian_surfaces) b.add(g.bounds());
    for (const auto& s : ses_surfaces) b.add(s.bounds());
    return b;
  }
};

}  // namespace ocular
