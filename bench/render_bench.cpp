// ocular_render_bench: speed and accuracy of the reference backend's ambient occlusion,
// side by side with Tachyon (the ray tracer VMD uses) on the same spheres and camera, at
// equal AO samples per pixel.
//
// stdout: one JSON object per line (machine-readable); stderr: human notes.
// See bench/README.md for the keys and a measured table.
//
// Lines:
//   meta                 date, CPU, options, versions
//   tachyon_calibration  Tachyon's AO encoding and alignment checked on tiny scenes
//   ref_converged        the converged AO reference of a structure (converged_reference.h)
//   ref_render           one Ocular render (structure x AO spp; "variant": "main" with K AO
//                        rays a sample, "k1" with one, "equal_error" for the search below)
//   tachyon_render       one Tachyon render (structure x AO spp)
//   ref_vs_tachyon       the comparison of the two (structure x AO spp x variant)
//   ref_equal_error      the fewest AO samples at which Ocular's error is at most Tachyon's
//                        at its largest sample count, and the time ratio there
//   ref_breakdown        where Ocular's time goes, from the public API only: renders with
//                        AoMethod::None (center rays, jittered primary rays, shading) against
//                        AoMethod::Ray, ray counts from ReferenceStats
//
// "spp" is always AO samples per pixel (Tachyon's SAMPLES): Ocular renders it as
// primary_spp = spp / K jittered primary samples with K = ao_rays_per_sample AO rays each.
#include <embree3/rtcore.h>
#include <sys/stat.h>
#include <tbb/global_control.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <map>
#include <string>
#include <thread>
#include <vector>

#include "bench/bench_util.h"
#include "bench/converged_reference.h"
#include "bench/render_bench_options.h"
#include "bench/tachyon_compare.h"
#include "common/render/camera.h"
#include "common/scene/default_scene.h"
#include "common/scene/representation.h"
#include "common/render/framing.h"
#include "common/scene/scene.h"
#include "cpu_ref/render/embree_scene.h"
#include "cpu_ref/render/reference_renderer.h"

using namespace ocular;
using namespace ocular::bench;

