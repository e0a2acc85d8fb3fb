// The rt backend's Solvent Excluded Surface pass: the patch buffers of
// gpu/layout/ses_patches_gpu.h (written by the OpenCL Contour-Buildup) as SSBOs, ray cast in
// single precision by three glyph kinds drawn after the meshes into the same G-buffer
// (gpu/raster/rt_gbuffer.h) with the depth test:
//  - convex: one quad per non-buried atom over its van der Waals sphere; the front hit,
//    rejected inside any of its caps (shaders/ses_convex_fs.glsl);
//  - saddle: one quad per torus arc over a sphere bounding the patch; ray-torus quartic
//    (shaders/quartic.glsl), first real root on the patch (shaders/ses_saddle_fs.glsl);
//  - concave: one quad per fixed probe over the probe sphere; near then far hit, inside the
//    contact triangle and outside the overlapping probes' balls (shaders/ses_concave_fs.glsl).
// Colors and atom ids follow common/scene/ses_surface.h. The primitive index of an SES fragment
// is prim_base + proxy_base + (index of its atom): the atom's sphere proxy in the
// object-space AO (rt_backend.cpp appends them after the glyphs and the Gaussian atoms).
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

#include "common/base/vec3.h"
#include "gpu/raster/gl_objects.h"
#include "gpu/raster/gl_program.h"
#include "gpu/raster/rt_gbuffer.h"
#include "gpu/raster/rt_mesh_pass.h"
#include "gpu/layout/ses_patches_gpu.h"

namespace ocular::rt {

class SesPass {
 public:
  SesPass();  // compiles the three programs

  // Uploads every SES of `input` (its `ses` items). `local_origin`: the view's; each
  // item's patches are shifted from their own origin to it (in double). `prim_base`: the
  // number of glyph primitives.
  void upload(const RtMeshInput& input, const Vec3d& local_origin, int32_t prim_base);
  // Draws into targets' G-buffer (cleared by the glyph pass; View block bound).
  void draw(RenderTargets& targets) const;

  size_t convex_count() const { return convex_; }  // non-buried atoms
  size_t torus_count() const { return tori_; }
  size_t probe_count() const { return probes_; }
  int program_builds() const { return 3; }

 private:
  struct Surface {
    GlStorageBuffer atoms, caps, tori, probes, overlaps;
    size_t atom_count = 0, torus_count = 0, probe_count = 0;
    float shift[3] = {0, 0, 0};
    int32_t prim_base = 0;
  };
  GlProgram convex_program_, saddle_program_, concave_program_;
  GlVertexArray vao_;
  std::vector<Surface> surfaces_;  // kept across frames (buffers reused)
  size_t used_ = 0;
  size_t convex_ = 0, tori_ = 0, probes_ = 0;
};

}  // namespace ocular::rt
