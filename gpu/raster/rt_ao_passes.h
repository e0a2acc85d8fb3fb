// The rt backend's AO approximations, full-screen passes over the G-buffer that leave
// the AO factor in RenderTargets::ao[0] (1 on background pixels):
//   Object    - object-space AO from the density volume (Grottel et al. 2012)
//   Screen    - screen-space AO, normal-oriented hemisphere (Kajalin 2009) + depth-aware blur
//   Darkening - depth darkening, Gaussian of the linear depth (Luft et al. 2006)
//   None      - AO = 1
// The formulas and their fixed constants are documented at each shader and in
// rt_ao_passes.cpp.
#pragma once
#include <vector>

#include "common/scene/scene.h"
#include "gpu/layout/ao_volume.h"
#include "gpu/raster/gl_objects.h"
#include "gpu/raster/gl_program.h"
#include "gpu/raster/rt_gbuffer.h"
#include "gpu/raster/rt_view.h"

namespace ocular::rt {

// Fixed constants of the screen-space AO (not scene parameters).
constexpr double SSAO_BIAS_FRACTION = 0.02;             // depth bias = 0.02 * ssao_radius_A
constexpr double SSAO_BLUR_DEPTH_FRACTION = 0.5;        // blur neighbours within 0.5 * ssao_radius_A in depth
constexpr int DARKENING_MAX_RADIUS_PX = 127;            // Gaussian taps: ceil(3 sigma), at most this

// The hemisphere kernel of the screen-space AO: `n` points in the unit hemisphere
// (z > 0), xyz + 0 padding, deterministic.
std::vector<float> ssao_kernel(int n);
// Normalized half Gaussian weights w[0..R], R = min(ceil(3 sigma), DARKENING_MAX_RADIUS_PX),
// w[0] + 2 sum_{k>=1} w[k] = 1 (sigma <= 0: R = 0, w[0] = 1).
std::vector<float> darkening_weights(double sigma_px);

class AoPasses {
 public:
  AoPasses();  // compiles the AO programs

  // Throws InputError for parameters a method cannot use (only the chosen method's).
  static void validate(AoMethod method, const AoSpec& spec, const AoVolume* volume);

  void run(AoMethod method, const AoSpec& spec, const RtView& view, RenderTargets& targets,
           const AoVolume* volume, const std::vector<PrimitiveVolume>& primitives);
  int program_builds() const { return 5; }

 private:
  void object_space(const AoSpec& spec, const RtView& view, RenderTargets& t, const AoVolume& volume,
                    const std::vector<PrimitiveVolume>& primitives);
  void screen_space(const AoSpec& spec, RenderTargets& t);
  void darkening(const AoSpec& spec, RenderTargets& t);
  void full_screen(const GlProgram& program, GLuint fbo, const RenderTargets& t) const;

  GlProgram object_, screen_, blur_, darkening_x_, darkening_ao_;
  GlVertexArray vao_;
  GlTexture volume_texture_;
  int volume_dims_[3] = {0, 0, 0};
  GlStorageBuffer kernel_, primitive_ao_;
};

}  // namespace ocular::rt
