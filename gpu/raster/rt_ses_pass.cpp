#include "gpu/raster/rt_ses_pass.h"

#include "common/base/error.h"

namespace ocular::rt {

namespace {

GlProgram make_program(const char* fs) {
  return GlProgram({{GL_VERTEX_SHADER, "ses_glyph_vs.glsl"}, {GL_FRAGMENT_SHADER, fs}});
}

}  // namespace

SesPass::SesPass()
    : convex_program_(make_program("ses_convex_fs.glsl")),
      saddle_program_(make_program("ses_saddle_fs.glsl")),
      concave_program_(make_program("ses_concave_fs.glsl")),
      vao_(make_vertex_array()) {
  gl_check("creating the SES pass");
}

void SesPass::upload(const RtMeshInput& in, const Vec3d& local_origin, int32_t prim_base) {
  used_ = 0;
  convex_ = tori_ = probes_ = 0;
  for (const RtMeshInput::SesItem& item : in.ses) {
    if (!item.patches) continue;
    const SesPatchBuffers& b = *item.patches;
    if (used_ == surfaces_.size()) surfaces_.emplace_back();
    Surface& s = surfaces_[used_++];
    const Vec3d shift = item.local_origin - local_origin;  // double: large offsets cancel here
    s.shift[0] = float(shift.x);
    s.shift[1] = float(shift.y);
    s.shift[2] = float(shift.z);
    s.prim_base = prim_base + item.proxy_base;
    s.atom_count = b.atoms.size();
    s.torus_count = b.tori.size();
    s.probe_count = b.probes.size();
    if (b.probe_overlaps.size() % 4 != 0) throw DeviceError("SES patches: probe_overlaps is not 4 floats per entry");
    s.atoms.upload(b.atoms.data(), b.atoms.size() * sizeof(SesAtomGpu));
    s.caps.upload(b.caps.data(), b.caps.size() * sizeof(SesCapGpu));
    s.tori.upload(b.tori.data(), b.tori.size() * sizeof(SesTorusGpu));
    s.probes.upload(b.probes.data(), b.probes.size() * sizeof(SesProbeGpu));
    s.overlaps.upload(b.probe_overlaps.data(), b.probe_overlaps.size() * sizeof(float));
    for (const SesAtomGpu& a : b.atoms) convex_ += (a.ids[3] & 1) == 0;
    tori_ += s.torus_count;
    probes_ += s.probe_count;
  }
  gl_check("uploading SES patches");
}

void SesPass::draw(RenderTargets& t) const {
  if (used_ == 0) return;
  glBindFramebuffer(GL_FRAMEBUFFER, t.gbuffer_fbo.get());
  glViewport(0, 0, t.width, t.height);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDepthMask(GL_TRUE);
  glEnable(GL_DEPTH_CLAMP);  // quads may reach in front of the near plane (true depth is written)
  glDisable(GL_CULL_FACE);
  glBindVertexArray(vao_.get());
  for (size_t k = 0; k < used_; ++k) {
    const Surface& s = surfaces_[k];
    s.atoms.bind_storage(3);
    s.caps.bind_storage(4);
    s.tori.bind_storage(5);
    s.probes.bind_storage(6);
    s.overlaps.bind_storage(7);
    const struct {
      const GlProgram* program;
      int kind;
      size_t count;
    } passes[3] = {{&convex_program_, 0, s.atom_count}, {&saddle_program_, 1, s.torus_count},
                   {&concave_program_, 2, s.probe_count}};
    for (const auto& p : passes) {
      if (p.count == 0) continue;
      p.program->use();
      p.program->set("ses_kind", p.kind);
      p.program->set("ses_shift", s.shift[0], s.shift[1], s.shift[2]);
      p.program->set("prim_base", int(s.prim_base));
      glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, GLsizei(p.count));
    }
  }
  glDisable(GL_DEPTH_CLAMP);
  glDisable(GL_DEPTH_TEST);
  gl_check("SES pass");
}

}  // namespace ocular::rt
