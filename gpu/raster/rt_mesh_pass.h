// The rt backend's triangle-mesh pass (the Gaussian surface): meshes drawn after the
// glyphs into the same G-buffer (gpu/raster/rt_gbuffer.h) with the depth test, so that glyphs
// and surfaces occlude each other; then the AO passes and the shading treat their pixels
// like any other. Per vertex: local position (origin_A + position - the view's local
// origin, in double, then float), world normal, linear color, atom id and primitive
// index. The primitive index of a mesh fragment is that of its atom's proxy in the
// object-space AO (gpu/rt_backend.cpp: the atoms of the Gaussian surfaces are proxies
// after the glyphs), so the AO pass's self-occlusion correction has an entry for it.
#pragma once
#include <cstdint>
#include <vector>

#include "common/base/triangle_mesh.h"
#include "common/base/vec3.h"
#include "gpu/raster/gl_objects.h"
#include "gpu/raster/gl_program.h"
#include "gpu/raster/rt_gbuffer.h"
#include "gpu/layout/ses_patches_gpu.h"

namespace ocular::rt {

// What the renderer draws besides the glyphs.
struct RtMeshInput {
  struct Item {
    const TriangleMesh* mesh = nullptr;
    // Per vertex: the index of its atom among `proxies` (-1: none; then proxy 0 stands in).
    const std::vector<int32_t>* proxy_index = nullptr;
  };
  std::vector<Item> meshes;
  // Solvent excluded surfaces (gpu/raster/rt_ses_pass.h), drawn after the meshes.
  struct SesItem {
    const SesPatchBuffers* patches = nullptr;
    Vec3d local_origin;      // the origin the patches are relative to (world, A)
    int32_t proxy_base = 0;  // index among `proxies` of the proxy of its atom 0 (atoms in order)
  };
  std::vector<SesItem> ses;
  // Object-space AO proxies of the meshes' and the SES' atoms, after the glyphs' primitives.
  std::vector<PrimitiveVolume> proxies;
  bool empty() const { return meshes.empty() && ses.empty(); }
};

struct MeshVertexGpu {
  float position[3];
  float normal[3];
  float color[3];
  int32_t ids[2];  // atom id, primitive index
};
static_assert(sizeof(MeshVertexGpu) == 44, "vertex layout");

class MeshPass {
 public:
  MeshPass();  // compiles the program

  // `prim_base`: the number of glyph primitives (mesh primitive = prim_base + proxy index).
  void upload(const RtMeshInput& input, const Vec3d& local_origin, int32_t prim_base);
  // Draws into targets' G-buffer (already cleared by the glyph pass; View block bound).
  void draw(RenderTargets& targets) const;
  size_t triangle_count() const { return index_count_ / 3; }
  int program_builds() const { return 1; }

 private:
  GlProgram program_;
  GlVertexArray vao_;
  GlBuffer vertices_, indices_;
  size_t vertex_cap_ = 0, index_cap_ = 0, index_count_ = 0;
  std::vector<MeshVertexGpu> staging_;
  std::vector<uint32_t> staging_indices_;
};

}  // namespace ocular::rt
