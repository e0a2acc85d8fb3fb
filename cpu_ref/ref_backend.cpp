#include "cpu_ref/ref_backend.h"
#include "common/render/frame_memory.h"

#include "cpu_ref/render/embree_scene.h"
#include "cpu_ref/render/reference_renderer.h"

namespace ocular::ref {

struct Backend::Impl {
  EmbreeDevice device;
  SesPatchCache ses;  // the last render's solvent excluded surfaces, with their input
};

Backend::Backend() : impl_(std::make_unique<Impl>()) {}
Backend::~Backend() = default;

void Backend::clear_kept() { impl_->ses.clear(); }

Frame Backend::render(const SceneGeometry& geometry, const Camera& camera, const Scene& settings,
                      const RenderSpec& spec, Stats* stats, const RenderOptions& options) {
  check_frame_memory(camera.width(), camera.height(), "ref");
  const EmbreeScene scene(impl_->device, geometry, options.meshes, &impl_->ses);
  ReferenceStats rs;
  Frame frame = render_reference(scene, camera, settings, spec, &rs, options.interrupter);
  if (stats) {
    static_cast<ReferenceStats&>(*stats) = rs;
    stats->bvh_build_s = scene.build_seconds();
    stats->primitives = scene.primitive_count();
    stats->ses_reused = scene.ses_reused();
  }
  return frame;
}

}  // namespace ocular::ref
