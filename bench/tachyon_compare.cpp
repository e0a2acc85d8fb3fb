#include "bench/tachyon_compare.h"
#include "common/base/math.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "common/scene/default_scene.h"
#include "common/scene/representation.h"
#include "common/render/framing.h"
#include "common/render/sampler.h"
#include "cpu_ref/render/hemisphere_sampling.h"

namespace ocular::bench {

namespace {

// Uniform-hemisphere (unweighted) visible fraction: the *other* common AO definition,
// used only by the calibration to tell which one Tachyon estimates.
double uniform_ao(const EmbreeScene& scene, const Vec3d& p, const Vec3d& n, int samples, uint64_t stream) {
  const double eps = scene.ray_epsilon(p);
  int vis = 0;
  for (int s = 0; s < samples; ++s) {
    Sample2 u = sample_2d(kRefSeed ^ 0x55, stream, uint32_t(s), 1);
    const double z = u.u, r = std::sqrt(std::max(0.0, 1 - z * z)), phi = 2 * kPi * u.v;
    Vec3d w = to_world(Vec3d{r * std::cos(phi), r * std::sin(phi), z}, n);
    vis += scene.occluded(p + n * eps, w, 0.0, kInf) ? 0 : 1;
  }
  return double(vis) / samples;
}

}  // namespace

TachyonResult tachyon_render(const Options& opt, const std::string& exe, const std::string& stem,
                             const SceneGeometry& g, const Camera& cam, int samples,
                             const std::vector<uint8_t>& covered) {
  TachyonResult r;
  r.samples = samples;
  r.loadavg_1m = loadavg_1m();
  const std::string dat = opt.work_dir + "/" + stem + ".dat", ppm = opt.work_dir + "/" + stem + ".ppm",
                    log = opt.work_dir + "/" + stem + ".log";
  auto t0 = Clock::now();
  write_tachyon_scene(dat, g, cam, samples);
  r.scene_write_s = seconds_since(t0);
  std::remove(ppm.c_str());
  r.run = run_tachyon(exe, dat, ppm, opt.threads, log);
  if (!r.run.started || r.run.exit_code != 0) {
    r.error = "tachyon failed (exit " + std::to_string(r.run.exit_code) + "), log: " + log;
    return r;
  }
  PpmImage img;
  if (!read_ppm(ppm, &img, &r.error)) return r;
  if (img.width != cam.width() + 1 || img.height != cam.height() + 1) {
    r.error = "unexpected Tachyon image size " + std::to_string(img.width) + "x" + std::to_string(img.height);
    return r;
  }
  double best = -1;
  std::string tried;
  for (int cy = 0; cy <= 1; ++cy)
    for (int cx = 0; cx <= 1; ++cx) {
      TachyonAo t = decode_tachyon_ao(img, cam.width(), cam.height(), cx, cy);
      size_t mm = 0;
      double iou = coverage_iou(covered, t.covered, &mm);
      char buf[96];
      std::snprintf(buf, sizeof buf, " crop(%d,%d): IoU %.5f", cx, cy, iou);
      tried += buf;
      if (iou > best) { best = iou; r.ao = std::move(t); r.iou = iou; r.mismatches = mm; }
    }
  std::fprintf(stderr, "  tachyon %s alignment:%s -> crop (%d,%d)\n", stem.c_str(), tried.c_str(), r.ao.crop_x,
               r.ao.crop_y);
  if (!opt.keep_files) { std::remove(dat.c_str()); std::remove(ppm.c_str()); std::remove(log.c_str()); }
  r.ok = true;
  return r;
}

json tachyon_json(const std::string& structure, size_t atoms, const TachyonResult& t, const CenterPass& cp,
                  int threads) {
  json jt;
  jt["bench"] = "tachyon_render";
  jt["structure"] = structure;
  jt["spp"] = t.samples;
  if (!t.ok) {
    jt["error"] = t.error;
    return jt;
  }
  const ErrStats te = ao_error(t.ao.ao, cp, cp.interior, &t.ao.covered);
  const ErrStats tes = ao_error(t.ao.ao, cp, cp.smooth, &t.ao.covered);
  uint64_t tach_cov = 0;
  for (uint8_t c : t.ao.covered) tach_cov += c;
  jt["atoms"] = atoms;
  jt["width"] = cp.width;
  jt["height"] = cp.height;
  jt["seconds"] = r6(t.run.wall_s);
  jt["tachyon_reported_render_s"] = r6(t.run.render_s);
  jt["cpu_s"] = r6(t.run.cpu_s);
  jt["tachyon_reported_parse_s"] = r6(t.run.parse_s);
  jt["tachyon_reported_preprocess_s"] = r6(t.run.preprocess_s);
  jt["tachyon_reported_io_s"] = r6(t.run.io_s);
  jt["scene_write_s"] = r6(t.scene_write_s);
  // Tachyon's rays: one primary ray a pixel of its (W+1)x(H+1) image, N AO rays a hit.
  const double trays = double(cp.width + 1) * (cp.height + 1) + double(tach_cov) * t.samples;
  jt["rays_approx"] = uint64_t(trays);
  jt["rays_per_second"] = r6(t.run.render_s > 0 ? trays / t.run.render_s : kNaN);
  jt["rays_per_cpu_s"] = r6(t.run.cpu_s > 0 ? trays / t.run.cpu_s : kNaN);
  jt["ao_rmse_vs_converged"] = r6(te.rmse);
  jt["ao_rmse_vs_converged_smooth"] = r6(tes.rmse);
  jt["tachyon_ao_bias"] = r6(te.bias);
  jt["ao_maxerr_vs_converged"] = r6(te.max_abs);
  jt["eval_px"] = te.n;
  jt["tachyon_coverage_iou"] = r6(t.iou);
  jt["coverage_mismatch_px"] = t.mismatches;
  jt["crop"] = {t.ao.crop_x, t.ao.crop_y};
  jt["peak_rss_MB"] = r6(t.run.peak_rss_MB);
  jt["threads"] = threads;
  jt["loadavg_1m"] = t.loadavg_1m;
  return jt;
}

json compare_json(const std::string& structure, const OcularTiming& o, const TachyonResult& t, const CenterPass& cp) {
  const ErrStats te = ao_error(t.ao.ao, cp, cp.interior, &t.ao.covered);
  const ErrStats tes = ao_error(t.ao.ao, cp, cp.smooth, &t.ao.covered);
  const ErrStats oe = ao_error(*o.ao, cp, cp.interior, &t.ao.covered);  // the same pixels as te
  const ErrStats oes = ao_error(*o.ao, cp, cp.smooth, &t.ao.covered);
  const double ratio = t.run.wall_s / o.wall_s;
  json jc;
  jc["bench"] = "ref_vs_tachyon";
  jc["structure"] = structure;
  jc["spp"] = t.samples;
  jc["speed_ratio"] = r6(ratio);
  jc["speed_ratio_render_only"] = r6(t.run.render_s > 0 ? t.run.render_s / o.wall_s : kNaN);
  jc["speed_ratio_incl_bvh"] = r6(t.run.wall_s / (o.wall_s + o.bvh_s));
  jc["cpu_ratio"] = r6(t.run.cpu_s / o.cpu_s);
  jc["ocular_ao_rmse"] = r6(oe.rmse);
  jc["tachyon_ao_rmse"] = r6(te.rmse);
  jc["ocular_ao_rmse_smooth"] = r6(oes.rmse);
  jc["tachyon_ao_rmse_smooth"] = r6(tes.rmse);
  jc["rmse_ratio"] = r6(te.rmse / oe.rmse);
  jc["ocular_ao_bias"] = r6(oe.bias);
  jc["tachyon_ao_bias"] = r6(te.bias);
  jc["eval_px"] = oe.n;
  jc["target_met"] = ratio >= 3.0 && oe.rmse <= te.rmse;
  jc["target_met_cpu"] = t.run.cpu_s / o.cpu_s >= 3.0 && oe.rmse <= te.rmse;
  return jc;
}

// Calibration scenes: (a) an isolated sphere, where AO = 1 exactly at every hit (so the
// decoded value must be 1 up to Tachyon's estimator noise: it is 2/N sum cos(theta) over
// uniform directions, std sqrt(1/(3N)), the same directions at every pixel); (b) a small
// sphere 0.25 A above a big one (a near-plane), against Ocular's converged AO at the
// same center hits, and against the uniform-hemisphere AO for contrast.
void calibrate_tachyon(const Options& opt, const std::string& exe, const EmbreeDevice& device) {
  const bool quick = opt.quick;
  struct Case { std::string name; SceneGeometry g; Camera cam; int samples; int ref_samples; };
  std::vector<Case> cases;
  {
    SceneGeometry g;
    g.spheres.push_back({Vec3d{0, 0, 0}, 1.5, Rgb{1, 1, 1}, 0});
    cases.push_back(
        {"isolated_sphere", g,
         Camera(Projection::Perspective, Vec3d{0.3, 0.2, 9}, Vec3d{0, 0, 0}, Vec3d{0, 1, 0}, 30, 50, 96, 72), 1024,
         4096});
  }
  {
    SceneGeometry g;
    g.spheres.push_back({Vec3d{0, 0, 0}, 1.5, Rgb{1, 1, 1}, 0});
    g.spheres.push_back({Vec3d{0, -1.5 - 0.25 - 100.0, 0}, 100.0, Rgb{1, 1, 1}, 1});
    cases.push_back({"sphere_near_plane", g,
                     Camera(Projection::Perspective, Vec3d{1.0, 3.0, 9.0}, Vec3d{0, -0.8, 0}, Vec3d{0, 1, 0}, 40, 50,
                            128, 96),
                     2048, 4096});
  }
  // (c) the first benchmark structure at a low resolution and many samples: is Tachyon's
  // converged AO on a real molecule the same as Ocular's (a systematic difference would be
  // a definition or epsilon bias, not noise)?
  if (!opt.structures.empty()) {
    Scene scene = scene_for_structure(resolve_path(opt.structures[0]), ReprType::Spacefill);
    scene.image.width = quick ? 64 : 128;
    scene.image.height = quick ? 48 : 96;
    load_scene_structures(scene);
    SceneGeometry g = build_geometry(scene);
    Camera cam = make_camera(scene, g);
    const int ts = opt.calib_samples ? opt.calib_samples : (quick ? 512 : 4096);
    cases.push_back({"molecule_" + basename_no_ext(opt.structures[0]) + "_lowres", g, cam, ts, quick ? 1024 : 8192});
  }
  for (Case& c : cases) {
    EmbreeScene scene(device, c.g);
    CenterPass cp = center_pass(scene, c.cam, 1, c.ref_samples, kRefSeed);
    TachyonResult t = tachyon_render(opt, exe, "calib_" + c.name, c.g, c.cam, c.samples, cp.covered);
    json j;
    j["bench"] = "tachyon_calibration";
    j["case"] = c.name;
    j["width"] = c.cam.width();
    j["height"] = c.cam.height();
    j["tachyon_samples"] = c.samples;
    j["ocular_reference_samples"] = c.ref_samples;
    if (!t.ok) {
      j["error"] = t.error;
      emit(j);
      std::fprintf(stderr, "calibration %s failed: %s\n", c.name.c_str(), t.error.c_str());
      continue;
    }
    ErrStats e = ao_error(t.ao.ao, cp, cp.interior, &t.ao.covered);
    double mn = kInf, mx = -kInf, sum_t = 0, sum_r = 0, sum_u = 0, dsum_u = 0, dsum2_u = 0;
    size_t nt = 0, nu = 0;
    for (size_t p = 0; p < cp.covered.size(); ++p) {
      if (!cp.interior[p] || !t.ao.covered[p] || !std::isfinite(cp.ref_ao[p])) continue;
      mn = std::min(mn, double(t.ao.ao[p]));
      mx = std::max(mx, double(t.ao.ao[p]));
      sum_t += t.ao.ao[p];
      sum_r += cp.ref_ao[p];
      ++nt;
    }
    // Uniform-AO contrast on a quarter of the pixels (every 2nd in x and y), to keep it cheap.
    std::vector<float> ua(cp.covered.size(), float(kNaN));
    for (int jj = 0; jj < c.cam.height(); jj += 2)
      for (int ii = 0; ii < c.cam.width(); ii += 2) {
        const size_t p = size_t(jj) * c.cam.width() + ii;
        if (!cp.interior[p] || !t.ao.covered[p]) continue;
        SurfaceHit h;
        if (!scene.intersect(c.cam.generate_ray(ii + 0.5, jj + 0.5), 0.0, HUGE_VAL, &h)) continue;
        ua[p] = float(uniform_ao(scene, h.position, h.normal, c.ref_samples, p));
        double d = double(t.ao.ao[p]) - ua[p];
        sum_u += ua[p]; dsum_u += d; dsum2_u += d * d; ++nu;
      }
    // Correlation of Tachyon's error between horizontally adjacent pixels: ~0 for
    // independent per-pixel sampling, ~1 when every pixel reuses the same directions.
    double sx = 0, sy = 0, sxx = 0, syy = 0, sxy = 0;
    size_t nc = 0;
    for (int jj = 0; jj < c.cam.height(); ++jj)
      for (int ii = 0; ii + 1 < c.cam.width(); ++ii) {
        const size_t p = size_t(jj) * c.cam.width() + ii, q = p + 1;
        if (!cp.interior[p] || !cp.interior[q] || !t.ao.covered[p] || !t.ao.covered[q]) continue;
        const double a = double(t.ao.ao[p]) - cp.ref_ao[p], b = double(t.ao.ao[q]) - cp.ref_ao[q];
        sx += a; sy += b; sxx += a * a; syy += b * b; sxy += a * b; ++nc;
      }
    double corr = kNaN;
    if (nc > 2) {
      const double cov = sxy / nc - (sx / nc) * (sy / nc);
      const double va = sxx / nc - (sx / nc) * (sx / nc), vb = syy / nc - (sy / nc) * (sy / nc);
      if (va > 0 && vb > 0) corr = cov / std::sqrt(va * vb);
    }
    const int ci = c.cam.width() / 2, cj = c.cam.height() / 2;
    const size_t pc = size_t(cj) * c.cam.width() + ci;
    j["coverage_iou"] = r6(t.iou);
    j["coverage_mismatch_px"] = t.mismatches;
    j["crop"] = {t.ao.crop_x, t.ao.crop_y};
    j["pixels"] = e.n;
    j["ocular_converged_ao_mean"] = r6(nt ? sum_r / nt : kNaN);
    j["tachyon_ao_mean"] = r6(nt ? sum_t / nt : kNaN);
    j["tachyon_ao_min"] = r6(mn);
    j["tachyon_ao_max"] = r6(mx);
    j["tachyon_center_pixel_ao"] = r6(t.ao.covered[pc] ? double(t.ao.ao[pc]) : kNaN);
    j["ocular_center_pixel_ao"] = r6(cp.covered[pc] ? double(cp.ref_ao[pc]) : kNaN);
    j["tachyon_bias_vs_cosine_ao"] = r6(e.bias);
    j["tachyon_rmse_vs_cosine_ao"] = r6(e.rmse);
    j["uniform_ao_mean"] = r6(nu ? sum_u / nu : kNaN);
    j["tachyon_bias_vs_uniform_ao"] = r6(nu ? dsum_u / nu : kNaN);
    j["tachyon_rmse_vs_uniform_ao"] = r6(nu ? std::sqrt(dsum2_u / nu) : kNaN);
    j["tachyon_estimator_std_unoccluded"] = r6(std::sqrt(1.0 / (3.0 * c.samples)));
    j["tachyon_error_neighbor_corr"] = r6(corr);
    emit(j);
  }
}


}  // namespace ocular::bench
