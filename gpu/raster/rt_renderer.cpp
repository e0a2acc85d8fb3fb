// RtRenderer: the frame's stages in order (upload, glyph G-buffer, AO, shading,
// readback), each timed with a glFinish at its end.
#include "gpu/raster/rt_renderer.h"
#include "common/base/timer.h"

#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>
#include <vector>

#include "common/base/error.h"
#include "gpu/raster/egl_context.h"
#include "gpu/raster/gl_objects.h"
#include "gpu/raster/gl_program.h"
#include "gpu/raster/rt_ao_passes.h"
#include "gpu/raster/rt_gbuffer.h"
#include "gpu/raster/rt_ses_pass.h"
#include "gpu/raster/rt_view.h"

namespace ocular::rt {

namespace {



struct LightGpu {
  float direction[4];
  float radiance[4];
};
static_assert(sizeof(LightGpu) == 32, "std430 Light");

std::string ao_parameters(AoMethod m, const AoSpec& s, const AoVolume* v) {
  std::ostringstream o;
  switch (m) {
    case AoMethod::Object:
      o << "g=" << s.density_scale_g << " lambda=" << 0.5 * v->voxel_A << "A voxel=" << v->voxel_A << "A grid="
        << v->nx << "x" << v->ny << "x" << v->nz;
      break;
    case AoMethod::Screen:
      o << "samples=" << s.ssao_samples << " radius=" << s.ssao_radius_A << "A bias="
        << SSAO_BIAS_FRACTION * s.ssao_radius_A << "A blur=" << s.ssao_blur_px << "px";
      break;
    case AoMethod::Darkening:
      o << "sigma=" << s.darkening_sigma_px << "px strength=" << s.darkening_strength << "/A";
      break;
    default: o << "ao=1"; break;
  }
  return o.str();
}

}  // namespace

struct RtRenderer::Impl {
  EglContext context;  // first: created before and destroyed after every GL object
  GlyphPass glyphs;
  MeshPass mesh;
  SesPass ses;
  AoPasses ao;
  GlProgram shade{"fullscreen_vs.glsl", "shade_fs.glsl"};
  GlVertexArray vao = make_vertex_array();
  GlStorageBuffer view_ubo, lights;
  RenderTargets targets;
  std::vector<float> staging_color, staging_normal_t, staging_albedo, staging_ao;
  std::vector<int32_t> staging_ids;
  std::vector<PrimitiveVolume> primitives;  // glyphs' then the meshes' proxies

