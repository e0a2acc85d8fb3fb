#include "gpu/raster/rt_ao_passes.h"
#include "common/base/math.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "common/base/error.h"
#include "gpu/layout/ao_volume_shared.h"

namespace ocular::rt {

namespace {


// What is left of the own voxel after subtracting the primitive's fill, below which the
// voxel counts as holding nothing else: float rounding of the fill and the builder's
// fixed point (units of 1/OCULAR_AO_FIXED_ONE of a voxel, rounded per primitive).
constexpr double OWN_RELATIVE_TOLERANCE = 1e-5;
constexpr double OWN_ABSOLUTE_TOLERANCE = 2.0 / double(OCULAR_AO_FIXED_ONE);
double own_tolerance(double fill) { return OWN_RELATIVE_TOLERANCE * fill + OWN_ABSOLUTE_TOLERANCE; }

double radical_inverse_2(uint32_t i) {
  i = (i << 16) | (i >> 16);
  i = ((i & 0x00ff00ffu) << 8) | ((i & 0xff00ff00u) >> 8);
  i = ((i & 0x0f0f0f0fu) << 4) | ((i & 0xf0f0f0f0u) >> 4);
  i = ((i & 0x33333333u) << 2) | ((i & 0xccccccccu) >> 2);
  i = ((i & 0x55555555u) << 1) | ((i & 0xaaaaaaaau) >> 1);
  return double(i) * (1.0 / 4294967296.0);
}

void bind_gbuffer(const RenderTargets& t) {
  glBindTextureUnit(0, t.normal_t.get());
  glBindTextureUnit(1, t.albedo.get());
  glBindTextureUnit(2, t.ids.get());
  glBindTextureUnit(5, t.lin_depth.get());
}

}  // namespace

std::vector<float> ssao_kernel(int n) {
  // Point i: elevation cos = 1 - (i + 0.5) / n (uniform in solid angle over the
  // hemisphere), azimuth i * golden angle, distance 0.1 + 0.9 v^2 with v the base-2
  // radical inverse of i + 1 (more samples close to the surface point, as in Crytek's).
  std::vector<float> k(size_t(std::max(n, 0)) * 4, 0.0f);
  const double golden = kPi * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < n; ++i) {
    const double c = 1.0 - (i + 0.5) / n, s = std::sqrt(std::max(0.0, 1.0 - c * c));
    const double phi = golden * i;
    const double v = radical_inverse_2(uint32_t(i + 1));
    const double len = 0.1 + 0.9 * v * v;
    k[4 * i + 0] = float(len * s * std::cos(phi));
    k[4 * i + 1] = float(len * s * std::sin(phi));
    k[4 * i + 2] = float(len * c);
  }
  return k;
}

std::vector<float> darkening_weights(double sigma) {
  if (!(sigma > 0)) return {1.0f};
  const int r = std::min(DARKENING_MAX_RADIUS_PX, int(std::ceil(3.0 * sigma)));
  std::vector<double> w(size_t(r) + 1);
  double sum = 0;
  for (int k = 0; k <= r; ++k) {
    w[k] = std::exp(-0.5 * k * k / (sigma * sigma));
    sum += k == 0 ? w[k] : 2 * w[k];
  }
  std::vector<float> out(w.size());
  for (size_t k = 0; k < w.size(); ++k) out[k] = float(w[k] / sum);
  return out;
}

AoPasses::AoPasses()
    : object_("fullscreen_vs.glsl", "ao_object_fs.glsl"),
      screen_("fullscreen_vs.glsl", "ao_screen_fs.glsl"),
      blur_("fullscreen_vs.glsl", "ao_blur_fs.glsl"),
      darkening_x_("fullscreen_vs.glsl", "darkening_blur_fs.glsl"),
      darkening_ao_("fullscreen_vs.glsl", "darkening_ao_fs.glsl"),
      vao_(make_vertex_array()) {}

