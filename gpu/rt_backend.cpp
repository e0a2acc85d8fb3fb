#include "gpu/rt_backend.h"
#include "common/render/frame_memory.h"
#include "common/base/math.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>

#include "common/base/error.h"
#include "common/base/last_built.h"
#include "gpu/compute/ao_volume_builder.h"
#include "gpu/compute/cl_context.h"
#include "gpu/compute/gaussian_surface_mesher.h"
#include "gpu/raster/rt_mesh_pass.h"
#include "gpu/raster/rt_renderer.h"
#include "gpu/raster/rt_view.h"
#include "gpu/compute/ses_contour_buildup_cl.h"

namespace ocular::rt {

struct Backend::Impl {
  RtRenderer gl;
  std::unique_ptr<ClContext> cl;
  std::unique_ptr<AoVolumeBuilder> volume_builder;
  std::unique_ptr<GaussianSurfaceMesher> mesher;
  // What is built per frame is kept with its exact input (common/base/last_built.h): a
  // surface or AO volume whose input did not change since the last frame is not rebuilt.
  LastBuilt<SceneGeometry, AoVolume> volume;     // input: the glyphs and atom proxies
  int volume_resolution = 0;                     // of the kept volume
  std::vector<LastBuilt<GaussianSurfacePrim, GaussianSurfaceMesh>> meshes;  // one per Gaussian surface
  std::vector<std::vector<int32_t>> proxy_index; // per mesh vertex: its atom's AO proxy
  std::unique_ptr<SesContourBuildupCl> ses_builder;
  std::vector<LastBuilt<std::pair<SesSurfacePrim, Vec3d>, SesPatchBuffers>> ses_patches;  // one per SES
  SceneGeometry ao_geometry;                     // glyphs + Gaussian and SES atoms as spheres (object AO)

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
  for (const GaussianSurfacePrim& s : g.gaussian_surfaces)
    for (const GaussianAtom& a : s.atoms) {
      const double r = std::min(single_atom_isosurface_radius_A(a.alpha_A, s.isovalue), s.cutoff_sigmas * a.alpha_A);
      const double rr = std::isfinite(r) && r > 0 ? r : 0.0;
      if (out) out->spheres.push_back({a.center, rr, a.color, a.atom_id});
      proxies->push_back({a.center, 4.0 / 3.0 * kPi * rr * rr * rr});
    }
}

// SES atoms enter the object-space AO as their van der Waals spheres, after the Gaussian
// atoms, in the order of the surfaces' atoms (RtMeshInput::SesItem::proxy_base).
void add_ses_proxies(const SceneGeometry& g, SceneGeometry* out, std::vector<PrimitiveVolume>* proxies) {
  for (const SesSurfacePrim& s : g.ses_surfaces)
    for (const SesAtom& a : s.atoms) {
      const double r = std::isfinite(a.radius_A) && a.radius_A > 0 ? a.radius_A : 0.0;
      if (out) out->spheres.push_back({a.center, r, a.color, a.atom_id});
      proxies->push_back({a.center, 4.0 / 3.0 * kPi * r * r * r});
    }
}

}  // namespace

Backend::Backend() : impl_(std::make_unique<Impl>()) {}
Backend::~Backend() = default;

void Backend::clear_kept() {
  impl_->volume.clear();
  impl_->meshes.clear();
  impl_->ses_patches.clear();
}

AoMethod realtime_ao_method(AoMethod m) { return m == AoMethod::Ray ? AoMethod::Object : m; }