  ~Impl() {
    try {
      context.make_current();
    } catch (...) {
    }
  }
};

RtRenderer::RtRenderer() {
  // The context must be current before any GL object is made; EglContext's constructor
  // makes it current, and Impl's members are built in declaration order after it.
  impl_ = std::make_unique<Impl>();
  gl_check("creating the rt renderer");
}

RtRenderer::~RtRenderer() = default;

const std::string& RtRenderer::gl_renderer() const { return impl_->context.renderer(); }
const std::string& RtRenderer::gl_version() const { return impl_->context.version(); }
int RtRenderer::program_builds() const { return impl_->glyphs.program_builds() + impl_->mesh.program_builds() +
                                          impl_->ses.program_builds() + impl_->ao.program_builds() + 1; }
int RtRenderer::target_allocations() const { return impl_->targets.allocations; }

Frame RtRenderer::render(const SceneGeometry& geometry, const Camera& camera, const Scene& settings, AoMethod method,
                         const AoVolume* volume, RtStats* stats_out) {
  return render(geometry, camera, settings, method, volume, nullptr, stats_out);
}

Frame RtRenderer::render(const SceneGeometry& geometry, const Camera& camera, const Scene& settings, AoMethod method,
                         const AoVolume* volume, const RtMeshInput* meshes, RtStats* stats_out) {
  AoPasses::validate(method, settings.ao, volume);
  Impl& I = *impl_;
  I.context.make_current();
  RtStats st;
  st.gl_renderer = I.context.renderer();
  const auto t_total = Clock::now();
  const int W = camera.width(), H = camera.height();

  // Upload: render targets (first time / size change), primitives, view, lights.
  auto t = Clock::now();
  I.targets.ensure(W, H);
  const RtView view = make_rt_view(camera, geometry.bounds());
  I.glyphs.upload(geometry, view.local_origin);
  const int32_t glyph_prims = int32_t(I.glyphs.volumes().size());
  I.primitives = I.glyphs.volumes();
  if (meshes && !meshes->empty()) {
    I.mesh.upload(*meshes, view.local_origin, glyph_prims);
    I.ses.upload(*meshes, view.local_origin, glyph_prims);
    I.primitives.insert(I.primitives.end(), meshes->proxies.begin(), meshes->proxies.end());
    if (meshes->proxies.empty()) I.primitives.push_back({view.local_origin, 0.0});  // proxy 0 stands in
  } else {
    I.mesh.upload(RtMeshInput{}, view.local_origin, glyph_prims);
    I.ses.upload(RtMeshInput{}, view.local_origin, glyph_prims);
  }
  st.mesh_triangles = I.mesh.triangle_count();
  st.ses_convex = I.ses.convex_count();
  st.ses_tori = I.ses.torus_count();
  st.ses_probes = I.ses.probe_count();
  I.view_ubo.upload(&view.uniforms, sizeof(ViewUniforms));
  I.view_ubo.bind_uniform(0);
  std::vector<LightGpu> lights;
  for (const DirectionalLight& L : settings.lights) {
    Vec3d d = L.space == LightSpace::Camera ? camera.camera_to_world(L.direction) : L.direction;
    if (!(length(d) > 0)) continue;
    d = normalize(d);
    lights.push_back({{float(d.x), float(d.y), float(d.z), 0.0f},
                      {float(L.color.r * L.intensity), float(L.color.g * L.intensity),
                       float(L.color.b * L.intensity), 0.0f}});
  }
  I.lights.upload(lights.data(), lights.size() * sizeof(LightGpu));
  gl_check("upload");
  glFinish();
  st.upload_s = seconds_since(t);

  t = Clock::now();
  I.glyphs.draw(I.targets);
  I.mesh.draw(I.targets);
  I.ses.draw(I.targets);
  glFinish();
  st.geometry_s = seconds_since(t);

  t = Clock::now();
  I.ao.run(method, settings.ao, view, I.targets, volume, I.primitives);
  glFinish();
  st.ao_pass_s = seconds_since(t);

  t = Clock::now();
  {
    const Material& m = settings.material;
    const Rgb& bg = settings.image.background;
    glBindTextureUnit(0, I.targets.normal_t.get());
    glBindTextureUnit(1, I.targets.albedo.get());
    glBindTextureUnit(2, I.targets.ids.get());
    glBindTextureUnit(3, I.targets.ao[0].get());
    glBindTextureUnit(5, I.targets.lin_depth.get());
    I.lights.bind_storage(2);
    I.shade.set("light_count", int(lights.size()));
    I.shade.set("material", float(m.ambient), float(m.diffuse), float(m.specular), float(m.shininess));
    I.shade.set("background", bg.r, bg.g, bg.b);
    glBindFramebuffer(GL_FRAMEBUFFER, I.targets.color_fbo.get());
    glViewport(0, 0, W, H);
    glDisable(GL_DEPTH_TEST);
    glBindVertexArray(I.vao.get());
    I.shade.use();
    glDrawArrays(GL_TRIANGLES, 0, 3);
    gl_check("shading pass");
  }
  glFinish();
  st.shade_s = seconds_since(t);

  // Readback: GL rows run bottom to top, Frame rows top to bottom.
  t = Clock::now();
  const AovRequest& aov = settings.aovs;
  Frame frame;
  frame.allocate(W, H, aov.depth, aov.normal, aov.ao, aov.albedo, aov.atom_id);
  frame.background = settings.image.background;  // black when transparent (ImageSpec)
  frame.transparent = settings.image.transparent;
  const size_t n = frame.pixel_count();
  // Host staging buffers persist across renders (fresh pages cost more than the copy).
  std::vector<float>& color = I.staging_color;
  std::vector<float>& normal_t = I.staging_normal_t;
  std::vector<float>& albedo = I.staging_albedo;
  std::vector<float>& ao = I.staging_ao;
  std::vector<int32_t>& ids = I.staging_ids;
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  auto read = [&](const GlTexture& tex, GLenum format, GLenum type, auto& dst, size_t count) {
    dst.resize(count);
    glGetTextureImage(tex.get(), 0, format, type, GLsizei(count * sizeof(dst[0])), dst.data());
  };
  read(I.targets.color, GL_RGBA, GL_FLOAT, color, 4 * n);
  if (aov.depth || aov.normal) read(I.targets.normal_t, GL_RGBA, GL_FLOAT, normal_t, 4 * n);
  if (aov.albedo) read(I.targets.albedo, GL_RGBA, GL_FLOAT, albedo, 4 * n);
  if (aov.atom_id) read(I.targets.ids, GL_RG_INTEGER, GL_INT, ids, 2 * n);
  if (aov.ao) read(I.targets.ao[0], GL_RED, GL_FLOAT, ao, n);
  gl_check("readback");
  for (int j = 0; j < H; ++j) {
    const size_t src_row = size_t(H - 1 - j) * W, dst_row = size_t(j) * W;
    for (int i = 0; i < W; ++i) {
      const size_t s = src_row + i, p = dst_row + i;
      for (int c = 0; c < 4; ++c) frame.rgba[4 * p + c] = color[4 * s + c];
      const bool covered = color[4 * s + 3] > 0.5f;
      if (!covered) continue;  // Frame::allocate's background values stay
      if (aov.depth) frame.z[p] = normal_t[4 * s + 3];
      if (aov.normal)
        for (int c = 0; c < 3; ++c) frame.normal[3 * p + c] = normal_t[4 * s + c];
      if (aov.albedo)
        for (int c = 0; c < 3; ++c) frame.albedo[3 * p + c] = albedo[4 * s + c];
      if (aov.atom_id) frame.atom_id[p] = ids[2 * s];
      if (aov.ao) frame.ao[p] = ao[s];
    }
  }
  st.readback_s = seconds_since(t);

  frame.metadata["ocular:backend"] = "rt";
  frame.metadata["ocular:ao_method"] = to_string(method);
  frame.metadata["ocular:ao_parameters"] = ao_parameters(method, settings.ao, volume);
  frame.metadata["ocular:ao_stderr"] = "0 (deterministic approximation: no sampling error)";
  frame.metadata["ocular:spp"] = "1";
  frame.metadata["ocular:gl_renderer"] = I.context.renderer();
  frame.metadata["ocular:gl_version"] = I.context.version();
  st.total_s = seconds_since(t_total);
  if (stats_out) {
    st.ao_volume_s = stats_out->ao_volume_s;  // the caller's, kept
    st.cl_device = stats_out->cl_device;
    st.density_s = stats_out->density_s;
    st.mc_s = stats_out->mc_s;
    st.ses_build_s = stats_out->ses_build_s;
    st.gaussian_reused = stats_out->gaussian_reused;
    st.ses_reused = stats_out->ses_reused;
    st.ao_volume_reused = stats_out->ao_volume_reused;
    *stats_out = st;
  }
  return frame;
}

}  // namespace ocular::rt