namespace {

struct StructureInfo {
  std::string name;
  size_t atoms = 0, spheres = 0;
  double load_s = 0, bvh_s = 0, bvh_internal_s = 0;
};

struct OcularRender {
  OcularSamples s;
  Frame frame;
  ReferenceStats st;
  double wall_s = 0, cpu_s = 0, loadavg = kNaN;
};

OcularRender render_ocular(const EmbreeScene& escene, const Camera& camera, const Scene& scene,
                           const OcularSamples& s) {
  OcularRender r;
  r.s = s;
  RenderSpec ro;
  ro.spp = s.primary_spp;
  ro.ao_rays_per_sample = s.ao_rays;
  ro.seed = scene.render.seed;
  r.loadavg = loadavg_1m();
  auto t0 = Clock::now();
  const double c0 = process_cpu_s();
  r.frame = render_reference(escene, camera, scene, ro, &r.st);
  r.wall_s = seconds_since(t0);
  r.cpu_s = process_cpu_s() - c0;
  return r;
}

json render_json(const StructureInfo& info, const char* variant, const OcularRender& r, const CenterPass& cp,
                 int threads) {
  const ErrStats e = ao_error(r.frame.ao, cp, cp.interior);
  const ErrStats es = ao_error(r.frame.ao, cp, cp.smooth);
  // Coverage of Ocular's own planes (a sanity check: atom_id comes from the center rays).
  size_t alpha_cov = 0, id_cov = 0;
  for (size_t p = 0; p < r.frame.pixel_count(); ++p) {
    alpha_cov += r.frame.rgba[4 * p + 3] > 0;
    id_cov += r.frame.atom_id.empty() ? 0 : r.frame.atom_id[p] >= 0;
  }
  const double rays = double(r.st.primary_rays + r.st.ao_rays);
  json j;
  j["bench"] = "ref_render";
  j["structure"] = info.name;
  j["variant"] = variant;
  j["atoms"] = info.atoms;
  j["spheres"] = info.spheres;
  j["width"] = cp.width;
  j["height"] = cp.height;
  j["spp"] = r.s.ao_spp;
  if (r.s.requested != r.s.ao_spp) j["spp_requested"] = r.s.requested;
  j["primary_spp"] = r.s.primary_spp;
  j["ao_rays_per_sample"] = r.s.ao_rays;
  j["seconds"] = r6(r.wall_s);
  j["rays_per_second"] = r6(rays / r.wall_s);
  j["cpu_s"] = r6(r.cpu_s);
  j["rays_per_cpu_s"] = r6(rays / std::max(1e-9, r.cpu_s));
  j["primary_rays"] = r.st.primary_rays;
  j["ao_rays"] = r.st.ao_rays;
  j["bvh_build_s"] = r6(info.bvh_s);
  j["bvh_build_s_internal"] = r6(info.bvh_internal_s);
  j["ao_stderr_mean"] = r6(r.st.ao_stderr_mean);
  j["ao_stderr_max"] = r6(r.st.ao_stderr_max);
  j["ao_rmse_vs_converged"] = r6(e.rmse);
  j["ao_bias_vs_converged"] = r6(e.bias);
  j["ao_maxerr_vs_converged"] = r6(e.max_abs);
  j["ao_rmse_vs_converged_smooth"] = r6(es.rmse);
  j["eval_px"] = e.n;
  j["eval_px_smooth"] = es.n;
  j["coverage_px_alpha"] = alpha_cov;
  j["coverage_px_atom_id"] = id_cov;
  j["peak_rss_MB"] = r6(peak_rss_MB());
  j["threads"] = threads;
  j["load_geometry_s"] = r6(info.load_s);
  j["loadavg_1m"] = r.loadavg;
  std::fprintf(stderr, "  ocular %s %s: %d AO spp = %d x %d: %.3f s (%.3f CPU-s), AO RMSE %.5f (%zu px)\n",
               info.name.c_str(), variant, r.s.ao_spp, r.s.primary_spp, r.s.ao_rays, r.wall_s, r.cpu_s, e.rmse, e.n);
  return j;
}

// ref_vs_tachyon for one Ocular render, with its sample split.
json compare_line(const StructureInfo& info, const char* variant, const OcularRender& o, const TachyonResult& t,
                  const CenterPass& cp) {
  json jc = compare_json(info.name, OcularTiming{&o.frame.ao, o.wall_s, o.cpu_s, info.bvh_s}, t, cp);
  jc["variant"] = variant;
  jc["primary_spp"] = o.s.primary_spp;
  jc["ao_rays_per_sample"] = o.s.ao_rays;
  std::fprintf(stderr,
               "  tachyon %s %d AO spp: %.3f s (%.3f CPU-s), AO RMSE %.5f, IoU %.5f -> %s ratio %.2f (CPU %.2f)\n",
               info.name.c_str(), t.samples, t.run.wall_s, t.run.cpu_s, double(jc["tachyon_ao_rmse"]), t.iou, variant,
               double(jc["speed_ratio"]), double(jc["cpu_ratio"]));
  return jc;
}

// Ocular's AO samples per pixel at which its RMSE (log-log, piecewise linear in the
// measured points; extrapolated from the two nearest beyond them) reaches `target`.
double interpolate_spp(const std::vector<std::pair<int, double>>& pts, double target) {
  if (pts.empty()) return kNaN;
  if (pts.size() == 1) return pts[0].first * std::pow(pts[0].second / target, 2.0);  // 1/sqrt(n)
  size_t i = 1;
  while (i + 1 < pts.size() && pts[i].second > target) ++i;
  const double x0 = std::log(pts[i - 1].first), x1 = std::log(pts[i].first);
  const double y0 = std::log(pts[i - 1].second), y1 = std::log(pts[i].second);
  if (!(y1 < y0)) return pts[i].second <= target ? pts[i].first : kNaN;
  return std::exp(x0 + (std::log(target) - y0) * (x1 - x0) / (y1 - y0));
}

// The fewest primary samples c (AO spp c*K) whose RMSE (on Tachyon's pixels) is at most
// Tachyon's at its largest sample count: start at the interpolated estimate, then step
// by one primary sample (K AO samples) until the boundary is bracketed.
json equal_error(const Options& opt, const StructureInfo& info, const EmbreeScene& escene, const Camera& camera,
                 const Scene& scene, const CenterPass& cp, const TachyonResult& t,
                 const std::vector<std::pair<int, double>>& pts) {
  const double target = ao_error(t.ao.ao, cp, cp.interior, &t.ao.covered).rmse;
  const double est = interpolate_spp(pts, target);
  const int K = opt.ao_rays;
  int c = std::isfinite(est) ? std::max(1, int(std::ceil(est / K - 1e-9))) : 1;
  c = std::min(c, std::max(1, 4 * t.samples / K));
  struct M { double rmse, wall, cpu; };
  std::map<int, M> m;
  int renders = 0;
  auto get = [&](int cc) -> const M& {
    auto it = m.find(cc);
    if (it != m.end()) return it->second;
    OcularRender r = render_ocular(escene, camera, scene, ocular_samples(cc * K, K));
    json j = render_json(info, "equal_error", r, cp, opt.threads);
    emit(j);
    ++renders;
    return m[cc] = M{ao_error(r.frame.ao, cp, cp.interior, &t.ao.covered).rmse, r.wall_s, r.cpu_s};
  };
  int found = 0;
  while (renders < 8) {
    if (get(c).rmse <= target) {
      found = c;
      if (c == 1 || (m.count(c - 1) && m[c - 1].rmse > target)) break;
      --c;
    } else {
      if (m.count(c + 1) && m[c + 1].rmse <= target) { found = c + 1; break; }
      ++c;
    }
  }
  json j;
  j["bench"] = "ref_equal_error";
  j["structure"] = info.name;
  j["tachyon_spp"] = t.samples;
  j["tachyon_ao_rmse"] = r6(target);
  j["tachyon_s"] = r6(t.run.wall_s);
  j["tachyon_cpu_s"] = r6(t.run.cpu_s);
  j["ocular_spp_interpolated"] = r6(est);
  j["found"] = found > 0;
  j["ao_rays_per_sample"] = K;
  j["renders"] = renders;
  if (found) {
    const M& f = m[found];
    j["ocular_spp"] = found * K;
    j["primary_spp"] = found;
    j["ocular_ao_rmse"] = r6(f.rmse);
    if (m.count(found - 1)) j["ocular_ao_rmse_one_step_fewer"] = r6(m[found - 1].rmse);
    j["ocular_s"] = r6(f.wall);
    j["ocular_cpu_s"] = r6(f.cpu);
    j["speed_ratio"] = r6(t.run.wall_s / f.wall);
    j["cpu_ratio"] = r6(t.run.cpu_s / f.cpu);
    std::fprintf(stderr, "  equal error %s: Tachyon %d spp RMSE %.5f; Ocular %d AO spp RMSE %.5f: ratio %.2f "
                         "(CPU %.2f)\n",
                 info.name.c_str(), t.samples, target, found * K, f.rmse, t.run.wall_s / f.wall, t.run.cpu_s / f.cpu);
  }
  j["loadavg_1m"] = loadavg_1m();
  return j;
}

// Where a render's time goes, by difference of whole renders through the public API:
//   fixed:   AoMethod::None at 1 primary sample (center rays, 1 sample, allocation, resolve);
//   primary: AoMethod::None at primary_spp (+ jittered primary rays, their sampling, shading);
//   full:    AoMethod::Ray at primary_spp x K (+ AO direction sampling and AO rays).
// Each is the lower CPU time of two runs (the machine is shared).
json breakdown(const Options& opt, const StructureInfo& info, const EmbreeScene& escene, const Camera& camera,
               const Scene& scene) {
  const OcularSamples s = ocular_samples(opt.breakdown_spp, opt.ao_rays);
  Scene none = scene;
  none.ao.method = AoMethod::None;
  struct Part { const char* key; const Scene* sc; OcularSamples s; };
  const Part parts[3] = {{"fixed", &none, ocular_samples(1, 1)},
                         {"primary", &none, ocular_samples(s.primary_spp, 1)},
                         {"full", &scene, s}};
  struct Meas { double wall = 0, cpu = 0; ReferenceStats st; };
  Meas meas[3];
  json j;
  j["bench"] = "ref_breakdown";
  j["structure"] = info.name;
  j["spp"] = s.ao_spp;
  j["primary_spp"] = s.primary_spp;
  j["ao_rays_per_sample"] = s.ao_rays;
  j["loadavg_1m"] = loadavg_1m();
  for (int k = 0; k < 3; ++k) {
    for (int rep = 0; rep < 2; ++rep) {
      OcularRender r = render_ocular(escene, camera, *parts[k].sc, parts[k].s);
      if (rep == 0 || r.cpu_s < meas[k].cpu) meas[k] = Meas{r.wall_s, r.cpu_s, r.st};
    }
    const std::string key = parts[k].key;
    j[key + "_s"] = r6(meas[k].wall);
    j[key + "_cpu_s"] = r6(meas[k].cpu);
    j[key + "_primary_rays"] = meas[k].st.primary_rays;
    j[key + "_ao_rays"] = meas[k].st.ao_rays;
  }
  const Meas &f = meas[0], &pr = meas[1], &fu = meas[2];
  const double dprim = double(pr.st.primary_rays - f.st.primary_rays);
  j["cpu_ns_per_primary_sample"] = r6(dprim > 0 ? (pr.cpu - f.cpu) / dprim * 1e9 : kNaN);
  j["cpu_ns_per_ao_ray"] = r6(fu.st.ao_rays ? (fu.cpu - pr.cpu) / double(fu.st.ao_rays) * 1e9 : kNaN);
  j["share_fixed"] = r6(f.cpu / fu.cpu);
  j["share_primary_samples"] = r6((pr.cpu - f.cpu) / fu.cpu);
  j["share_ao"] = r6((fu.cpu - pr.cpu) / fu.cpu);
  std::fprintf(stderr, "  breakdown %s at %d AO spp: fixed %.3f, primary samples %.3f, AO %.3f CPU-s; %.0f ns a "
               "primary sample, %.0f ns an AO ray (CPU)\n", info.name.c_str(), s.ao_spp, f.cpu, pr.cpu - f.cpu,
               fu.cpu - pr.cpu, double(j["cpu_ns_per_primary_sample"]), double(j["cpu_ns_per_ao_ray"]));
  return j;
}

void emit_meta(const Options& opt, const std::string& tachyon_exe) {
  json m = machine_meta();
  m["threads"] = opt.threads;
  m["width"] = opt.width;
  m["height"] = opt.height;
  m["spp"] = opt.spp;
  m["spp_unit"] = "AO samples per pixel";
  m["ao_rays_per_sample"] = opt.ao_rays;
  m["k1_spp"] = opt.k1_spp;
  m["structures"] = opt.structures;
  m["ref_stride"] = opt.ref_stride;
  m["ref_samples"] = opt.ref_samples;
  m["tachyon"] = tachyon_exe.empty() ? json(nullptr) : json(tachyon_exe);
  m["embree"] = std::to_string(RTC_VERSION_MAJOR) + "." + std::to_string(RTC_VERSION_MINOR) + "." +
                std::to_string(RTC_VERSION_PATCH);
  m["loadavg_1m"] = loadavg_1m();
  emit(m);
}

// Every line of one structure. Returns the number of failed Tachyon runs.
int bench_structure(const Options& opt, const std::string& tachyon_exe, const EmbreeDevice& device,
                    const std::string& structure_path) {
  StructureInfo info;
  info.name = basename_no_ext(structure_path);
  auto tl = Clock::now();
  Scene scene = scene_for_structure(resolve_path(structure_path), ReprType::Spacefill);
  scene.image.width = opt.width;
  scene.image.height = opt.height;
  scene.ao.method = AoMethod::Ray;
  scene.ao.max_distance_A = kInf;  // Tachyon has no AO range: unbounded on both sides
  load_scene_structures(scene);
  SceneGeometry geometry = build_geometry(scene);
  Camera camera = make_camera(scene, geometry);
  info.load_s = seconds_since(tl);
  info.atoms = scene.structures[0].data->atom_count();
  info.spheres = geometry.spheres.size();
  auto tb = Clock::now();
  EmbreeScene escene(device, geometry);
  info.bvh_s = seconds_since(tb);
  info.bvh_internal_s = escene.build_seconds();
  std::fprintf(stderr, "%s: %zu atoms, %zu spheres, load+geometry %.3f s, BVH %.4f s\n", info.name.c_str(), info.atoms,
               info.spheres, info.load_s, info.bvh_s);

  const CenterPass cp = center_pass(escene, camera, opt.ref_stride, opt.ref_samples, kRefSeed);
  {
    json j = converged_json(cp, info.name.c_str());
    j["threads"] = opt.threads;
    j["loadavg_1m"] = loadavg_1m();
    emit(j);
  }

  int failures = 0;
  std::map<int, TachyonResult> tachyon;  // by AO spp
  auto tachyon_at = [&](int spp) -> const TachyonResult* {
    if (tachyon_exe.empty()) return nullptr;
    auto it = tachyon.find(spp);
    if (it == tachyon.end()) {
      it = tachyon.emplace(spp, tachyon_render(opt, tachyon_exe, info.name + "_spp" + std::to_string(spp), geometry,
                                               camera, spp, cp.covered)).first;
      emit(tachyon_json(info.name, info.atoms, it->second, cp, opt.threads));
      if (!it->second.ok) {
        std::fprintf(stderr, "  tachyon %s spp %d failed: %s\n", info.name.c_str(), spp, it->second.error.c_str());
        ++failures;
      }
    }
    return it->second.ok ? &it->second : nullptr;
  };

  // The main rows: AO spp S as S/K samples with K AO rays each. Their RMSEs on Tachyon's
  // pixels feed the equal-error search.
  std::vector<std::pair<int, double>> points;
  int max_spp = 0;
  for (int requested : opt.spp) {
    const OcularSamples s = ocular_samples(requested, opt.ao_rays);
    if (s.ao_spp != requested)
      std::fprintf(stderr, "note: %d AO spp is not a multiple of K = %d: rendered (and compared) at %d = %d x %d\n",
                   requested, s.ao_rays, s.ao_spp, s.primary_spp, s.ao_rays);
    OcularRender r = render_ocular(escene, camera, scene, s);
    emit(render_json(info, "main", r, cp, opt.threads));
    const TachyonResult* t = tachyon_at(s.ao_spp);
    if (!t) continue;
    json jc = compare_line(info, "main", r, *t, cp);
    emit(jc);
    points.emplace_back(s.ao_spp, double(jc["ocular_ao_rmse"]));
    max_spp = std::max(max_spp, s.ao_spp);
  }
  // The old behaviour (one AO ray a primary sample) in the same run.
  if (opt.k1_spp > 0) {
    OcularRender r = render_ocular(escene, camera, scene, ocular_samples(opt.k1_spp, 1));
    emit(render_json(info, "k1", r, cp, opt.threads));
    if (const TachyonResult* t = tachyon_at(opt.k1_spp)) emit(compare_line(info, "k1", r, *t, cp));
  }
  if (opt.equal_error && max_spp > 0) {
    std::sort(points.begin(), points.end());
    emit(equal_error(opt, info, escene, camera, scene, cp, tachyon.at(max_spp), points));
  }
  if (opt.breakdown) emit(breakdown(opt, info, escene, camera, scene));
  return failures;
}

}  // namespace