void AoPasses::validate(AoMethod method, const AoSpec& s, const AoVolume* volume) {
  switch (method) {
    case AoMethod::Ray:
      throw InputError("rt has no ray AO (methods: object, screen, darkening, none)");
    case AoMethod::Object:
      if (!volume) throw InputError("rt: object-space AO needs an AO volume");
      if (volume->nx <= 0 || volume->ny <= 0 || volume->nz <= 0 || volume->density.size() != volume->voxel_count())
        throw InputError("rt: AO volume of " + std::to_string(volume->nx) + "x" + std::to_string(volume->ny) + "x" +
                         std::to_string(volume->nz) + " voxels has " + std::to_string(volume->density.size()) +
                         " densities");
      if (!(volume->voxel_A > 0) || !std::isfinite(volume->voxel_A) || !is_finite(volume->origin))
        throw InputError("rt: AO volume voxel size must be positive and its origin finite");
      if (!(s.density_scale_g >= 0) || !std::isfinite(s.density_scale_g))
        throw InputError("ao.density_scale_g must be finite and >= 0");
      break;
    case AoMethod::Screen:
      if (s.ssao_samples < 1 || s.ssao_samples > 1024) throw InputError("ao.ssao_samples must be in [1, 1024]");
      if (!(s.ssao_radius_A > 0) || !std::isfinite(s.ssao_radius_A))
        throw InputError("ao.ssao_radius_A must be finite and > 0");
      if (s.ssao_blur_px < 0 || s.ssao_blur_px > 32) throw InputError("ao.ssao_blur_px must be in [0, 32]");
      break;
    case AoMethod::Darkening:
      if (!(s.darkening_sigma_px >= 0) || !std::isfinite(s.darkening_sigma_px))
        throw InputError("ao.darkening_sigma_px must be finite and >= 0");
      if (!(s.darkening_strength >= 0) || !std::isfinite(s.darkening_strength))
        throw InputError("ao.darkening_strength must be finite and >= 0");
      break;
    case AoMethod::None:
      break;
  }
}

void AoPasses::full_screen(const GlProgram& program, GLuint fbo, const RenderTargets& t) const {
  glBindFramebuffer(GL_FRAMEBUFFER, fbo);
  glViewport(0, 0, t.width, t.height);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
  glBindVertexArray(vao_.get());
  program.use();
  glDrawArrays(GL_TRIANGLES, 0, 3);
}

void AoPasses::run(AoMethod method, const AoSpec& spec, const RtView& view, RenderTargets& t,
                   const AoVolume* volume, const std::vector<PrimitiveVolume>& primitives) {
  validate(method, spec, volume);
  bind_gbuffer(t);
  glBindTextureUnit(3, 0);  // no stale AO input may alias a target of these passes
  switch (method) {
    case AoMethod::Object: object_space(spec, view, t, *volume, primitives); break;
    case AoMethod::Screen: screen_space(spec, t); break;
    case AoMethod::Darkening: darkening(spec, t); break;
    default: {
      const float one = 1.0f;
      glClearTexImage(t.ao[0].get(), 0, GL_RED, GL_FLOAT, &one);
      break;
    }
  }
  gl_check("AO pass");
}

