#include "cpu_ref/render/reference_renderer.h"

#include <tbb/blocked_range2d.h>
#include <tbb/combinable.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <vector>

#include "common/base/error.h"
#include "common/base/timer.h"
#include "common/render/sampler.h"
#include "common/render/shading.h"
#include "cpu_ref/render/ao_estimator.h"

namespace ocular {

namespace {

// Running per-pixel sums, in double so that the order of accumulation (fixed per
// pixel) is the only thing that determines the result.
struct PixelAccum {
  double r = 0, g = 0, b = 0, a = 0;
  double ao = 0, ao2 = 0;
  uint32_t n = 0;
  bool done = false;
  bool covered = false;  // the center ray or any sample hit geometry
};

constexpr uint32_t kDimJitter = 0;  // sample_2d pair for the pixel jitter
constexpr uint32_t kDimAo = 1;      // sample_2d pair for the AO direction

double ao_std_error(const PixelAccum& p) {
  if (p.n < 2) return 0;
  double var = std::max(0.0, (p.ao2 - p.ao * p.ao / p.n) / (p.n - 1));
  return std::sqrt(var / p.n);
}

// Conservative standard error used for stopping: AO samples are bounded in [0, 1], so
// their variance is at most mu(1 - mu) (Bhatia-Davis); mu is shrunk away from 0 and 1
// so that a pixel whose first samples all agree is not declared converged too early.
double ao_stop_error(const PixelAccum& p) {
  double mu = (p.ao + 0.5) / (p.n + 1.0);
  return std::sqrt(mu * (1 - mu) / p.n);
}

// What every step of one render reads.
struct RenderContext {
  const EmbreeScene& scene;
  const Camera& camera;
  const RenderSpec& spec;
  std::vector<ShadingLight> lights;  // world space, intensity folded into the color
  Material material;
  Rgb background;
  bool ao_on = false;
  double ao_range = 0;
  uint32_t K = 1;  // AO rays per sample
};

// Ray and sample counters, per thread.
struct Counters {
  tbb::combinable<uint64_t> primary{[] { return uint64_t(0); }};
  tbb::combinable<uint64_t> ao{[] { return uint64_t(0); }};
  tbb::combinable<uint64_t> samples{[] { return uint64_t(0); }};
};

std::vector<ShadingLight> world_lights(const Scene& settings, const Camera& camera) {
  std::vector<ShadingLight> lights;
  for (const DirectionalLight& L : settings.lights) {
    Vec3d d = L.space == LightSpace::Camera ? camera.camera_to_world(L.direction) : L.direction;
    if (!(length(d) > 0)) continue;
    lights.push_back({normalize(d), Rgb(float(L.color.r * L.intensity), float(L.color.g * L.intensity),
                                        float(L.color.b * L.intensity))});
  }
  return lights;
}

// Center rays: the exact per-pixel AOVs (Z, N, albedo, atom_id) and coverage.
void trace_center_rays(const RenderContext& ctx, Frame* frame, std::vector<PixelAccum>* acc, Counters* counters) {
  const int W = ctx.camera.width(), H = ctx.camera.height();
  tbb::parallel_for(tbb::blocked_range2d<int>(0, H, 16, 0, W, 16), [&](const tbb::blocked_range2d<int>& r) {
    uint64_t rays = 0;
    for (int j = r.rows().begin(); j < r.rows().end(); ++j)
      for (int i = r.cols().begin(); i < r.cols().end(); ++i) {
        const size_t p = size_t(j) * W + i;
        Ray ray = ctx.camera.generate_ray(i + 0.5, j + 0.5);
        SurfaceHit h;
        ++rays;
        if (!ctx.scene.intersect(ray, 0.0, HUGE_VAL, &h)) continue;
        (*acc)[p].covered = true;
        if (!frame->z.empty()) frame->z[p] = float(h.t);
        if (!frame->normal.empty()) {
          frame->normal[3 * p] = float(h.normal.x);
          frame->normal[3 * p + 1] = float(h.normal.y);
          frame->normal[3 * p + 2] = float(h.normal.z);
        }
        if (!frame->albedo.empty()) {
          frame->albedo[3 * p] = h.albedo.r;
          frame->albedo[3 * p + 1] = h.albedo.g;
          frame->albedo[3 * p + 2] = h.albedo.b;
        }
        if (!frame->atom_id.empty()) frame->atom_id[p] = h.atom_id;
      }
    counters->primary.local() += rays;
  });
}

// One progressive pass: samples [s_begin, s_end) for every pixel that is not done yet; a
// pixel is done once it has min_spp samples and its AO standard error is at most the
// target (or it is uncovered, or AO is off).
void sample_pass(const RenderContext& ctx, int s_begin, int s_end, std::vector<PixelAccum>* acc, Counters* counters) {
  const int W = ctx.camera.width(), H = ctx.camera.height();
  const RenderSpec& spec = ctx.spec;
  tbb::parallel_for(tbb::blocked_range2d<int>(0, H, 8, 0, W, 8), [&](const tbb::blocked_range2d<int>& r) {
    uint64_t prim = 0, aor = 0, smp = 0;
    for (int j = r.rows().begin(); j < r.rows().end(); ++j)
      for (int i = r.cols().begin(); i < r.cols().end(); ++i) {
        const size_t p = size_t(j) * W + i;
        PixelAccum& a = (*acc)[p];
        if (a.done) continue;
        const SampleStream2D jitter(spec.seed, p, kDimJitter), ao_dirs(spec.seed, p, kDimAo);
        for (int s = s_begin; s < s_end; ++s) {
          Sample2 jit = jitter(uint32_t(s));
          Ray ray = ctx.camera.generate_ray(i + jit.u, j + jit.v);
          SurfaceHit h;
          ++prim;
          ++smp;
          double vis = 1.0;
          if (ctx.scene.intersect(ray, 0.0, HUGE_VAL, &h)) {
            a.covered = true;
            if (ctx.ao_on) {
              vis = ao_visibility_fraction(ctx.scene, h.position, h.normal, ctx.ao_range, ao_dirs, uint32_t(s) * ctx.K,
                                           ctx.K);
              aor += ctx.K;
            }
            Rgb c = shade_local(h.albedo, h.normal, -ray.dir, ctx.lights, ctx.material, vis);
            a.r += c.r; a.g += c.g; a.b += c.b; a.a += 1;
          } else {
            a.r += ctx.background.r; a.g += ctx.background.g; a.b += ctx.background.b;
          }
          a.ao += vis;
          a.ao2 += vis * vis;
          a.n += 1;
        }
        if (spec.target_error > 0 && int(a.n) >= std::min(spec.min_spp, spec.spp)) {
          if (!a.covered || !ctx.ao_on || ao_stop_error(a) <= spec.target_error) a.done = true;
        }
      }
    counters->primary.local() += prim;
    counters->ao.local() += aor;
    counters->samples.local() += smp;
  });
}

// The accumulated samples into the Frame's color and AO planes, and the stderr statistics.
void resolve(const RenderContext& ctx, const std::vector<PixelAccum>& acc, Frame* frame, ReferenceStats* st) {
  double err_sum = 0, err_max = 0;
  size_t covered = 0;
  int max_n = 0;
  for (size_t p = 0; p < acc.size(); ++p) {
    const PixelAccum& a = acc[p];
    const double inv = a.n ? 1.0 / a.n : 0.0;
    frame->rgba[4 * p + 0] = float(a.r * inv);
    frame->rgba[4 * p + 1] = float(a.g * inv);
    frame->rgba[4 * p + 2] = float(a.b * inv);
    frame->rgba[4 * p + 3] = float(a.a * inv);
    const double se = ao_std_error(a);
    if (!frame->ao.empty()) {
      frame->ao[p] = a.n ? float(a.ao * inv) : 1.0f;
      frame->ao_stderr[p] = float(se);
    }
    if (a.covered) {
      ++covered;
      err_sum += se;
      err_max = std::max(err_max, se);
    }
    max_n = std::max(max_n, int(a.n));
  }
  st->max_spp_taken = max_n;
  st->ao_stderr_mean = covered ? err_sum / covered : 0;
  st->ao_stderr_max = err_max;
  const RenderSpec& spec = ctx.spec;
  if (spec.target_error > 0 && !st->converged)
    st->converged = std::all_of(acc.begin(), acc.end(), [&](const PixelAccum& a) {
      return !a.covered || !ctx.ao_on || ao_stop_error(a) <= spec.target_error;
    });
}

}  // namespace

Frame render_reference(const EmbreeScene& scene, const Camera& camera, const Scene& settings, const RenderSpec& opt,
                       ReferenceStats* stats_out, Interrupter* interrupter) {
  if (opt.spp < 1) throw InputError("spp must be at least 1");
  if (opt.ao_rays_per_sample < 1 || opt.ao_rays_per_sample > 4096)
    throw InputError("ao_rays_per_sample must be in 1..4096");
  if (!(opt.target_error >= 0)) throw InputError("target error must be >= 0");
  const AovRequest& aov = settings.aovs;
  Frame frame;
  frame.allocate(camera.width(), camera.height(), aov.depth, aov.normal, aov.ao, aov.albedo, aov.atom_id);
  frame.background = settings.image.background;  // black when transparent (ImageSpec)
  frame.transparent = settings.image.transparent;
  const RenderContext ctx{scene,
                          camera,
                          opt,
                          world_lights(settings, camera),
                          settings.material,
                          settings.image.background,
                          settings.ao.method == AoMethod::Ray,
                          settings.ao.max_distance_A,
                          uint32_t(opt.ao_rays_per_sample)};

  std::vector<PixelAccum> acc(frame.pixel_count());
  ReferenceStats st;
  Counters counters;
  const Clock::time_point t0 = Clock::now();

  // 1. Center rays: the exact per-pixel AOVs.
  trace_center_rays(ctx, &frame, &acc, &counters);

  // 2. Progressive passes: 1, 1, 2, 4, 8, ... samples (capped at 16 a pass) for every
  //    pixel that is not done yet, until spp, the target error or the time budget.
  int taken = 0;
  int pass_size = 1;
  while (taken < opt.spp) {
    if (interrupter && interrupter->cancelled()) throw Cancelled();
    const int s_end = std::min(opt.spp, taken + pass_size);
    sample_pass(ctx, taken, s_end, &acc, &counters);
    taken = s_end;
    ++st.passes;
    pass_size = std::min(16, std::max(1, taken));
    if (interrupter) interrupter->progress(double(taken) / opt.spp, "render");
    if (opt.target_error > 0 &&
        std::all_of(acc.begin(), acc.end(), [](const PixelAccum& a) { return a.done; })) {
      st.converged = true;
      break;
    }
    if (opt.time_budget_s > 0 && seconds_since(t0) >= opt.time_budget_s && taken < opt.spp) {
      st.stopped_by_time = true;
      break;
    }
  }

  // 3. Resolve the sums into the Frame.
  resolve(ctx, acc, &frame, &st);
  st.render_seconds = seconds_since(t0);
  st.primary_rays = counters.primary.combine(std::plus<uint64_t>());
  st.ao_rays = counters.ao.combine(std::plus<uint64_t>());
  st.samples = counters.samples.combine(std::plus<uint64_t>());

  frame.metadata["ocular:backend"] = "ref";
  frame.metadata["ocular:ao_method"] = ctx.ao_on ? "ray" : "none";
  frame.metadata["ocular:ao_max_distance_A"] = std::isfinite(ctx.ao_range) ? std::to_string(ctx.ao_range) : "inf";
  frame.metadata["ocular:spp"] = std::to_string(st.max_spp_taken);
  frame.metadata["ocular:ao_rays_per_sample"] = std::to_string(ctx.K);
  frame.metadata["ocular:seed"] = std::to_string(opt.seed);
  frame.metadata["ocular:ao_stderr_max"] = std::to_string(st.ao_stderr_max);
  if (stats_out) *stats_out = st;
  return frame;
}

}  // namespace ocular
