// The rt backend's render targets and its glyph pass: primitives uploaded relative to
// the local origin (rt_view.h), spheres as screen-aligned quads and cylinders as their
// oriented bounding boxes, each fragment ray casting its pixel's camera ray.
//
// G-buffer (all W x H, row 0 at the bottom as GL stores it):
//   unit 0  normal_t  RGBA32F  xyz world normal facing the viewer, w = t along the ray (A),
//                              0 = background (the Z AOV; orthographic: from the image plane)
//   unit 1  albedo    RGBA32F  rgb linear albedo, a = 1 covered / 0 background
//   unit 2  ids       RG32I    x atom id, y primitive index (spheres 0..S-1, then
//                              cylinders S..S+C-1); -1 = background
//   unit 5  lin_depth R32F     view depth of the hit (A, along the view direction), -1 = background
//           depth     DEPTH32F window depth of the hit (projection of rt_view.h)
// AO and shading targets: ao[0], ao[1] R32F (ping-pong; ao[0] holds the final AO),
// color RGBA32F (the shaded, composited image).
#pragma once
#include <cstdint>
#include <vector>

#include "common/scene/geometry.h"
#include "gpu/layout/glyph_layout.h"
#include "gpu/raster/gl_objects.h"
#include "gpu/raster/gl_program.h"
#include "gpu/raster/rt_view.h"

namespace ocular::rt {

// SSBO element layouts (std430): gpu/layout/glyph_layout.h, shared with the shaders.
static_assert(sizeof(SphereGpu) == 48, "std430 Sphere");
static_assert(sizeof(CylinderGpu) == 64, "std430 Cylinder");

struct RenderTargets {
  int width = 0, height = 0;
  GlTexture normal_t, albedo, ids, lin_depth, depth, ao[2], color;
  GlFramebuffer gbuffer_fbo, ao_fbo[2], color_fbo;
  int allocations = 0;  // how many times the targets were (re)allocated

  // Allocates the targets for w x h; a no-op when the size is unchanged.
  void ensure(int w, int h);
};

// Per primitive, in G-buffer primitive-index order: where its volume sits, for the
// object-space AO's self-occlusion correction (world space, double).
struct PrimitiveVolume {
  Vec3d center;   // sphere center, cylinder midpoint
  double volume;  // 4/3 pi r^3, pi r^2 L
};

class GlyphPass {
 public:
  GlyphPass();  // compiles the glyph programs

  // Uploads the primitives relative to `local_origin`; primitives that have no surface
  // (radius <= 0, zero-length cylinders, non-finite input) are dropped, as the reference
  // never hits them either.
  void upload(const SceneGeometry& geometry, const Vec3d& local_origin);
  // Clears the G-buffer and draws all glyphs (the View block must be bound).
  void draw(RenderTargets& targets) const;

  size_t sphere_count() const { return sphere_count_; }
  size_t cylinder_count() const { return cylinder_count_; }
  const std::vector<PrimitiveVolume>& volumes() const { return volumes_; }
  int program_builds() const { return 2; }

 private:
  GlProgram sphere_program_, cylinder_program_;
  GlVertexArray vao_;
  GlStorageBuffer spheres_, cylinders_;
  size_t sphere_count_ = 0, cylinder_count_ = 0;
  std::vector<PrimitiveVolume> volumes_;
};

}  // namespace ocular::rt
