#include "gpu/rt_backend.h"

#include <chrono>
#include <optional>

#include "common/error.h"
#include "gpu/ao_volume_builder.h"
#include "gpu/cl_context.h"

namespace ocular::gpu {

struct RtBackend::Impl {
  RtRenderer gl;
  std::unique_ptr<ClContext> cl;
  std::unique_ptr<AoVolumeBuilder> volume_builder;
  AoVolume volume;
};

RtBackend::RtBackend() : impl_(std::make_unique<Impl>()) {}
RtBackend::~RtBackend() = default;

AoMethod realtime_ao_method(AoMethod m) { return m == AoMethod::Ray ? AoMethod::Object : m; }

Frame RtBackend::render(const SceneGeometry& geometry, const Camera& camera, const Scene& settings, AoMethod method,
                        RtStats* stats) {
  if (method == AoMethod::Ray)
    throw InputError("the real-time backend has no ray-traced AO: use --ao object|screen|darkening|none");
  if (!geometry.gaussian_surfaces.empty())
    throw InputError("the real-time backend cannot render Gaussian surfaces yet (representation \"gaussian\")");
  const auto t0 = std::chrono::steady_clock::now();
  double volume_s = 0;
  const AoVolume* volume = nullptr;
  if (method == AoMethod::Object) {
    if (!impl_->cl) {
      impl_->cl = std::make_unique<ClContext>();
      impl_->volume_builder = std::make_unique<AoVolumeBuilder>(*impl_->cl);
    }
    AoVolumeParams p;
    p.resolution = settings.ao.volume_resolution;
    const auto tv = std::chrono::steady_clock::now();
    impl_->volume_builder->build(geometry, p, &impl_->volume);
    volume_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - tv).count();
    volume = &impl_->volume;
  }
  Frame f = impl_->gl.render(geometry, camera, settings, method, volume, stats);
  if (stats) {
    stats->ao_volume_s = volume_s;
    stats->cl_device = impl_->cl ? impl_->cl->describe() : "";
    stats->total_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  if (impl_->cl) f.metadata["ocular:cl_device"] = impl_->cl->describe();
  return f;
}

}  // namespace ocular::gpu