Frame Backend::render(const SceneGeometry& geometry, const Camera& camera, const Scene& settings, const RenderSpec&,
                      Stats* stats) {
  check_frame_memory(camera.width(), camera.height(), "rt");
  const AoMethod method = settings.ao.method;
  if (method == AoMethod::Ray)
    throw InputError("the real-time backend has no ray-traced AO: use --ao object|screen|darkening|none");
  const auto t0 = std::chrono::steady_clock::now();
  Impl& I = *impl_;
  // Gaussian surfaces: OpenCL density map + marching cubes, one mesh per surface (the
  // renderer draws the triangles as they come; vertices are not welded).
  RtMeshInput mesh_input;
  double density_s = 0, mc_s = 0;
  size_t gaussian_reused = 0, ses_reused = 0;
  bool volume_reused = false;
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
      bool reused = false;
      const GaussianSurfaceMesh& m = I.meshes[k].get(s, [&] { return I.mesher->build(s, mo); }, &reused);
      if (reused) {
        ++gaussian_reused;
      } else {
        density_s += m.stats.density_s;
        mc_s += m.stats.mc_s;
      }
      std::vector<int32_t>& px = I.proxy_index[k];
      px = m.atom_index;
      for (int32_t& v : px) v = v >= 0 ? v + proxy_base : -1;
      proxy_base += int32_t(s.atoms.size());
      mesh_input.meshes.push_back({&m.mesh, &px});
    }
    add_gaussian_proxies(geometry, nullptr, &mesh_input.proxies);
  }
  // Solvent excluded surfaces: OpenCL Contour-Buildup, patches relative to the local
  // origin the renderer's view uses (the same bounds give the same origin).
  double ses_build_s = 0;
  const bool ses = !geometry.ses_surfaces.empty();
  if (ses) {
    I.ensure_cl();
    if (!I.ses_builder) I.ses_builder = std::make_unique<SesContourBuildupCl>(*I.cl);
    const Vec3d local_origin = make_rt_view(camera, geometry.bounds()).local_origin;
    I.ses_patches.resize(geometry.ses_surfaces.size());
    const auto ts = std::chrono::steady_clock::now();
    int32_t proxy_base = int32_t(mesh_input.proxies.size());
    for (size_t k = 0; k < geometry.ses_surfaces.size(); ++k) {
      const SesSurfacePrim& s = geometry.ses_surfaces[k];
      bool reused = false;
      const SesPatchBuffers& b =
          I.ses_patches[k].get({s, local_origin}, [&] { return I.ses_builder->build(s, local_origin); }, &reused);
      ses_reused += reused;
      mesh_input.ses.push_back({&b, local_origin, proxy_base});
      proxy_base += int32_t(s.atoms.size());
    }
    ses_build_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - ts).count();
    add_ses_proxies(geometry, nullptr, &mesh_input.proxies);
  }
  double volume_s = 0;
  const AoVolume* volume = nullptr;
  if (method == AoMethod::Object) {
    I.ensure_cl();
    if (!I.volume_builder) I.volume_builder = std::make_unique<AoVolumeBuilder>(*I.cl);
    AoVolumeParams p;
    p.resolution = settings.ao.volume_resolution;
    if (p.resolution != I.volume_resolution) I.volume.clear();
    I.volume_resolution = p.resolution;
    const auto tv = std::chrono::steady_clock::now();
    const SceneGeometry* input = &geometry;
    if (surfaces || ses) {
      I.ao_geometry.spheres = geometry.spheres;
      I.ao_geometry.cylinders = geometry.cylinders;
      I.ao_geometry.gaussian_surfaces.clear();
      I.ao_geometry.ses_surfaces.clear();
      std::vector<PrimitiveVolume> unused;
      add_gaussian_proxies(geometry, &I.ao_geometry, &unused);
      add_ses_proxies(geometry, &I.ao_geometry, &unused);
      input = &I.ao_geometry;
    }
    volume = &I.volume.get(*input, [&] { return I.volume_builder->build(*input, p); }, &volume_reused);
    volume_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - tv).count();
  }
  if (stats) {
    stats->density_s = density_s;
    stats->mc_s = mc_s;
    stats->ses_build_s = ses_build_s;
    stats->gaussian_reused = gaussian_reused;
    stats->ses_reused = ses_reused;
    stats->ao_volume_reused = volume_reused;
  }
  Frame f = I.gl.render(geometry, camera, settings, method, volume, surfaces || ses ? &mesh_input : nullptr, stats);
  if (stats) {
    stats->ao_volume_s = volume_s;
    stats->cl_device = impl_->cl ? impl_->cl->describe() : "";
    stats->total_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  if (impl_->cl) f.metadata["ocular:cl_device"] = impl_->cl->describe();
  if (surfaces) {
    size_t tris = 0;
    for (const RtMeshInput::Item& m : mesh_input.meshes) tris += m.mesh->triangle_count();
    f.metadata["ocular:gaussian_surface"] =
        "rt: OpenCL density + marching cubes, " + std::to_string(tris) + " triangles, H=" +
        std::to_string(geometry.gaussian_surfaces[0].grid_spacing_A) + "A";
  }
  if (ses) {
    size_t tori = 0, probes = 0;
    for (const RtMeshInput::SesItem& b : mesh_input.ses) {
      tori += b.patches->tori.size();
      probes += b.patches->probes.size();
    }
    f.metadata["ocular:ses_surface"] =
        "rt: OpenCL Contour-Buildup + GLSL ray casting (float), " + std::to_string(tori) + " saddle arcs, " +
        std::to_string(probes) + " concave patches, probe=" + std::to_string(geometry.ses_surfaces[0].probe_A) + "A";
  }
  return f;
}

TriangleMesh gaussian_surface_mesh(const GaussianSurfacePrim& surface, GaussianMeshTimings* timings) {
  ClContext cl;
  GaussianSurfaceMesher m(cl);
  GaussianSurfaceMesh r = m.build(surface);
  if (timings) *timings = {r.stats.layout, r.stats.density_s, r.stats.mc_s};
  return std::move(r.mesh);
}

}  // namespace ocular::rt
