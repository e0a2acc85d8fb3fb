#include "bench/converged_reference.h"

#include <tbb/blocked_range2d.h>
#include <tbb/combinable.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>

#include "cpu_ref/render/ao_estimator.h"

namespace ocular::bench {

namespace {

bool on_grid(int i, int j, int stride) { return (i % stride) == stride / 2 && (j % stride) == stride / 2; }

}  // namespace

CenterPass center_pass(const EmbreeScene& scene, const Camera& cam, int stride, int samples, uint64_t seed) {
  CenterPass cp;
  const int W = cam.width(), H = cam.height();
  cp.width = W; cp.height = H; cp.stride = stride; cp.samples = samples;
  const size_t N = size_t(W) * H;
  cp.covered.assign(N, 0);
  cp.z.assign(N, float(kInf));
  cp.interior.assign(N, 0);
  cp.smooth.assign(N, 0);
  cp.grid.assign(N, 0);
  cp.ref_ao.assign(N, float(kNaN));
  cp.ref_se.assign(N, float(kNaN));
  std::vector<Vec3d> pos(N), nrm(N);

  auto t0 = Clock::now();
  tbb::parallel_for(tbb::blocked_range2d<int>(0, H, 16, 0, W, 16), [&](const tbb::blocked_range2d<int>& r) {
    for (int j = r.rows().begin(); j < r.rows().end(); ++j)
      for (int i = r.cols().begin(); i < r.cols().end(); ++i) {
        const size_t p = size_t(j) * W + i;
        SurfaceHit h;
        if (!scene.intersect(cam.generate_ray(i + 0.5, j + 0.5), 0.0, HUGE_VAL, &h)) continue;
        cp.covered[p] = 1;
        cp.z[p] = float(h.t);
        pos[p] = h.position;
        nrm[p] = h.normal;
      }
  });
  cp.coverage_seconds = seconds_since(t0);
  cp.primary_rays = N;

  for (int j = 0; j < H; ++j)
    for (int i = 0; i < W; ++i) {
      const size_t p = size_t(j) * W + i;
      if (!cp.covered[p]) continue;
      bool in = i > 0 && j > 0 && i + 1 < W && j + 1 < H;
      double dz = 0;
      for (int dj = -1; in && dj <= 1; ++dj)
        for (int di = -1; di <= 1; ++di) {
          const size_t q = size_t(j + dj) * W + (i + di);
          if (!cp.covered[q]) { in = false; break; }
          dz = std::max(dz, std::fabs(double(cp.z[q]) - double(cp.z[p])));
        }
      cp.interior[p] = in;
      cp.smooth[p] = in && dz <= kDepthJumpA;
      if (on_grid(i, j, stride)) { cp.grid[p] = 1; ++cp.grid_pixels; }
    }

  t0 = Clock::now();
  tbb::combinable<uint64_t> rays([] { return uint64_t(0); });
  tbb::parallel_for(tbb::blocked_range2d<int>(0, H, 8, 0, W, 8), [&](const tbb::blocked_range2d<int>& r) {
    for (int j = r.rows().begin(); j < r.rows().end(); ++j)
      for (int i = r.cols().begin(); i < r.cols().end(); ++i) {
        const size_t p = size_t(j) * W + i;
        if (!cp.grid[p]) continue;
        AoEstimate e = estimate_ao(scene, pos[p], nrm[p], uint32_t(samples), kInf, seed, p);
        cp.ref_ao[p] = float(e.mean);
        cp.ref_se[p] = float(e.std_error);
        rays.local() += uint64_t(samples);
      }
  });
  cp.ao_seconds = seconds_since(t0);
  cp.ao_rays = rays.combine(std::plus<uint64_t>());
  return cp;
}

json converged_json(const CenterPass& cp, const char* structure) {
  size_t cov = 0, inter = 0, smooth = 0, gi = 0;
  double se2 = 0, semax = 0;
  for (size_t p = 0; p < cp.covered.size(); ++p) {
    cov += cp.covered[p];
    inter += cp.interior[p];
    smooth += cp.smooth[p];
    if (cp.grid[p] && cp.interior[p]) {
      ++gi;
      se2 += double(cp.ref_se[p]) * cp.ref_se[p];
      semax = std::max(semax, double(cp.ref_se[p]));
    }
  }
  json j;
  j["bench"] = "ref_converged";
  j["structure"] = structure;
  j["width"] = cp.width;
  j["height"] = cp.height;
  j["grid_stride"] = cp.stride;
  j["samples"] = cp.samples;
  j["covered_px"] = cov;
  j["interior_px"] = inter;
  j["smooth_px"] = smooth;
  j["grid_px"] = cp.grid_pixels;
  j["grid_interior_px"] = gi;
  j["seconds"] = r6(cp.coverage_seconds + cp.ao_seconds);
  j["center_rays_s"] = r6(cp.coverage_seconds);
  j["ao_rays"] = cp.ao_rays;
  j["ao_rays_per_second"] = r6(cp.ao_rays / std::max(1e-9, cp.ao_seconds));
  j["stderr_rms"] = r6(gi ? std::sqrt(se2 / gi) : kNaN);
  j["stderr_max"] = r6(semax);
  return j;
}

ErrStats ao_error(const std::vector<float>& ao, const CenterPass& cp, const std::vector<uint8_t>& mask,
                  const std::vector<uint8_t>* also) {
  ErrStats e;
  double s = 0, s2 = 0, mx = 0;
  for (size_t p = 0; p < ao.size(); ++p) {
    if (!cp.grid[p] || !mask[p] || (also && !(*also)[p])) continue;
    if (!std::isfinite(ao[p]) || !std::isfinite(cp.ref_ao[p])) continue;
    double d = double(ao[p]) - double(cp.ref_ao[p]);
    s += d; s2 += d * d; mx = std::max(mx, std::fabs(d));
    ++e.n;
  }
  if (e.n) { e.rmse = std::sqrt(s2 / e.n); e.bias = s / e.n; e.max_abs = mx; }
  return e;
}

}  // namespace ocular::bench
