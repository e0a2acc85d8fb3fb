#include "gpu/raster/rt_gbuffer.h"
#include "gpu/layout/pack_float4.h"
#include "common/base/math.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "common/base/error.h"

namespace ocular::rt {

namespace {


void attach_or_throw(GLuint fbo, const char* what) {
  GLenum status = glCheckNamedFramebufferStatus(fbo, GL_FRAMEBUFFER);
  if (status == GL_FRAMEBUFFER_COMPLETE) return;
  char code[16];
  std::snprintf(code, sizeof code, "0x%04x", unsigned(status));
  throw DeviceError(std::string("GL: incomplete framebuffer (") + what + ", status " + code + ")");
}

}  // namespace

void RenderTargets::ensure(int w, int h) {
  if (w == width && h == height && gbuffer_fbo) return;
  GLint max_size = 0;
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &max_size);
  if (w <= 0 || h <= 0 || w > max_size || h > max_size)
    throw DeviceError("GL: image size " + std::to_string(w) + "x" + std::to_string(h) +
                      " outside the device's texture limit " + std::to_string(max_size));
  width = w;
  height = h;
  normal_t = make_texture_2d(GL_RGBA32F, w, h);
  albedo = make_texture_2d(GL_RGBA32F, w, h);
  ids = make_texture_2d(GL_RG32I, w, h);
  lin_depth = make_texture_2d(GL_R32F, w, h);
  depth = make_texture_2d(GL_DEPTH_COMPONENT32F, w, h);
  for (GlTexture& t : ao) t = make_texture_2d(GL_R32F, w, h);
  color = make_texture_2d(GL_RGBA32F, w, h);

  gbuffer_fbo = make_framebuffer();
  glNamedFramebufferTexture(gbuffer_fbo.get(), GL_COLOR_ATTACHMENT0, normal_t.get(), 0);
  glNamedFramebufferTexture(gbuffer_fbo.get(), GL_COLOR_ATTACHMENT1, albedo.get(), 0);
  glNamedFramebufferTexture(gbuffer_fbo.get(), GL_COLOR_ATTACHMENT2, ids.get(), 0);
  glNamedFramebufferTexture(gbuffer_fbo.get(), GL_COLOR_ATTACHMENT3, lin_depth.get(), 0);
  glNamedFramebufferTexture(gbuffer_fbo.get(), GL_DEPTH_ATTACHMENT, depth.get(), 0);
  const GLenum bufs[4] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1, GL_COLOR_ATTACHMENT2, GL_COLOR_ATTACHMENT3};
  glNamedFramebufferDrawBuffers(gbuffer_fbo.get(), 4, bufs);
  attach_or_throw(gbuffer_fbo.get(), "G-buffer");
  for (int k = 0; k < 2; ++k) {
    ao_fbo[k] = make_framebuffer();
    glNamedFramebufferTexture(ao_fbo[k].get(), GL_COLOR_ATTACHMENT0, ao[k].get(), 0);
    glNamedFramebufferDrawBuffer(ao_fbo[k].get(), GL_COLOR_ATTACHMENT0);
    attach_or_throw(ao_fbo[k].get(), "AO");
  }
  color_fbo = make_framebuffer();
  glNamedFramebufferTexture(color_fbo.get(), GL_COLOR_ATTACHMENT0, color.get(), 0);
  glNamedFramebufferDrawBuffer(color_fbo.get(), GL_COLOR_ATTACHMENT0);
  attach_or_throw(color_fbo.get(), "color");
  gl_check("allocating render targets");
  ++allocations;
}

GlyphPass::GlyphPass()
    : sphere_program_("sphere_glyph_vs.glsl", "sphere_glyph_fs.glsl"),
      cylinder_program_("cylinder_glyph_vs.glsl", "cylinder_glyph_fs.glsl"),
      vao_(make_vertex_array()) {
  GLint vs_blocks = 0;
  glGetIntegerv(GL_MAX_VERTEX_SHADER_STORAGE_BLOCKS, &vs_blocks);
  if (vs_blocks < 2)
    throw DeviceError("GL: the glyph pass needs 2 shader storage blocks in vertex shaders, the device has " +
                      std::to_string(vs_blocks));
}

