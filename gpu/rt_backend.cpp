#include "gpu/rt_backend.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>

#include "common/error.h"
#include "gpu/ao_volume_builder.h"
#include "gpu/cl_context.h"
#include "gpu/gaussian_surface_mesher.h"
#include "gpu/rt_mesh_pass.h"

namespace ocular::gpu {

struct RtBackend::Impl {
  RtRenderer gl;
  std::unique_ptr<ClContext> cl;
  std::unique_ptr<AoVolumeBuilder> volume_builder;
  std::unique_ptr<GaussianSurfaceMesher> mesher;
  AoVolume volume;
  std::vector<GaussianSurfaceMesh> meshes;      // one per Gaussian surface, rebuilt per frame
  std::vector<std::vector<int32_t>> proxy_index; // per mesh vertex: its atom's AO proxy
  SceneGeometry ao_geometry;                     // glyphs + Gaussian atoms as spheres (object AO)

  void ensure_cl() {
    if (!cl) cl = std::make_unique<ClContext>();
  }
};

namespace {

// The object-space AO volume knows spheres and cylinders only: a Gaussian surface enters
// it as its atoms, each a sphere of its own isosurface radius alpha sqrt(-2 ln I) (the
// single-atom surface; capped at the cutoff radius), appended after the glyphs in the
// order of the surfaces' atoms: the order of RtMeshInput::proxies.
void add_gaussian_proxies(const SceneGeometry& g, SceneGeometry* out, std::vector<PrimitiveVolume>* proxies) {
  constexpr double kPi = 3.14159265358979323846;
  for (const GaussianSurfacePrim& s : g.gaussian_surfaces)
    for (const GaussianAtom& a : s.atoms) {
      const double r = std::min(single_atom_isosurface_radius_A(a.alpha_A, s.isovalue), s.cutoff_sigmas * a.alpha_A);
      const double rr = std::isfinite(r) && r > 0 ? r : 0.0;
      if (out) out->spheres.push_back({a.center, rr, a.color, a.atom_id});
      proxies->push_back({a.center, 4.0 / 3.0 * kPi * rr * rr * rr});
    }
}

}  // namespace

RtBackend::RtBackend() : impl_(std::make_unique<Impl>()) {}
RtBackend::~RtBackend() = default;

AoMethod realtime_ao_method(AoMethod m) { return m == AoMethod::Ray ? AoMethod::Object : m; }

Frame RtBackend::render(const SceneGeometry& geometry, const Camera& camera, const Scene& settings, AoMethod method,
                        RtStats* stats) {
  if (method == AoMethod::Ray)
    throw InputError("the real-time backend has no ray-traced AO: use --ao object|screen|darkening|none");
  if (!geometry.meshes.empty())
    throw InputError("the real-time backend draws the meshes of Gaussian surfaces it builds, not explicit meshes");
  if (!geometry.ses_surfaces.empty())
    throw InputError("the real-time backend does not draw the solvent excluded surface yet: use --backend ref");
  const auto t0 = std::chrono::steady_clock::now();
  Impl& I = *impl_;
  // Gaussian surfaces: OpenCL density map + marching cubes, one mesh per surface (the
  // renderer draws the triangles as they come; vertices are not welded).
  RtMeshInput mesh_input;
  double density_s = 0, mc_s = 0;
  const bool surfaces = !geometry.gaussian_surfaces.empty();
  if (surfaces) {
    I.ensure_cl();
    if (!I.mesher) I.mesher = std::make_unique<GaussianSurfaceMesher>(*I.cl);
    I.meshes.resize(geometry.gaussian_surfaces.size());
    I.proxy_index.resize(geometry.gaussian_surfaces.size());
    GaussianMeshOptions mo;
    mo.weld_vertices = false;
    int32_t proxy_base = 0;
    for (size_t k = 0; k < geometry.gaussian_surfaces.size(); ++k) {
      const GaussianSurfacePrim& s = geometry.gaussian_surfaces[k];
      I.meshes[k] = I.mesher->build(s, mo);
      density_s += I.meshes[k].stats.density_s;
      mc_s += I.meshes[k].stats.mc_s;
      std::vector<int32_t>& px = I.proxy_index[k];
      px = I.meshes[k].atom_index;
      for (int32_t& v : px) v = v >= 0 ? v + proxy_base : -1;
      proxy_base += int32_t(s.atoms.size());
      mesh_input.meshes.push_back({&I.meshes[k].mesh, &px});
    }
    add_gaussian_proxies(geometry, nullptr, &mesh_input.proxies);
  }
  double volume_s = 0;
  const AoVolume* volume = nullptr;
  if (method == AoMethod::Object) {
    I.ensure_cl();
    if (!I.volume_builder) I.volume_builder = std::make_unique<AoVolumeBuilder>(*I.cl);
    AoVolumeParams p;
    p.resolution = settings.ao.volume_resolution;
    const auto tv = std::chrono::steady_clock::now();
    if (surfaces) {
      I.ao_geometry.spheres = geometry.spheres;
      I.ao_geometry.cylinders = geometry.cylinders;
      I.ao_geometry.gaussian_surfaces.clear();
      std::vector<PrimitiveVolume> unused;
      add_gaussian_proxies(geometry, &I.ao_geometry, &unused);
      I.volume_builder->build(I.ao_geometry, p, &I.volume);
    } else {
      I.volume_builder->build(geometry, p, &I.volume);
    }
    volume_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - tv).count();
    volume = &I.volume;
  }
  if (stats) {
    stats->density_s = density_s;
    stats->mc_s = mc_s;
  }
  Frame f = I.gl.render(geometry, camera, settings, method, volume, surfaces ? &mesh_input : nullptr, stats);
  if (stats) {
    stats->ao_volume_s = volume_s;
    stats->cl_device = impl_->cl ? impl_->cl->describe() : "";
    stats->total_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  if (impl_->cl) f.metadata["ocular:cl_device"] = impl_->cl->describe();
  if (surfaces) {
    size_t tris = 0;
    for (const GaussianSurfaceMesh& m : I.meshes) tris += m.mesh.triangle_count();
    f.metadata["ocular:gaussian_surface"] =
        "rt: OpenCL density + marching cubes, " + std::to_string(tris) + " triangles, H=" +
        std::to_string(geometry.gaussian_surfaces[0].grid_spacing_A) + "A";
  }
  return f;
}

}  // namespace ocular::gpu
