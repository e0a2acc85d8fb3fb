// The real-time backend ("rt") as one door: the shared geometry, a camera, the scene's
// settings and one RenderSpec in, a Frame out, like the reference (cpu_ref/ref_backend.h).
// OpenCL (object-space AO volume, Gaussian density + marching cubes, SES Contour-Buildup)
// and OpenGL 4.5 through EGL (glyph ray casting, AO passes, shading); the contexts are
// created once and reused across frames. Nothing outside gpu/ includes its internals
// (gpu/layout/, gpu/compute/, gpu/raster/), and this header pulls in neither OpenCL nor GL.
#pragma once
#include <cstddef>
#include <memory>

#include "common/base/triangle_mesh.h"
#include "common/render/camera.h"
#include "common/render/frame.h"
#include "common/scene/gaussian_surface.h"
#include "common/scene/geometry.h"
#include "common/scene/scene.h"
#include "gpu/layout/rt_stats.h"

namespace ocular::rt {

using Stats = RtStats;

class Backend {
 public:
  Backend();  // the EGL/GL context; OpenCL only when a frame first needs it
  ~Backend();
  Backend(const Backend&) = delete;
  Backend& operator=(const Backend&) = delete;

  // The AO method is settings.ao.method: Object, Screen, Darkening or None (Ray is the
  // reference's: InputError; realtime_ao_method maps it). `spec` is the same RenderSpec
  // the reference takes; rt renders one frame and uses none of its fields yet.
  // A Gaussian mesh, SES patch set or AO volume whose input (atoms, parameters, and for the
  // SES the view's local origin) equals the previous frame's is kept, not rebuilt
  // (Stats::gaussian_reused, ses_reused, ao_volume_reused say which).
  Frame render(const SceneGeometry& geometry, const Camera& camera, const Scene& settings, const RenderSpec& spec,
               Stats* stats = nullptr);
  // Drops what render() kept: the next frame builds everything (benchmarks of the build).
  void clear_kept();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// The AO approximation rt uses for a scene whose method is `m`: the method itself, or
// object-space AO for `ray` (the reference's own, which rt cannot do).
AoMethod realtime_ao_method(AoMethod m);

// rt's Gaussian surface as a mesh, for the area command, mesh export and the validation
// harness: the OpenCL density map and marching cubes on the surface's DensityGridLayout,
// vertices welded, with colors and atom ids. Creates an OpenCL context
// (OCULAR_CL_DEVICE honoured); DeviceError without OpenCL, InputError for a bad surface.
struct GaussianMeshTimings {
  DensityGridLayout layout;  // the grid sampled
  double density_s = 0;      // density map: host setup + kernel
  double mc_s = 0;           // marching cubes: device steps + readback + weld
};
TriangleMesh gaussian_surface_mesh(const GaussianSurfacePrim& surface, GaussianMeshTimings* timings = nullptr);

}  // namespace ocular::rt
