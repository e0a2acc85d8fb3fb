#include "common/render/framing.h"

#include <algorithm>

#include "common/chem/selection.h"
#include "common/scene/representation.h"

namespace ocular {

Camera make_camera(const Scene& scene, const SceneGeometry& geometry) {
  const CameraSpec& cs = scene.camera;
  const int w = scene.image.width, h = scene.image.height;
  if (!cs.auto_frame)
    return Camera(cs.projection, cs.eye, cs.target, cs.up, cs.fov_deg, cs.ortho_height_A, w, h);

  // Which atoms does the frame selection hold? (global atom ids)
  const std::vector<int32_t> offsets = atom_id_offsets(scene);
  std::vector<uint8_t> framed(size_t(offsets.back()), 0);
  bool any = false;
  if (cs.frame_selection != "all") {
    for (size_t k = 0; k < scene.structures.size(); ++k) {
      if (!scene.structures[k].data) continue;
      std::vector<uint8_t> m = evaluate_selection(*scene.structures[k].data, cs.frame_selection);
      for (size_t i = 0; i < m.size(); ++i)
        if (m[i]) { framed[size_t(offsets[k]) + i] = 1; any = true; }
    }
  }
  auto included = [&](int32_t id) { return !any || framed[size_t(id)]; };
  std::vector<BoundingSphere> bounds;
  for (const auto& s : geometry.spheres)
    if (included(s.atom_id)) bounds.push_back({s.center, s.radius});
  for (const auto& c : geometry.cylinders)
    if (included(c.atom_id)) {
      bounds.push_back({c.p0, c.radius});
      bounds.push_back({c.p1, c.radius});
    }
  // A Gaussian surface: each atom's own isosurface sphere (where overlapping atoms push
  // the surface farther out, the framing margin takes it).
  for (const auto& surf : geometry.gaussian_surfaces)
    for (const auto& a : surf.atoms)
      if (included(a.atom_id))
        bounds.push_back({a.center, std::min(single_atom_isosurface_radius_A(a.alpha_A, surf.isovalue),
                                             surf.cutoff_sigmas * a.alpha_A)});
  // An SES lies between the van der Waals spheres and the SAS spheres: frame the atoms.
  for (const auto& surf : geometry.ses_surfaces)
    for (const auto& a : surf.atoms)
      if (included(a.atom_id)) bounds.push_back({a.center, a.radius_A});
  return frame_spheres(bounds, cs, w, h);
}

}  // namespace ocular
