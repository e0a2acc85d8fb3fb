#include "gpu/compute/gaussian_surface_mesher.h"

#include <chrono>

namespace ocular::rt {

GaussianSurfaceMesher::GaussianSurfaceMesher(const ClContext& cl) : cl_(cl), density_(cl), mc_(cl) {}

GaussianSurfaceMesh GaussianSurfaceMesher::build(const GaussianSurfacePrim& s, const GaussianMeshOptions& o) {
  GaussianSurfaceMesh out;
  GaussianDensityOptions dopt;
  dopt.coarsening = o.coarsening;
  dopt.attributes = o.attributes;
  density_.compute(s, dopt, &out.stats.density);
  out.stats.layout = density_.layout();
  out.stats.density_s = out.stats.density.setup_s + out.stats.density.kernel_s;
  const auto t0 = std::chrono::steady_clock::now();
  MarchingCubesOptions mopt;
  mopt.weld_vertices = o.weld_vertices;
  // isovalue <= 0: D >= 0 > isovalue everywhere, no surface (every corner would be
  // inside anyway: the marching cubes find nothing either).
  if (s.isovalue > 0 && density_.layout().point_count() > 0)
    out.mesh = mc_.extract(density_, s.isovalue, mopt, o.attributes ? &out.atom_index : nullptr, &out.stats.mc);
  else
    out.mesh.origin_A = density_.layout().origin_A;
  if (o.attributes) {
    out.mesh.atom_ids.resize(out.atom_index.size());
    for (size_t v = 0; v < out.atom_index.size(); ++v) {
      const int32_t a = out.atom_index[v];
      out.mesh.atom_ids[v] = a >= 0 && size_t(a) < s.atoms.size() ? s.atoms[size_t(a)].atom_id : -1;
    }
  }
  out.stats.mc_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace ocular::rt
