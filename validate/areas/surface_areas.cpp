#include "validate/areas/surface_areas.h"

#include "validate/areas/surface_measure.h"

namespace ocular::validate {

namespace {

using Json = nlohmann::json;

Json sphere_union_entry(size_t k, const Representation& rep, const SurfaceMeasure& m) {
  Json e = {{"representation", k},
            {"type", to_string(rep.type)},
            {"surface", to_string(m.surface)},
            {"atoms", m.atoms.size()},
            {"probe_A", m.probe_A}};
  e["exact_time_s"] = m.exact_s;
  e["exact_A2"] = m.exact_A2;
  e["exact_rounded_A2"] = m.exact_rounded_A2.value_or(0.0);
  e["peer"] = m.peer;
  if (m.peer.is_null()) e["peer_note"] = m.peer_note;
  return e;
}

Json gaussian_entry(size_t k, const SurfaceMeasure& m) {
  Json e = {{"representation", k}, {"type", "gaussian"}, {"surface", "gaussian"}};
  if (m.gaussian.atoms.empty() || !(m.gaussian.isovalue > 0)) {
    e["atoms"] = 0;
    e["meshes"] = Json::array();
    e["note"] = "empty surface";
    return e;
  }
  e["atoms"] = m.gaussian.atoms.size();
  e["isovalue"] = m.gaussian.isovalue;
  e["spacing_A"] = m.gaussian.grid_spacing_A;
  Json meshes = Json::array();
  for (const MeshMeasure& r : m.meshes)
    meshes.push_back({{"mesher", r.mesher}, {"area_A2", r.area_A2}, {"triangles", r.mesh.triangle_count()},
                      {"time_s", r.density_s + r.mesh_s}});
  if (m.meshes.size() == 2 && m.meshes[0].area_A2 > 0)
    e["rel_diff_rt_vs_vdb"] = (m.meshes[1].area_A2 - m.meshes[0].area_A2) / m.meshes[0].area_A2;
  for (const std::string& n : m.notes)
    if (n.rfind("rt mesher unavailable", 0) == 0) e["note"] = n;
  e["meshes"] = meshes;
  return e;
}

Json ses_entry(size_t k, const SurfaceMeasure& m) {
  Json e = {{"representation", k}, {"type", "ses"}, {"surface", "ses"}};
  if (m.atoms.empty()) {
    e["atoms"] = 0;
    e["note"] = "empty surface";
    return e;
  }
  e["atoms"] = m.atoms.size();
  e["probe_A"] = m.probe_A;
  e["exact_time_s"] = m.exact_s;
  e["exact_A2"] = m.exact_A2;
  e["volume_A3"] = m.ses.volume_A3;
  Json ls = Json::array();
  for (const LevelSetMeasure& s : m.level_sets) {
    Json x = {{"voxel_A", s.voxel_A}, {"area_A2", s.area_A2}, {"volume_A3", s.volume_A3}, {"time_s", s.seconds}};
    if (m.exact_A2 > 0) x["rel_diff"] = (s.area_A2 - m.exact_A2) / m.exact_A2;
    ls.push_back(x);
  }
  if (m.level_set_extrapolated_A2) e["level_set_extrapolated_A2"] = *m.level_set_extrapolated_A2;
  e["level_set"] = ls;
  e["peer"] = m.peer;
  if (m.peer.is_null()) e["peer_note"] = m.peer_note;
  return e;
}

}  // namespace

Json surface_areas(const Scene& scene, const AreaOptions& opt) {
  Json out = Json::array();
  for (size_t k = 0; k < scene.representations.size(); ++k) {
    const Representation& rep = scene.representations[k];
    const std::optional<SurfaceKind> kind = surface_of(rep.type);
    if (!kind) continue;
    MeasureOptions mo;
    mo.freesasa = opt.peer;
    mo.freesasa_slices = opt.peer_slices;
    mo.rounded_radii_area = true;
    mo.pymol = opt.peer;
    mo.level_set_voxels_A = opt.level_set_voxels_A;
    mo.mesh_vdb = true;
    mo.mesh_rt = true;
    mo.rt_failure_is_note = true;
    const SurfaceMeasure m = measure_surface(scene, k, mo);
    if (*kind == SurfaceKind::Gaussian)
      out.push_back(gaussian_entry(k, m));
    else if (*kind == SurfaceKind::Ses)
      out.push_back(ses_entry(k, m));
    else
      out.push_back(sphere_union_entry(k, rep, m));
  }
  return out;
}

}  // namespace ocular::validate
