#include "validate/areas/surface_measure.h"

#include "common/base/error.h"
#include "common/scene/representation.h"
#include "cpu_ref/grids/ses_level_set.h"
#include "cpu_ref/grids/vdb_density.h"
#if OCULAR_WITH_RT
#include "gpu/rt_backend.h"
#endif

// The grid half of the surface measures: the SES level-set estimates and the Gaussian
// surface's meshes (OpenVDB, rt), on top of the exact half (exact_surface_measure.cpp).
namespace ocular::validate {

namespace {

// ses: the OpenVDB level-set estimates at the asked voxel sizes.
void measure_ses_level_sets(const Structure& s, const MeasureOptions& opt, SurfaceMeasure* m) {
  std::vector<Vec3d> c;
  for (uint32_t i : m->atoms) c.push_back(s.position[i]);
  double previous = 0;
  for (double voxel : opt.level_set_voxels_A) {
    SesLevelSetOptions lo;
    lo.mesh = false;
    const SesLevelSet ls = ses_level_set(c, m->radii_A, m->probe_A, voxel, 3, lo);
    m->level_sets.push_back({voxel, ls.area_A2, ls.volume_A3, ls.seconds});
    if (m->level_sets.size() == 2)
      m->level_set_extrapolated_A2 = 2 * ls.area_A2 - previous;  // first order, voxel halved
    previous = ls.area_A2;
  }
}

// gaussian: the meshes asked for, side by side on the surface's grid.
// The surface is the representation's own (build_geometry); without atoms or with an
// isovalue <= 0 it has none, and only its parameters are kept.
void measure_gaussian(const Scene& scene, const Representation& rep, const MeasureOptions& opt, SurfaceMeasure* m) {
  Scene one = scene;
  one.representations = {rep};
  SceneGeometry g = build_geometry(one);
  GaussianSurfacePrim& surf = m->gaussian;
  if (!g.gaussian_surfaces.empty()) {
    surf = std::move(g.gaussian_surfaces[0]);
  } else {
    surf.isovalue = rep.isovalue;
    surf.grid_spacing_A = rep.grid_spacing_A;
    surf.cutoff_sigmas = rep.cutoff_sigmas;
  }
  const bool empty_iso = !(surf.isovalue > 0);
  if (empty_iso) m->notes.push_back("isovalue <= 0: the surface is empty (D > 0 everywhere)");
  if (empty_iso || surf.atoms.empty()) return;
  if (opt.mesh_vdb) {
    MeshMeasure r;
    r.mesher = "vdb";
    VdbMeshStats st;
    r.mesh = gaussian_mesh_vdb(surf, &st);
    r.density_s = st.density_seconds;
    r.mesh_s = st.mesh_seconds;
    r.vdb_bytes = st.vdb_bytes;
    r.dense_bytes = st.dense_bytes;
    r.area_A2 = mesh_area_A2(r.mesh);
    m->meshes.push_back(std::move(r));
  }
  if (opt.mesh_rt) {
#if OCULAR_WITH_RT
    MeshMeasure r;
    r.mesher = "rt";
    rt::GaussianMeshTimings st;
    try {
      r.mesh = rt::gaussian_surface_mesh(surf, &st);
      r.density_s = st.density_s;
      r.mesh_s = st.mc_s;
      r.dense_bytes = uint64_t(st.layout.point_count()) * 4;
      r.area_A2 = mesh_area_A2(r.mesh);
      m->meshes.push_back(std::move(r));
    } catch (const DeviceError& e) {
      if (!opt.rt_failure_is_note) throw;
      m->notes.push_back(std::string("rt mesher unavailable: ") + e.what());
    }
#else
    const std::string why = "rt mesher unavailable: this ocular was built without the real-time backend "
                            "(OCULAR_WITH_RT=OFF)";
    if (!opt.rt_failure_is_note) throw DeviceError(why);
    m->notes.push_back(why);
#endif
  }
  if (!m->meshes.empty() && m->meshes[0].mesh.triangle_count() == 0)
    m->notes.push_back("no triangles: the isovalue is above the density everywhere (an empty surface)");
}

}  // namespace

SurfaceMeasure measure_surface(const Scene& scene, size_t representation, const MeasureOptions& opt) {
  SurfaceMeasure m = measure_exact_surface(scene, representation, opt);
  const Representation& rep = scene.representations.at(representation);
  const Structure& s = *scene.structures.at(size_t(rep.structure)).data;
  if (m.surface == SurfaceKind::Ses) measure_ses_level_sets(s, opt, &m);
  if (m.surface == SurfaceKind::Gaussian) measure_gaussian(scene, rep, opt, &m);
  return m;
}

}  // namespace ocular::validate
