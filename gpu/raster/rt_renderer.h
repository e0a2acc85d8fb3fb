// The real-time backend ("rt"): OpenGL 4.5 glyph ray casting into a G-buffer, an AO
// approximation pass (object-space, screen-space, depth darkening, or none), local
// lighting with the shared formula (common/render/shading.h mirrored in GLSL), readback into
// the same Frame as the reference (common/render/frame.h).
#pragma once
#include <memory>
#include <string>

#include "common/render/camera.h"
#include "common/render/frame.h"
#include "common/scene/geometry.h"
#include "common/scene/scene.h"
#include "gpu/layout/ao_volume.h"
#include "gpu/layout/rt_stats.h"
#include "gpu/raster/rt_mesh_pass.h"

namespace ocular::rt {

// Owns a headless EGL/OpenGL 4.5 core context and everything on it. The shader
// programs are built once, in the constructor; render targets are allocated on the
// first render of a size and reused while the size stays the same. Not thread safe:
// use one renderer per thread (render() makes its context current on the caller's thread).
class RtRenderer {
 public:
  RtRenderer();  // creates the EGL/GL context and builds the programs; DeviceError on failure
  ~RtRenderer();
  RtRenderer(const RtRenderer&) = delete;
  RtRenderer& operator=(const RtRenderer&) = delete;

  // Renders the Frame for `camera` (its width x height). `method`: Object (needs
  // `volume`, the density volume of ao_volume.h), Screen, Darkening, None; Ray throws
  // InputError ("rt has no ray AO"). Settings used: lights, material, image.background,
  // ao (the chosen method's parameters) and aovs (planes not requested stay empty).
  // stats->ao_volume_s and cl_device are left for the caller (the volume is its input).
  Frame render(const SceneGeometry& geometry, const Camera& camera, const Scene& settings, AoMethod method,
               const AoVolume* volume, RtStats* stats = nullptr);
  // The same with triangle meshes (the Gaussian surfaces, gpu/raster/rt_mesh_pass.h) and solvent
  // excluded surfaces (RtMeshInput::ses, gpu/raster/rt_ses_pass.h) drawn into the G-buffer after
  // the glyphs, in that order; `meshes` may be null. With object-space AO, `volume` must
  // hold the meshes' and SES' proxies after the glyphs (rt_backend.cpp does this).
  // stats->density_s, mc_s and ses_build_s are left for the caller, like ao_volume_s.
  Frame render(const SceneGeometry& geometry, const Camera& camera, const Scene& settings, AoMethod method,
               const AoVolume* volume, const RtMeshInput* meshes, RtStats* stats);

  const std::string& gl_renderer() const;
  const std::string& gl_version() const;
  // Steady-state counters: programs built (constant after construction) and render
  // target allocations (one per distinct consecutive image size).
  int program_builds() const;
  int target_allocations() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ocular::rt
