#include "gpu/raster/rt_mesh_pass.h"

#include <cstddef>
#include <limits>

#include "common/base/error.h"

namespace ocular::rt {

MeshPass::MeshPass() : program_("mesh_vs.glsl", "mesh_fs.glsl"), vao_(make_vertex_array()) {
  const GLuint v = vao_.get();
  glEnableVertexArrayAttrib(v, 0);
  glEnableVertexArrayAttrib(v, 1);
  glEnableVertexArrayAttrib(v, 2);
  glEnableVertexArrayAttrib(v, 3);
  glVertexArrayAttribFormat(v, 0, 3, GL_FLOAT, GL_FALSE, GLuint(offsetof(MeshVertexGpu, position)));
  glVertexArrayAttribFormat(v, 1, 3, GL_FLOAT, GL_FALSE, GLuint(offsetof(MeshVertexGpu, normal)));
  glVertexArrayAttribFormat(v, 2, 3, GL_FLOAT, GL_FALSE, GLuint(offsetof(MeshVertexGpu, color)));
  glVertexArrayAttribIFormat(v, 3, 2, GL_INT, GLuint(offsetof(MeshVertexGpu, ids)));
  for (GLuint a = 0; a < 4; ++a) glVertexArrayAttribBinding(v, a, 0);
  gl_check("creating the mesh pass");
}

void MeshPass::upload(const RtMeshInput& in, const Vec3d& local_origin, int32_t prim_base) {
  staging_.clear();
  staging_indices_.clear();
  for (const RtMeshInput::Item& item : in.meshes) {
    const TriangleMesh& m = *item.mesh;
    const size_t base = staging_.size();
    if (base + m.vertex_count() > size_t(std::numeric_limits<uint32_t>::max()))
      throw DeviceError("GL: more than 2^32 mesh vertices");
    const Vec3d shift = m.origin_A - local_origin;  // double: large offsets cancel here
    for (size_t v = 0; v < m.vertex_count(); ++v) {
      MeshVertexGpu g{};
      const Vec3d p = shift + Vec3d{double(m.positions[v].x), double(m.positions[v].y), double(m.positions[v].z)};
      g.position[0] = float(p.x);
      g.position[1] = float(p.y);
      g.position[2] = float(p.z);
      if (!m.normals.empty()) {
        g.normal[0] = m.normals[v].x;
        g.normal[1] = m.normals[v].y;
        g.normal[2] = m.normals[v].z;
      }
      const Rgb c = m.colors.empty() ? Rgb(0.8f, 0.8f, 0.8f) : m.colors[v];
      g.color[0] = c.r;
      g.color[1] = c.g;
      g.color[2] = c.b;
      g.ids[0] = m.atom_ids.empty() ? -1 : m.atom_ids[v];
      int32_t proxy = item.proxy_index && v < item.proxy_index->size() ? (*item.proxy_index)[v] : -1;
      if (proxy < 0 || size_t(proxy) >= in.proxies.size()) proxy = 0;
      g.ids[1] = prim_base + proxy;
      staging_.push_back(g);
    }
    for (uint32_t i : m.indices) staging_indices_.push_back(uint32_t(base) + i);
  }
  index_count_ = staging_indices_.size();
  if (index_count_ == 0) return;
  const size_t vb = staging_.size() * sizeof(MeshVertexGpu), ib = staging_indices_.size() * sizeof(uint32_t);
  if (!vertices_ || vb > vertex_cap_) {
    vertices_ = make_buffer();
    glNamedBufferData(vertices_.get(), GLsizeiptr(vb), nullptr, GL_DYNAMIC_DRAW);
    vertex_cap_ = vb;
  }
  if (!indices_ || ib > index_cap_) {
    indices_ = make_buffer();
    glNamedBufferData(indices_.get(), GLsizeiptr(ib), nullptr, GL_DYNAMIC_DRAW);
    index_cap_ = ib;
  }
  glNamedBufferSubData(vertices_.get(), 0, GLsizeiptr(vb), staging_.data());
  glNamedBufferSubData(indices_.get(), 0, GLsizeiptr(ib), staging_indices_.data());
  glVertexArrayVertexBuffer(vao_.get(), 0, vertices_.get(), 0, sizeof(MeshVertexGpu));
  glVertexArrayElementBuffer(vao_.get(), indices_.get());
  gl_check("uploading meshes");
}

void MeshPass::draw(RenderTargets& t) const {
  if (index_count_ == 0) return;
  glBindFramebuffer(GL_FRAMEBUFFER, t.gbuffer_fbo.get());
  glViewport(0, 0, t.width, t.height);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDepthMask(GL_TRUE);
  glDisable(GL_CULL_FACE);  // the eye may be inside a surface: both sides are drawn
  glBindVertexArray(vao_.get());
  program_.use();
  glDrawElements(GL_TRIANGLES, GLsizei(index_count_), GL_UNSIGNED_INT, nullptr);
  glDisable(GL_DEPTH_TEST);
  gl_check("mesh pass");
}

}  // namespace ocular::rt