void AoPasses::object_space(const AoSpec& spec, const RtView& view, RenderTargets& t, const AoVolume& vol,
                            const std::vector<PrimitiveVolume>& primitives) {
  GLint max3d = 0;
  glGetIntegerv(GL_MAX_3D_TEXTURE_SIZE, &max3d);
  if (vol.nx > max3d || vol.ny > max3d || vol.nz > max3d)
    throw DeviceError("GL: AO volume " + std::to_string(vol.nx) + "x" + std::to_string(vol.ny) + "x" +
                      std::to_string(vol.nz) + " exceeds the 3D texture limit " + std::to_string(max3d));
  if (!volume_texture_ || volume_dims_[0] != vol.nx || volume_dims_[1] != vol.ny || volume_dims_[2] != vol.nz) {
    volume_texture_ = make_texture(GL_TEXTURE_3D);
    glTextureStorage3D(volume_texture_.get(), 1, GL_R32F, vol.nx, vol.ny, vol.nz);
    // Sampled with texelFetch (exact float trilinear in the shader); the parameters are
    // what a hardware-filtered lookup would use.
    glTextureParameteri(volume_texture_.get(), GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTextureParameteri(volume_texture_.get(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    for (GLenum wrap : {GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T, GL_TEXTURE_WRAP_R})
      glTextureParameteri(volume_texture_.get(), wrap, GL_CLAMP_TO_EDGE);
    volume_dims_[0] = vol.nx;
    volume_dims_[1] = vol.ny;
    volume_dims_[2] = vol.nz;
  }
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glTextureSubImage3D(volume_texture_.get(), 0, 0, 0, 0, vol.nx, vol.ny, vol.nz, GL_RED, GL_FLOAT,
                      vol.density.data());

  // Each primitive's own voxel and fill fraction volume / voxel^3. The voxel is
  // floor((c - origin) / voxel) (ao_volume.h, in double); a builder that works in float
  // may put a center within rounding of a voxel boundary into the neighbour, so where
  // the floor voxel does not hold the primitive's fill but a neighbour across such a
  // boundary does, that neighbour is taken.
  std::vector<int32_t> info(primitives.size() * 4);
  const double voxel3 = vol.voxel_A * vol.voxel_A * vol.voxel_A;
  const int dims[3] = {vol.nx, vol.ny, vol.nz};
  auto density = [&](const int* v) {
    return vol.density[size_t(v[0]) + size_t(vol.nx) * (size_t(v[1]) + size_t(vol.ny) * size_t(v[2]))];
  };
  for (size_t i = 0; i < primitives.size(); ++i) {
    const Vec3d rel = (primitives[i].center - vol.origin) / vol.voxel_A;
    const double fill = primitives[i].volume / voxel3;
    const double holds = fill - own_tolerance(fill);
    int v[3], lo[3], hi[3];
    for (int a = 0; a < 3; ++a) {
      const double f = std::floor(rel[a]), frac = rel[a] - f, eps = 2e-4 * std::max(1.0, std::fabs(rel[a]));
      v[a] = int(std::clamp(f, 0.0, double(dims[a] - 1)));
      lo[a] = frac < eps ? std::max(0, v[a] - 1) : v[a];
      hi[a] = frac > 1.0 - eps ? std::min(dims[a] - 1, v[a] + 1) : v[a];
    }
    if (density(v) < holds) {
      bool found = false;
      for (int z = lo[2]; z <= hi[2] && !found; ++z)
        for (int y = lo[1]; y <= hi[1] && !found; ++y)
          for (int x = lo[0]; x <= hi[0] && !found; ++x) {
            const int c[3] = {x, y, z};
            if (density(c) >= holds) {
              v[0] = x, v[1] = y, v[2] = z;
              found = true;
            }
          }
    }
    for (int a = 0; a < 3; ++a) info[4 * i + a] = v[a];
    const float fill_f = float(fill);
    std::memcpy(&info[4 * i + 3], &fill_f, sizeof fill_f);
  }
  primitive_ao_.upload(info.data(), info.size() * sizeof(int32_t));
  primitive_ao_.bind_storage(4);
  glBindTextureUnit(4, volume_texture_.get());

  const Vec3d origin_local = vol.origin - view.local_origin;
  object_.set("volume_origin", float(origin_local.x), float(origin_local.y), float(origin_local.z));
  object_.set("voxel_A", float(vol.voxel_A));
  object_.set("volume_dims", vol.nx, vol.ny, vol.nz);
  object_.set("density_scale_g", float(spec.density_scale_g));
  object_.set("own_relative_tolerance", float(OWN_RELATIVE_TOLERANCE));
  object_.set("own_absolute_tolerance", float(OWN_ABSOLUTE_TOLERANCE));
  full_screen(object_, t.ao_fbo[0].get(), t);
}

void AoPasses::screen_space(const AoSpec& spec, RenderTargets& t) {
  const std::vector<float> kernel = ssao_kernel(spec.ssao_samples);
  kernel_.upload(kernel.data(), kernel.size() * sizeof(float));
  kernel_.bind_storage(3);
  screen_.set("sample_count", spec.ssao_samples);
  screen_.set("radius_A", float(spec.ssao_radius_A));
  screen_.set("bias_A", float(SSAO_BIAS_FRACTION * spec.ssao_radius_A));
  full_screen(screen_, t.ao_fbo[1].get(), t);

  glBindTextureUnit(3, t.ao[1].get());
  blur_.set("blur_px", spec.ssao_blur_px);
  blur_.set("depth_threshold_A", float(SSAO_BLUR_DEPTH_FRACTION * spec.ssao_radius_A));
  full_screen(blur_, t.ao_fbo[0].get(), t);
}

void AoPasses::darkening(const AoSpec& spec, RenderTargets& t) {
  const std::vector<float> w = darkening_weights(spec.darkening_sigma_px);
  const int radius = int(w.size()) - 1;
  for (const GlProgram* p : {&darkening_x_, &darkening_ao_}) {
    p->set("kernel_radius", radius);
    p->set_array("weights[0]", w.data(), int(w.size()));
  }
  darkening_ao_.set("strength", float(spec.darkening_strength));
  full_screen(darkening_x_, t.ao_fbo[1].get(), t);
  glBindTextureUnit(3, t.ao[1].get());
  full_screen(darkening_ao_, t.ao_fbo[0].get(), t);
}

}  // namespace ocular::rt