int main(int argc, char** argv) {
  Options opt = parse_options(argc, argv);
  tbb::global_control tbb_threads(tbb::global_control::max_allowed_parallelism, size_t(opt.threads));

  std::string tachyon_exe;
  if (!opt.skip_tachyon) {
    tachyon_exe = find_executable(opt.tachyon);
    if (tachyon_exe.empty())
      std::fprintf(stderr, "note: '%s' not found on PATH: skipping the Tachyon comparison\n", opt.tachyon.c_str());
  }
  bool made_work_dir = false;
  if (!tachyon_exe.empty()) {
    if (opt.work_dir.empty()) {
      char tmpl[] = "/tmp/ocular_render_bench_XXXXXX";
      if (!mkdtemp(tmpl)) { std::perror("mkdtemp"); return 1; }
      opt.work_dir = tmpl;
      made_work_dir = true;
    } else {
      mkdir(opt.work_dir.c_str(), 0755);
    }
  }
  std::fprintf(stderr, "ocular_render_bench: %dx%d, %d threads, AO spp", opt.width, opt.height, opt.threads);
  for (int s : opt.spp) std::fprintf(stderr, " %d", s);
  std::fprintf(stderr, " (K = %d AO rays a sample; K = 1 row at %d), converged reference: every %d-th pixel, %d "
               "samples; tachyon: %s\n", opt.ao_rays, opt.k1_spp, opt.ref_stride, opt.ref_samples,
               tachyon_exe.empty() ? "off" : tachyon_exe.c_str());
  emit_meta(opt, tachyon_exe);

  int failures = 0;
  try {
    EmbreeDevice device;
    if (!tachyon_exe.empty() && opt.calibrate) calibrate_tachyon(opt, tachyon_exe, device);
    for (const std::string& sp : opt.structures) failures += bench_structure(opt, tachyon_exe, device, sp);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "ocular_render_bench: %s\n", e.what());
    return 1;
  }
  if (made_work_dir && !opt.keep_files) rmdir(opt.work_dir.c_str());
  return failures ? 1 : 0;
}
