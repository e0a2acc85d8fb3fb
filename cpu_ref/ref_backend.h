// The reference backend ("ref") as one door: the shared geometry, a camera, the scene's
// settings (lights, material, image, AO, AOV requests) and one RenderSpec in, a Frame out.
// Embree 3 + TBB, every hit recomputed in double precision, Monte-Carlo AO with a
// per-pixel standard error (cpu_ref/render/reference_renderer.h has the sampling).
// Nothing outside cpu_ref/ includes the renderer's internals (cpu_ref/render/).
#pragma once
#include <cstddef>
#include <memory>
#include <vector>

#include "common/base/interrupter.h"
#include "common/base/triangle_mesh.h"
#include "common/render/camera.h"
#include "common/render/frame.h"
#include "common/scene/geometry.h"
#include "common/scene/scene.h"
#include "cpu_ref/render/reference_stats.h"

namespace ocular::ref {

struct Stats : ReferenceStats {
  double bvh_build_s = 0;  // lowering the geometry into Embree (BVH build)
  size_t primitives = 0;   // spheres, cylinders, Gaussian surfaces, mesh triangles, SES patches
  size_t ses_reused = 0;   // SES kept from the previous render (input unchanged: not built again)
};

struct RenderOptions {
  Interrupter* interrupter = nullptr;  // asked between passes; shown the progress
  // Explicit triangle meshes drawn with the geometry (Embree triangles, hits recomputed in
  // double precision). No representation makes them: the validation harness gives the
  // reference the real-time backend's own mesh of a Gaussian surface, to tell the mesh's
  // (discretization) error from the rasterizer's.
  std::vector<TriangleMesh> meshes;
};

class Backend {
 public:
  Backend();  // the Embree device; DeviceError on failure
  ~Backend();
  Backend(const Backend&) = delete;
  Backend& operator=(const Backend&) = delete;

  // Renders `geometry` as `camera` sees it (its width x height). AO is traced when
  // settings.ao.method is Ray and is 1 otherwise. InputError for a bad spec. A solvent
  // excluded surface whose input equals the previous render's is not built again.
  Frame render(const SceneGeometry& geometry, const Camera& camera, const Scene& settings, const RenderSpec& spec,
               Stats* stats = nullptr, const RenderOptions& options = {});
  // Drops the surfaces render() kept: the next render builds everything.
  void clear_kept();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ocular::ref
