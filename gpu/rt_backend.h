// The real-time backend as one call: the OpenCL density volume (object-space AO only)
// and the OpenGL renderer, created once and reused across frames.
#pragma once
#include <memory>

#include "common/render/camera.h"
#include "common/render/frame.h"
#include "common/scene/geometry.h"
#include "common/scene/scene.h"
#include "gpu/raster/rt_renderer.h"

namespace ocular::gpu {

class RtBackend {
 public:
  RtBackend();  // the EGL/GL context; OpenCL only when object-space AO is first asked for
  ~RtBackend();
  RtBackend(const RtBackend&) = delete;
  RtBackend& operator=(const RtBackend&) = delete;

  // `method`: Object, Screen, Darkening or None (Ray is the reference's: InputError).
  Frame render(const SceneGeometry& geometry, const Camera& camera, const Scene& settings, AoMethod method,
               RtStats* stats = nullptr);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// The AO approximation rt uses for a scene whose method is `m`: the method itself, or
// object-space AO for `ray` (the reference's own, which rt cannot do).
AoMethod realtime_ao_method(AoMethod m);

}  // namespace ocular::gpu