void GlyphPass::upload(const SceneGeometry& g, const Vec3d& origin) {
  std::vector<SphereGpu> spheres;
  std::vector<CylinderGpu> cylinders;
  spheres.reserve(g.spheres.size());
  cylinders.reserve(g.cylinders.size());
  volumes_.clear();
  for (const SpherePrim& s : g.spheres) {
    if (!(s.radius > 0) || !std::isfinite(s.radius) || !is_finite(s.center)) continue;
    SphereGpu e{};
    pack_float4(e.center_radius, s.center - origin, s.radius);
    e.color[0] = s.color.r;
    e.color[1] = s.color.g;
    e.color[2] = s.color.b;
    e.ids[0] = s.atom_id;
    spheres.push_back(e);
    volumes_.push_back({s.center, 4.0 / 3.0 * kPi * s.radius * s.radius * s.radius});
  }
  for (const CylinderPrim& c : g.cylinders) {
    const double len = length(c.p1 - c.p0);
    if (!(c.radius > 0) || !std::isfinite(c.radius) || !is_finite(c.p0) || !is_finite(c.p1) || !(len > 0))
      continue;
    CylinderGpu e{};
    pack_float4(e.p0_radius, c.p0 - origin, c.radius);
    pack_float4(e.p1, c.p1 - origin, 0.0);
    e.color[0] = c.color.r;
    e.color[1] = c.color.g;
    e.color[2] = c.color.b;
    e.ids[0] = c.atom_id;
    e.ids[1] = (c.cap0 ? 1 : 0) | (c.cap1 ? 2 : 0);
    cylinders.push_back(e);
    volumes_.push_back({(c.p0 + c.p1) * 0.5, kPi * c.radius * c.radius * len});
  }
  GLint64 max_block = 0;
  glGetInteger64v(GL_MAX_SHADER_STORAGE_BLOCK_SIZE, &max_block);
  const size_t need = std::max(spheres.size() * sizeof(SphereGpu), cylinders.size() * sizeof(CylinderGpu));
  if (GLint64(need) > max_block)
    throw DeviceError("GL: " + std::to_string(need) + " bytes of primitives exceed the device's storage block limit " +
                      std::to_string(max_block));
  spheres_.upload(spheres.data(), spheres.size() * sizeof(SphereGpu));
  cylinders_.upload(cylinders.data(), cylinders.size() * sizeof(CylinderGpu));
  sphere_count_ = spheres.size();
  cylinder_count_ = cylinders.size();
  gl_check("uploading primitives");
}

void GlyphPass::draw(RenderTargets& t) const {
  glBindFramebuffer(GL_FRAMEBUFFER, t.gbuffer_fbo.get());
  glViewport(0, 0, t.width, t.height);
  const float zero[4] = {0, 0, 0, 0};
  const GLint no_ids[4] = {-1, -1, 0, 0};
  const float no_depth[4] = {-1, 0, 0, 0};
  const float far_depth = 1.0f;
  glDisable(GL_BLEND);
  glDisable(GL_SCISSOR_TEST);
  glDepthMask(GL_TRUE);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glClearBufferfv(GL_COLOR, 0, zero);
  glClearBufferfv(GL_COLOR, 1, zero);
  glClearBufferiv(GL_COLOR, 2, no_ids);
  glClearBufferfv(GL_COLOR, 3, no_depth);
  glClearBufferfv(GL_DEPTH, 0, &far_depth);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  // Glyph proxies may reach in front of the near plane; the fragments write the true
  // depth, so the proxies must not be clipped there.
  glEnable(GL_DEPTH_CLAMP);
  glBindVertexArray(vao_.get());
  if (sphere_count_ > 0) {
    glDisable(GL_CULL_FACE);
    sphere_program_.use();
    spheres_.bind_storage(0);
    glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, GLsizei(sphere_count_));
  }
  if (cylinder_count_ > 0) {
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    glFrontFace(GL_CCW);
    cylinder_program_.use();
    cylinder_program_.set("prim_base", int(sphere_count_));
    cylinders_.bind_storage(1);
    glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 14, GLsizei(cylinder_count_));
    glDisable(GL_CULL_FACE);
  }
  glDisable(GL_DEPTH_CLAMP);
  glDisable(GL_DEPTH_TEST);
  gl_check("glyph pass");
}

}  // namespace ocular::rt
