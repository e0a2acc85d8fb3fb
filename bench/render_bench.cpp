// ocular_render_bench: speed and accuracy of the reference backend's ambient occlusion,
// side by side with Tachyon (the ray tracer VMD uses) on the same spheres and camera.
//
// stdout: one JSON object per line (machine-readable); stderr: human notes.
// See bench/README.md for the keys and a measured table.
//
// Lines:
//   meta                 date, CPU, options, versions
//   tachyon_calibration  Tachyon's AO encoding and alignment checked on tiny scenes
//   ref_converged        the converged AO reference of a structure (see below)
//   ref_render           one Ocular render (structure x spp)
//   tachyon_render       one Tachyon render (structure x spp)
//   ref_vs_tachyon       the comparison of the two (structure x spp)
//   ref_breakdown        where Ocular's time goes: ray throughput of each part, and of raw
//                        Embree calls (single rays, 8/16-wide packets, FTZ, non-robust)
//
// The converged reference. Ocular's AO plane is, per pixel, the mean over jittered
// samples inside the pixel (each: a primary ray at a jittered position and one
// cosine-weighted AO ray from its hit); Tachyon (without antialiasing) takes all its AO
// rays from the pixel-center hit. A full 1024x768 render at thousands of spp would take
// hours on 2 cores, so the reference is computed on a subsampled grid of pixels (every
// `stride`-th pixel in x and y): at each, the exact pixel-center hit (the same hit as
// Ocular's Z/N/atom_id planes and as Tachyon's primary ray), and Ocular's own estimator
// (estimate_ao: cosine-weighted, Owen-scrambled Sobol directions) with many samples and a
// seed unrelated to the renders' (so its errors are independent of theirs). The
// comparison is of AO only, over grid pixels covered in both images and not within one
// pixel of a coverage edge (all 8 neighbours' center rays hit): there, the footprint mean
// and the center value differ only at the silhouette. They also differ where a pixel
// straddles a depth discontinuity inside the molecule (an atom in front of another far
// behind); `*_rmse_smooth` excludes those pixels too (|dz| to a neighbour > 0.5 A), to
// show how much of the RMSE that footprint effect accounts for.
#include <embree3/rtcore.h>
#include <xmmintrin.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <tbb/blocked_range2d.h>
#include <tbb/combinable.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <fstream>
#include <iostream>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "bench/tachyon_scene.h"
#include "common/camera.h"
#include "common/default_scene.h"
#include "common/error.h"
#include "common/representation.h"
#include "common/sampler.h"
#include "common/scene.h"
#include "common/shading.h"
#include "cpu_ref/ao_estimator.h"
#include "cpu_ref/embree_scene.h"
#include "cpu_ref/hemisphere_sampling.h"
#include "cpu_ref/reference_renderer.h"

#ifndef OCULAR_SOURCE_DIR
#define OCULAR_SOURCE_DIR "."
#endif

using namespace ocular;
using namespace ocular::bench;
using json = nlohmann::ordered_json;
using Clock = std::chrono::steady_clock;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr uint64_t kRefSeed = 0x0c0ffee5eedULL;  // converged reference: unrelated to the renders' seed 0
constexpr double kDepthJumpA = 0.5;              // "smooth" mask: |dz| to any neighbour at most this

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

double peak_rss_MB() {
  struct rusage ru {};
  getrusage(RUSAGE_SELF, &ru);
  return double(ru.ru_maxrss) / 1024.0;  // kilobytes on Linux
}

// CPU time of this process (all threads), seconds: robust to other processes' load on
// a shared machine, unlike wall time (TBB's idle spinning counts, against Ocular).
double process_cpu_s() {
  struct rusage ru {};
  getrusage(RUSAGE_SELF, &ru);
  return double(ru.ru_utime.tv_sec + ru.ru_stime.tv_sec) + 1e-6 * double(ru.ru_utime.tv_usec + ru.ru_stime.tv_usec);
}

double thread_cpu_s() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

double loadavg_1m() {
  double l = kNaN;
  if (std::FILE* f = std::fopen("/proc/loadavg", "r")) {
    if (std::fscanf(f, "%lf", &l) != 1) l = kNaN;
    std::fclose(f);
  }
  return l;
}

void emit(const json& j) {
  std::cout << j.dump() << "\n";
  std::cout.flush();
}

// Rounded for readability in the JSON (NaN stays NaN -> null).
double r6(double x) { return std::isfinite(x) ? std::round(x * 1e6) / 1e6 : x; }

bool file_exists(const std::string& p) {
  struct stat st {};
  return stat(p.c_str(), &st) == 0;
}

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, sep))
    if (!item.empty()) out.push_back(item);
  return out;
}

std::string basename_no_ext(const std::string& p) {
  std::string b = p.substr(p.find_last_of('/') == std::string::npos ? 0 : p.find_last_of('/') + 1);
  size_t dot = b.find('.');
  return dot == std::string::npos ? b : b.substr(0, dot);
}

// ---------------------------------------------------------------------------------------
// Options

struct Options {
  int width = 1024, height = 768;
  std::vector<int> spp{16, 64, 256};
  std::vector<std::string> structures{"scenes/structures/1crn.pdb", "scenes/structures/1af6.pdb"};
  bool skip_tachyon = false;
  bool breakdown = true;
  bool calibrate = true;
  bool keep_files = false;
  bool quick = false;
  int calib_samples = 0;      // Tachyon samples of the molecule calibration case (0: default)
  int threads = 0;            // 0: hardware concurrency
  int ref_stride = 8;         // converged reference grid
  int ref_samples = 16384;    // converged reference AO samples a grid pixel
  int breakdown_rays = 4;     // rays a pixel in the raw-Embree comparison
  int breakdown_spp = 16;     // spp of the renderer-replica variants
  std::string tachyon = "tachyon";
  std::string work_dir;       // Tachyon scene/image files (default: a fresh /tmp folder)
};

[[noreturn]] void usage(int code) {
  std::fprintf(code ? stderr : stdout,
               "usage: ocular_render_bench [--size WxH] [--spp-list 16,64,256] [--structures a.pdb,b.pdb]\n"
               "         [--skip-tachyon] [--quick] [--threads N] [--ref-stride S] [--ref-samples N]\n"
               "         [--no-breakdown] [--breakdown-rays N] [--breakdown-spp N] [--no-calibration]\n"
               "         [--calib-samples N]\n"
               "         [--tachyon PATH] [--work-dir DIR] [--keep-files]\n"
               "JSON lines on stdout, notes on stderr. See bench/README.md.\n");
  std::exit(code);
}

int to_int(const std::string& s, const char* what) {
  char* end = nullptr;
  long v = std::strtol(s.c_str(), &end, 10);
  if (end == s.c_str() || *end != '\0' || v <= 0 || v > 1000000) {
    std::fprintf(stderr, "bad %s: '%s'\n", what, s.c_str());
    std::exit(2);
  }
  return int(v);
}

Options parse_options(int argc, char** argv) {
  Options o;
  bool quick = false, size_set = false, spp_set = false, structures_set = false, stride_set = false,
       samples_set = false, brays_set = false, bspp_set = false;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) { std::fprintf(stderr, "%s needs a value\n", a.c_str()); std::exit(2); }
      return argv[++i];
    };
    if (a == "-h" || a == "--help") usage(0);
    else if (a == "--size") {
      std::string v = value();
      size_t x = v.find_first_of("xX");
      if (x == std::string::npos) { std::fprintf(stderr, "bad --size '%s' (WxH)\n", v.c_str()); std::exit(2); }
      o.width = to_int(v.substr(0, x), "width");
      o.height = to_int(v.substr(x + 1), "height");
      size_set = true;
    } else if (a == "--spp-list") {
      o.spp.clear();
      for (auto& s : split(value(), ',')) o.spp.push_back(to_int(s, "spp"));
      if (o.spp.empty()) usage(2);
      spp_set = true;
    } else if (a == "--structures") {
      o.structures = split(value(), ',');
      if (o.structures.empty()) usage(2);
      structures_set = true;
    } else if (a == "--skip-tachyon") o.skip_tachyon = true;
    else if (a == "--quick") quick = true;
    else if (a == "--threads") o.threads = to_int(value(), "threads");
    else if (a == "--ref-stride") { o.ref_stride = to_int(value(), "ref stride"); stride_set = true; }
    else if (a == "--ref-samples") { o.ref_samples = to_int(value(), "ref samples"); samples_set = true; }
    else if (a == "--no-breakdown") o.breakdown = false;
    else if (a == "--breakdown-rays") { o.breakdown_rays = to_int(value(), "breakdown rays"); brays_set = true; }
    else if (a == "--breakdown-spp") { o.breakdown_spp = to_int(value(), "breakdown spp"); bspp_set = true; }
    else if (a == "--no-calibration") o.calibrate = false;
    else if (a == "--calib-samples") o.calib_samples = to_int(value(), "calibration samples");
    else if (a == "--tachyon") o.tachyon = value();
    else if (a == "--work-dir") o.work_dir = value();
    else if (a == "--keep-files") o.keep_files = true;
    else { std::fprintf(stderr, "unknown option '%s'\n", a.c_str()); usage(2); }
  }
  o.quick = quick;
  if (quick) {  // a CI smoke run: seconds, not minutes; explicit flags still win
    if (!size_set) { o.width = 128; o.height = 96; }
    if (!spp_set) o.spp = {4, 16};
    if (!structures_set) o.structures = {"scenes/structures/1crn.pdb"};
    if (!stride_set) o.ref_stride = 2;
    if (!samples_set) o.ref_samples = 1024;
    if (!brays_set) o.breakdown_rays = 2;
    if (!bspp_set) o.breakdown_spp = 4;
  }
  if (o.threads == 0) o.threads = int(std::max(1u, std::thread::hardware_concurrency()));
  return o;
}

std::string resolve_path(const std::string& p) {
  if (file_exists(p) || (!p.empty() && p[0] == '/')) return p;
  std::string alt = std::string(OCULAR_SOURCE_DIR) + "/" + p;
  return file_exists(alt) ? alt : p;
}

// ---------------------------------------------------------------------------------------
// The center pass: exact pixel-center hits for every pixel (coverage, depth), and the
// converged AO at the grid pixels.

struct CenterPass {
  int width = 0, height = 0, stride = 1, samples = 0;
  std::vector<uint8_t> covered;   // center ray hits
  std::vector<float> z;           // +inf where not covered
  std::vector<uint8_t> interior;  // covered and all 8 neighbours covered
  std::vector<uint8_t> smooth;    // interior and no depth jump > kDepthJumpA to a neighbour
  std::vector<uint8_t> grid;      // converged AO computed here (grid pixel and covered)
  std::vector<float> ref_ao, ref_se;
  double coverage_seconds = 0, ao_seconds = 0;
  uint64_t primary_rays = 0, ao_rays = 0;
  size_t grid_pixels = 0;
};

bool on_grid(int i, int j, int stride) { return (i % stride) == stride / 2 && (j % stride) == stride / 2; }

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

struct ErrStats {
  size_t n = 0;
  double rmse = kNaN, bias = kNaN, max_abs = kNaN;
};

// AO error against the converged reference over the pixels where mask[p] (and the
// reference exists and both values are finite).
ErrStats ao_error(const std::vector<float>& ao, const CenterPass& cp, const std::vector<uint8_t>& mask,
                  const std::vector<uint8_t>* also = nullptr) {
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

// ---------------------------------------------------------------------------------------
// Tachyon

struct TachyonResult {
  bool ok = false;
  TachyonRun run;
  TachyonAo ao;
  double iou = kNaN;
  size_t mismatches = 0;
  double scene_write_s = 0;
  std::string error;
};

// Writes the scene, runs Tachyon, reads its image, and aligns it with `covered` (the
// crop among the four possible ones with the best coverage IoU; on this Tachyon build it
// is (0, 1): see tachyon_scene.h).
TachyonResult tachyon_render(const Options& opt, const std::string& exe, const std::string& stem,
                             const SceneGeometry& g, const Camera& cam, int samples,
                             const std::vector<uint8_t>& covered) {
  TachyonResult r;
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

// Uniform-hemisphere (unweighted) visible fraction: the *other* common AO definition,
// used only by the calibration to tell which one Tachyon estimates.
double uniform_ao(const EmbreeScene& scene, const Vec3d& p, const Vec3d& n, int samples, uint64_t stream) {
  const double eps = scene.ray_epsilon(p);
  int vis = 0;
  for (int s = 0; s < samples; ++s) {
    Sample2 u = sample_2d(kRefSeed ^ 0x55, stream, uint32_t(s), 1);
    const double z = u.u, r = std::sqrt(std::max(0.0, 1 - z * z)), phi = 2 * 3.14159265358979323846 * u.v;
    Vec3d w = to_world(Vec3d{r * std::cos(phi), r * std::sin(phi), z}, n);
    vis += scene.occluded(p + n * eps, w, 0.0, kInf) ? 0 : 1;
  }
  return double(vis) / samples;
}

// Calibration scenes: (a) an isolated sphere, where AO = 1 exactly at every hit (so the
// decoded value must be 1 up to Tachyon's estimator noise: it is 2/N sum cos(theta) over
// uniform directions, std sqrt(1/(3N)), the same directions at every pixel); (b) a small
// sphere 0.25 A above a big one (a near-plane), against Ocular's converged AO at the
// same center hits, and against the uniform-hemisphere AO for contrast.
void calibrate_tachyon(const Options& opt, const std::string& exe, const EmbreeDevice& device, bool quick) {
  struct Case { std::string name; SceneGeometry g; Camera cam; int samples; int ref_samples; };
  std::vector<Case> cases;
  {
    SceneGeometry g;
    g.spheres.push_back({Vec3d{0, 0, 0}, 1.5, Rgb{1, 1, 1}, 0});
    cases.push_back({"isolated_sphere", g,
                     Camera(Projection::Perspective, Vec3d{0.3, 0.2, 9}, Vec3d{0, 0, 0}, Vec3d{0, 1, 0}, 30, 50, 96, 72),
                     1024, 4096});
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

// ---------------------------------------------------------------------------------------
// Breakdown: ray throughput of the parts of a render, and of raw Embree calls on the
// same rays (float spheres, no double-precision re-intersection), single and 8-wide.

struct RawEmbree {
  RTCScene scene = nullptr;
  Vec3d shift;
  RawEmbree(const EmbreeDevice& device, const SceneGeometry& g, bool robust = true) {
    Bounds3d b = g.bounds();
    shift = b.center();
    scene = rtcNewScene(device.get());
    if (robust) rtcSetSceneFlags(scene, RTC_SCENE_FLAG_ROBUST);
    rtcSetSceneBuildQuality(scene, RTC_BUILD_QUALITY_HIGH);
    RTCGeometry geom = rtcNewGeometry(device.get(), RTC_GEOMETRY_TYPE_SPHERE_POINT);
    auto* v = static_cast<float*>(
        rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT4, 4 * sizeof(float), g.spheres.size()));
    for (size_t i = 0; i < g.spheres.size(); ++i) {
      Vec3d c = g.spheres[i].center - shift;
      v[4 * i] = float(c.x); v[4 * i + 1] = float(c.y); v[4 * i + 2] = float(c.z);
      v[4 * i + 3] = float(g.spheres[i].radius);
    }
    rtcCommitGeometry(geom);
    rtcAttachGeometry(scene, geom);
    rtcReleaseGeometry(geom);
    rtcCommitScene(scene);
  }
  ~RawEmbree() { rtcReleaseScene(scene); }
};

struct RayBuf {
  std::vector<float> o, d;  // 3 floats a ray, local frame (raw) ...
  std::vector<Vec3d> od, dd;  // ... and world frame, double (Ocular)
  size_t size() const { return od.size(); }
};

struct Timing {
  double wall = 0, cpu = 0;  // seconds; cpu: all threads of this process
};

template <typename F>
Timing timed_parallel(size_t n, size_t grain, F&& f) {
  auto t0 = Clock::now();
  const double c0 = process_cpu_s();
  tbb::parallel_for(tbb::blocked_range<size_t>(0, n, grain), [&](const tbb::blocked_range<size_t>& r) { f(r); });
  return Timing{seconds_since(t0), process_cpu_s() - c0};
}

// The renderer's progressive loop (reference_renderer.cpp, the spp passes without
// adaptive stopping) replicated with parts switched off, to time them by difference:
//   trace_primary: the jittered primary ray of each sample (else: the pixel-center hit,
//                  precomputed, stands in for the sample's hit);
//   trace_ao:      the AO visibility ray (else: its direction is still sampled);
//   sample:        the jitter and AO-direction samples (else: the pixel center and the
//                  normal, no sampling at all).
// Every variant shades and accumulates each sample like the renderer.
double replica(const EmbreeScene& scene, const Camera& cam, const Scene& settings, int spp, bool trace_primary,
               bool trace_ao, bool sample, const std::vector<SurfaceHit>& center, const std::vector<uint8_t>& center_ok,
               uint64_t* primary_rays, uint64_t* ao_rays, double* cpu_s) {
  const int W = cam.width(), H = cam.height();
  std::vector<ShadingLight> lights;
  for (const DirectionalLight& L : settings.lights) {
    Vec3d d = L.space == LightSpace::Camera ? cam.camera_to_world(L.direction) : L.direction;
    lights.push_back({normalize(d), Rgb(float(L.color.r * L.intensity), float(L.color.g * L.intensity),
                                        float(L.color.b * L.intensity))});
  }
  struct Acc { double r = 0, g = 0, b = 0, a = 0, ao = 0, ao2 = 0; uint32_t n = 0; };
  std::vector<Acc> acc(size_t(W) * H);
  tbb::combinable<uint64_t> prim([] { return uint64_t(0); }), aor([] { return uint64_t(0); });
  const Rgb bg = settings.image.background;
  auto t0 = Clock::now();
  const double c0 = process_cpu_s();
  int taken = 0, pass = 1;
  while (taken < spp) {
    const int s0 = taken, s1 = std::min(spp, taken + pass);
    tbb::parallel_for(tbb::blocked_range2d<int>(0, H, 8, 0, W, 8), [&](const tbb::blocked_range2d<int>& r) {
      uint64_t np = 0, na = 0;
      for (int j = r.rows().begin(); j < r.rows().end(); ++j)
        for (int i = r.cols().begin(); i < r.cols().end(); ++i) {
          const size_t p = size_t(j) * W + i;
          Acc& a = acc[p];
          for (int s = s0; s < s1; ++s) {
            Ray ray;
            if (sample) {
              Sample2 jit = sample_2d(0, p, uint32_t(s), 0);
              ray = cam.generate_ray(i + jit.u, j + jit.v);
            } else {
              ray = Ray{cam.eye(), cam.forward()};
            }
            SurfaceHit h;
            bool ok;
            if (trace_primary) { ok = scene.intersect(ray, 0.0, HUGE_VAL, &h); ++np; }
            else { ok = center_ok[p]; h = center[p]; }
            double vis = 1.0;
            if (ok) {
              if (trace_ao) {
                if (sample) vis = ao_visibility_sample(scene, h.position, h.normal, kInf, 0, p, uint32_t(s), 1);
                else vis = scene.occluded(h.position + h.normal * scene.ray_epsilon(h.position), h.normal, 0, kInf) ? 0 : 1;
                ++na;
              } else if (sample) {
                Sample2 u = sample_2d(0, p, uint32_t(s), 1);
                Vec3d w = to_world(sample_cosine_hemisphere(u.u, u.v), h.normal);
                Vec3d o = h.position + h.normal * scene.ray_epsilon(h.position);
                vis = 1.0 + 1e-300 * (w.x + o.y);  // keep the sampling alive; == 1
              }
              Rgb c = shade_local(h.albedo, h.normal, -ray.dir, lights, settings.material, vis);
              a.r += c.r; a.g += c.g; a.b += c.b; a.a += 1;
            } else {
              a.r += bg.r; a.g += bg.g; a.b += bg.b;
            }
            a.ao += vis; a.ao2 += vis * vis; a.n += 1;
          }
        }
      prim.local() += np;
      aor.local() += na;
    });
    taken = s1;
    pass = std::min(16, std::max(1, taken));
  }
  const double t = seconds_since(t0);
  *cpu_s = process_cpu_s() - c0;
  double chk = 0;
  for (const Acc& a : acc) chk += a.r + a.ao;
  if (chk == -1.0) std::fprintf(stderr, " ");  // keep the accumulation alive
  *primary_rays = prim.combine(std::plus<uint64_t>());
  *ao_rays = aor.combine(std::plus<uint64_t>());
  return t;
}

json breakdown(const Options& opt, const std::string& name, const EmbreeDevice& device, const SceneGeometry& g,
               const Camera& cam, const EmbreeScene& scene, const Scene& settings, double render_s_16,
               uint64_t rays_16) {
  const int W = cam.width(), H = cam.height(), K = opt.breakdown_rays;
  RawEmbree raw(device, g);
  // Primary rays: K jittered rays a pixel, row-major (8 consecutive rays = 8 samples of
  // one pixel, as the renderer takes them: coherent).
  RayBuf prim, ao;
  prim.od.reserve(size_t(W) * H * K);
  for (int j = 0; j < H; ++j)
    for (int i = 0; i < W; ++i)
      for (int s = 0; s < K; ++s) {
        const size_t p = size_t(j) * W + i;
        Sample2 jit = sample_2d(0, p, uint32_t(s), 0);
        Ray r = cam.generate_ray(i + jit.u, j + jit.v);
        prim.od.push_back(r.origin);
        prim.dd.push_back(r.dir);
      }
  // AO rays: K cosine-weighted rays a covered pixel from its center hit.
  std::vector<SurfaceHit> hits(size_t(W) * H);
  std::vector<uint8_t> hit_ok(size_t(W) * H, 0);
  auto tc = Clock::now();
  tbb::parallel_for(tbb::blocked_range<int>(0, H), [&](const tbb::blocked_range<int>& r) {
    for (int j = r.begin(); j < r.end(); ++j)
      for (int i = 0; i < W; ++i) {
        const size_t p = size_t(j) * W + i;
        hit_ok[p] = scene.intersect(cam.generate_ray(i + 0.5, j + 0.5), 0.0, HUGE_VAL, &hits[p]);
      }
  });
  const double t_center = seconds_since(tc);
  for (size_t p = 0; p < hits.size(); ++p) {
    if (!hit_ok[p]) continue;
    for (int s = 0; s < K; ++s) {
      Sample2 u = sample_2d(0, p, uint32_t(s), 1);
      Vec3d w = to_world(sample_cosine_hemisphere(u.u, u.v), hits[p].normal);
      ao.od.push_back(hits[p].position + hits[p].normal * scene.ray_epsilon(hits[p].position));
      ao.dd.push_back(w);
    }
  }
  for (RayBuf* b : {&prim, &ao}) {
    b->o.resize(3 * b->size());
    b->d.resize(3 * b->size());
    for (size_t k = 0; k < b->size(); ++k) {
      Vec3d l = b->od[k] - raw.shift;
      b->o[3 * k] = float(l.x); b->o[3 * k + 1] = float(l.y); b->o[3 * k + 2] = float(l.z);
      b->d[3 * k] = float(b->dd[k].x); b->d[3 * k + 1] = float(b->dd[k].y); b->d[3 * k + 2] = float(b->dd[k].z);
    }
  }
  tbb::combinable<uint64_t> cnt([] { return uint64_t(0); });
  auto reset = [&] { cnt.clear(); };
  auto total = [&] { return cnt.combine(std::plus<uint64_t>()); };

  // 1. Ocular's EmbreeScene::intersect / occluded (float traversal + double re-intersection).
  Timing t_oc_int = timed_parallel(prim.size(), 1024, [&](const tbb::blocked_range<size_t>& r) {
    uint64_t h = 0;
    for (size_t k = r.begin(); k < r.end(); ++k) {
      SurfaceHit sh;
      h += scene.intersect(Ray{prim.od[k], prim.dd[k]}, 0.0, HUGE_VAL, &sh);
    }
    cnt.local() += h;
  });
  const uint64_t prim_hits = total();
  reset();
  Timing t_oc_occ = timed_parallel(ao.size(), 1024, [&](const tbb::blocked_range<size_t>& r) {
    uint64_t h = 0;
    for (size_t k = r.begin(); k < r.end(); ++k) h += scene.occluded(ao.od[k], ao.dd[k], 0.0, kInf);
    cnt.local() += h;
  });
  const uint64_t ao_blocked = total();
  reset();

  // 2. Raw rtcIntersect1 / rtcOccluded1.
  auto set1 = [](RTCRay& ray, const float* o, const float* d) {
    ray.org_x = o[0]; ray.org_y = o[1]; ray.org_z = o[2];
    ray.dir_x = d[0]; ray.dir_y = d[1]; ray.dir_z = d[2];
    ray.tnear = 0; ray.tfar = std::numeric_limits<float>::infinity();
    ray.time = 0; ray.mask = 0xFFFFFFFFu; ray.id = 0; ray.flags = 0;
  };
  Timing t_raw_int1 = timed_parallel(prim.size(), 1024, [&](const tbb::blocked_range<size_t>& r) {
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    for (size_t k = r.begin(); k < r.end(); ++k) {
      RTCRayHit rh;
      set1(rh.ray, &prim.o[3 * k], &prim.d[3 * k]);
      rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
      rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
      rtcIntersect1(raw.scene, &ctx, &rh);
    }
  });
  Timing t_raw_occ1 = timed_parallel(ao.size(), 1024, [&](const tbb::blocked_range<size_t>& r) {
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    for (size_t k = r.begin(); k < r.end(); ++k) {
      RTCRay ray;
      set1(ray, &ao.o[3 * k], &ao.d[3 * k]);
      rtcOccluded1(raw.scene, &ctx, &ray);
    }
  });

  // 2b. The same without RTC_SCENE_FLAG_ROBUST (Ocular sets it).
  RawEmbree raw_nr(device, g, false);
  Timing t_raw_int1_nr = timed_parallel(prim.size(), 1024, [&](const tbb::blocked_range<size_t>& r) {
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    for (size_t k = r.begin(); k < r.end(); ++k) {
      RTCRayHit rh;
      set1(rh.ray, &prim.o[3 * k], &prim.d[3 * k]);
      rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
      rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
      rtcIntersect1(raw_nr.scene, &ctx, &rh);
    }
  });
  Timing t_raw_occ1_nr = timed_parallel(ao.size(), 1024, [&](const tbb::blocked_range<size_t>& r) {
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    for (size_t k = r.begin(); k < r.end(); ++k) {
      RTCRay ray;
      set1(ray, &ao.o[3 * k], &ao.d[3 * k]);
      rtcOccluded1(raw_nr.scene, &ctx, &ray);
    }
  });

  // 2c. The same with flush-to-zero / denormals-are-zero set in the worker threads
  // (Embree warns when they are off, as they are in Ocular's threads).
  auto with_ftz = [](auto&& body) {
    const unsigned saved = _mm_getcsr();
    _mm_setcsr(saved | 0x8040u);  // FTZ (bit 15) | DAZ (bit 6)
    body();
    _mm_setcsr(saved);
  };
  Timing t_raw_int1_ftz = timed_parallel(prim.size(), 1024, [&](const tbb::blocked_range<size_t>& r) {
    with_ftz([&] {
      RTCIntersectContext ctx;
      rtcInitIntersectContext(&ctx);
      for (size_t k = r.begin(); k < r.end(); ++k) {
        RTCRayHit rh;
        set1(rh.ray, &prim.o[3 * k], &prim.d[3 * k]);
        rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
        rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
        rtcIntersect1(raw.scene, &ctx, &rh);
      }
    });
  });
  Timing t_raw_occ1_ftz = timed_parallel(ao.size(), 1024, [&](const tbb::blocked_range<size_t>& r) {
    with_ftz([&] {
      RTCIntersectContext ctx;
      rtcInitIntersectContext(&ctx);
      for (size_t k = r.begin(); k < r.end(); ++k) {
        RTCRay ray;
        set1(ray, &ao.o[3 * k], &ao.d[3 * k]);
        rtcOccluded1(raw.scene, &ctx, &ray);
      }
    });
  });

  // 3. Raw 8-wide packets of consecutive rays (rtcIntersect8 / rtcOccluded8).
  auto fill8 = [](RTCRay8& rr, const RayBuf& b, size_t k0, size_t n, int* valid) {
    for (size_t l = 0; l < 8; ++l) {
      valid[l] = l < n ? -1 : 0;
      size_t k = k0 + std::min(l, n - 1);
      rr.org_x[l] = b.o[3 * k]; rr.org_y[l] = b.o[3 * k + 1]; rr.org_z[l] = b.o[3 * k + 2];
      rr.dir_x[l] = b.d[3 * k]; rr.dir_y[l] = b.d[3 * k + 1]; rr.dir_z[l] = b.d[3 * k + 2];
      rr.tnear[l] = 0; rr.tfar[l] = std::numeric_limits<float>::infinity();
      rr.time[l] = 0; rr.mask[l] = 0xFFFFFFFFu; rr.id[l] = 0; rr.flags[l] = 0;
    }
  };
  const size_t np8 = (prim.size() + 7) / 8, na8 = (ao.size() + 7) / 8;
  Timing t_raw_int8 = timed_parallel(np8, 128, [&](const tbb::blocked_range<size_t>& r) {
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    alignas(32) RTCRayHit8 rh;
    alignas(32) int valid[8];
    for (size_t q = r.begin(); q < r.end(); ++q) {
      const size_t k0 = 8 * q;
      fill8(rh.ray, prim, k0, std::min<size_t>(8, prim.size() - k0), valid);
      for (int l = 0; l < 8; ++l) { rh.hit.geomID[l] = RTC_INVALID_GEOMETRY_ID; rh.hit.instID[0][l] = RTC_INVALID_GEOMETRY_ID; }
      rtcIntersect8(valid, raw.scene, &ctx, &rh);
    }
  });
  Timing t_raw_occ8 = timed_parallel(na8, 128, [&](const tbb::blocked_range<size_t>& r) {
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    alignas(32) RTCRay8 ray;
    alignas(32) int valid[8];
    for (size_t q = r.begin(); q < r.end(); ++q) {
      const size_t k0 = 8 * q;
      fill8(ray, ao, k0, std::min<size_t>(8, ao.size() - k0), valid);
      rtcOccluded8(valid, raw.scene, &ctx, &ray);
    }
  });
  // 3b. 16-wide packets (AVX-512 on this CPU).
  auto fill16 = [](RTCRay16& rr, const RayBuf& b, size_t k0, size_t n, int* valid) {
    for (size_t l = 0; l < 16; ++l) {
      valid[l] = l < n ? -1 : 0;
      size_t k = k0 + std::min(l, n - 1);
      rr.org_x[l] = b.o[3 * k]; rr.org_y[l] = b.o[3 * k + 1]; rr.org_z[l] = b.o[3 * k + 2];
      rr.dir_x[l] = b.d[3 * k]; rr.dir_y[l] = b.d[3 * k + 1]; rr.dir_z[l] = b.d[3 * k + 2];
      rr.tnear[l] = 0; rr.tfar[l] = std::numeric_limits<float>::infinity();
      rr.time[l] = 0; rr.mask[l] = 0xFFFFFFFFu; rr.id[l] = 0; rr.flags[l] = 0;
    }
  };
  const size_t np16 = (prim.size() + 15) / 16, na16 = (ao.size() + 15) / 16;
  Timing t_raw_int16 = timed_parallel(np16, 64, [&](const tbb::blocked_range<size_t>& r) {
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    alignas(64) RTCRayHit16 rh;
    alignas(64) int valid[16];
    for (size_t q = r.begin(); q < r.end(); ++q) {
      const size_t k0 = 16 * q;
      fill16(rh.ray, prim, k0, std::min<size_t>(16, prim.size() - k0), valid);
      for (int l = 0; l < 16; ++l) { rh.hit.geomID[l] = RTC_INVALID_GEOMETRY_ID; rh.hit.instID[0][l] = RTC_INVALID_GEOMETRY_ID; }
      rtcIntersect16(valid, raw.scene, &ctx, &rh);
    }
  });
  Timing t_raw_occ16 = timed_parallel(na16, 64, [&](const tbb::blocked_range<size_t>& r) {
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    alignas(64) RTCRay16 ray;
    alignas(64) int valid[16];
    for (size_t q = r.begin(); q < r.end(); ++q) {
      const size_t k0 = 16 * q;
      fill16(ray, ao, k0, std::min<size_t>(16, ao.size() - k0), valid);
      rtcOccluded16(valid, raw.scene, &ctx, &ray);
    }
  });
  // Throughput per second of wall time (what a user waits) and per CPU-second of this
  // process (robust to other processes' load on a shared machine).
  auto mrays = [](size_t n, double s) { return r6(s > 0 ? double(n) / s / 1e6 : kNaN); };
  auto put = [&](json& o, const std::string& key, size_t n, const Timing& t) {
    o[key + "_Mrays_s"] = mrays(n, t.wall);
    o[key + "_Mrays_per_cpu_s"] = mrays(n, t.cpu);
  };
  json j;
  j["bench"] = "ref_breakdown";
  j["structure"] = name;
  j["width"] = W;
  j["height"] = H;
  j["threads"] = opt.threads;
  j["rays_per_pixel"] = K;
  j["primary_rays"] = prim.size();
  j["primary_hit_fraction"] = r6(double(prim_hits) / std::max<size_t>(1, prim.size()));
  j["ao_rays"] = ao.size();
  j["ao_blocked_fraction"] = r6(double(ao_blocked) / std::max<size_t>(1, ao.size()));
  put(j, "ocular_intersect", prim.size(), t_oc_int);
  put(j, "ocular_occluded", ao.size(), t_oc_occ);
  put(j, "raw_intersect1", prim.size(), t_raw_int1);
  put(j, "raw_occluded1", ao.size(), t_raw_occ1);
  put(j, "raw_intersect8", prim.size(), t_raw_int8);
  put(j, "raw_occluded8", ao.size(), t_raw_occ8);
  put(j, "raw_nonrobust_occluded1", ao.size(), t_raw_occ1_nr);
  put(j, "raw_nonrobust_intersect1", prim.size(), t_raw_int1_nr);
  put(j, "raw_ftz_intersect1", prim.size(), t_raw_int1_ftz);
  put(j, "raw_ftz_occluded1", ao.size(), t_raw_occ1_ftz);
  put(j, "raw_intersect16", prim.size(), t_raw_int16);
  put(j, "raw_occluded16", ao.size(), t_raw_occ16);

  // Single-thread CPU cost of the per-sample arithmetic, ns a call.
  {
    const int n = 2000000;
    double sink = 0;
    double c0 = thread_cpu_s();
    for (int k = 0; k < n; ++k) { Sample2 u = sample_2d(0, uint64_t(k) * 7919u, uint32_t(k & 255), 0); sink += u.u + u.v; }
    double c1 = thread_cpu_s();
    for (int k = 0; k < n; ++k) { Ray r = cam.generate_ray(double(k % W) + 0.5, double((k / W) % H) + 0.5); sink += r.dir.x; }
    double c2 = thread_cpu_s();
    for (int k = 0; k < n; ++k) {
      Vec3d w = to_world(sample_cosine_hemisphere((k & 1023) / 1024.0, (k >> 10 & 1023) / 1024.0), Vec3d{0.6, 0.0, 0.8});
      sink += w.z;
    }
    double c3 = thread_cpu_s();
    json m;
    m["sample_2d_ns"] = r6((c1 - c0) / n * 1e9);
    m["generate_ray_ns"] = r6((c2 - c1) / n * 1e9);
    m["cosine_hemisphere_to_world_ns"] = r6((c3 - c2) / n * 1e9);
    m["sink"] = sink != sink ? 0 : 1;
    j["micro_single_thread"] = m;
  }

  // Where a render's time goes: the renderer's per-sample loop replicated with parts
  // switched off (see replica()).
  const int S = opt.breakdown_spp;
  struct V { const char* key; bool prim, ao, sample; };
  const V variants[] = {{"full", true, true, true},
                        {"no_ao_trace", true, false, true},
                        {"ao_from_center_hit", false, true, true},
                        {"no_trace", false, false, true},
                        {"no_trace_no_sampling", false, false, false}};
  json rep;
  rep["spp"] = S;
  double tw[5] = {0, 0, 0, 0, 0}, tv[5] = {0, 0, 0, 0, 0};
  for (int k = 0; k < 5; ++k) {
    uint64_t pr = 0, ar = 0;
    tw[k] = replica(scene, cam, settings, S, variants[k].prim, variants[k].ao, variants[k].sample, hits, hit_ok, &pr,
                    &ar, &tv[k]);
    rep[std::string(variants[k].key) + "_s"] = r6(tw[k]);
    rep[std::string(variants[k].key) + "_cpu_s"] = r6(tv[k]);
    if (k == 0) { rep["full_primary_rays"] = pr; rep["full_ao_rays"] = ar; }
  }
  // Shares of the full variant's CPU time, by difference.
  rep["share_primary_trace"] = r6((tv[0] - tv[2]) / tv[0]);
  rep["share_ao_trace"] = r6((tv[0] - tv[1]) / tv[0]);
  rep["share_sampling_raygen"] = r6((tv[3] - tv[4]) / tv[0]);
  rep["share_shading_loop"] = r6(tv[4] / tv[0]);
  rep["center_pass_s"] = r6(t_center);
  j["replica"] = rep;
  if (render_s_16 > 0 && S == 16) {
    j["measured_16spp_render_s"] = r6(render_s_16);
    j["measured_16spp_rays"] = rays_16;
  }
  j["loadavg_1m"] = loadavg_1m();
  return j;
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
  std::fprintf(stderr, "ocular_render_bench: %dx%d, %d threads, spp", opt.width, opt.height, opt.threads);
  for (int s : opt.spp) std::fprintf(stderr, " %d", s);
  std::fprintf(stderr, ", converged reference: every %d-th pixel, %d samples; tachyon: %s\n", opt.ref_stride,
               opt.ref_samples, tachyon_exe.empty() ? "off" : tachyon_exe.c_str());

  {
    json m;
    m["bench"] = "meta";
    char date[32];
    std::time_t now = std::time(nullptr);
    std::strftime(date, sizeof date, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
    m["date_utc"] = date;
    std::string cpu;
    std::ifstream ci("/proc/cpuinfo");
    for (std::string line; std::getline(ci, line);)
      if (line.rfind("model name", 0) == 0) { cpu = line.substr(line.find(':') + 2); break; }
    m["cpu"] = cpu;
    m["hardware_threads"] = std::thread::hardware_concurrency();
    m["threads"] = opt.threads;
    m["width"] = opt.width;
    m["height"] = opt.height;
    m["spp"] = opt.spp;
    m["structures"] = opt.structures;
    m["ref_stride"] = opt.ref_stride;
    m["ref_samples"] = opt.ref_samples;
    m["tachyon"] = tachyon_exe.empty() ? json(nullptr) : json(tachyon_exe);
    m["embree"] = std::to_string(RTC_VERSION_MAJOR) + "." + std::to_string(RTC_VERSION_MINOR) + "." +
                  std::to_string(RTC_VERSION_PATCH);
    m["loadavg_1m"] = loadavg_1m();
    emit(m);
  }
  int failures = 0;
  try {
    EmbreeDevice device;
    if (!tachyon_exe.empty() && opt.calibrate) calibrate_tachyon(opt, tachyon_exe, device, opt.quick);

    struct Deferred { std::string name; std::string path; double render16 = 0; uint64_t rays16 = 0; };
    std::vector<Deferred> deferred;

    for (const std::string& sp : opt.structures) {
      const std::string path = resolve_path(sp);
      const std::string name = basename_no_ext(sp);
      auto tl = Clock::now();
      Scene scene = scene_for_structure(path, ReprType::Spacefill);
      scene.image.width = opt.width;
      scene.image.height = opt.height;
      scene.ao.method = AoMethod::Ray;
      scene.ao.max_distance_A = kInf;  // Tachyon has no AO range: unbounded on both sides
      load_scene_structures(scene);
      GeometryStats gstats;
      SceneGeometry geometry = build_geometry(scene, &gstats);
      Camera camera = make_camera(scene, geometry);
      const double load_s = seconds_since(tl);
      const size_t atoms = scene.structures[0].data->atom_count();

      auto tb = Clock::now();
      EmbreeScene escene(device, geometry);
      const double bvh_s = seconds_since(tb);
      std::fprintf(stderr, "%s: %zu atoms, %zu spheres, load+geometry %.3f s, BVH %.3f s\n", name.c_str(), atoms,
                   geometry.spheres.size(), load_s, bvh_s);

      CenterPass cp = center_pass(escene, camera, opt.ref_stride, opt.ref_samples, kRefSeed);
      {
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
        j["structure"] = name;
        j["width"] = opt.width;
        j["height"] = opt.height;
        j["grid_stride"] = opt.ref_stride;
        j["samples"] = opt.ref_samples;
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
        j["threads"] = opt.threads;
        emit(j);
      }

      Deferred d{name, path};
      for (int spp : opt.spp) {
        ReferenceOptions ro;
        ro.spp = spp;
        ro.seed = scene.render.seed;
        ReferenceStats st;
        const double load0 = loadavg_1m();
        auto tr = Clock::now();
        const double cpu0 = process_cpu_s();
        Frame frame = render_reference(escene, camera, scene, ro, &st);
        const double render_s = seconds_since(tr);
        const double render_cpu_s = process_cpu_s() - cpu0;
        if (spp == 16) { d.render16 = render_s; d.rays16 = st.primary_rays + st.ao_rays; }
        ErrStats e = ao_error(frame.ao, cp, cp.interior);
        ErrStats es = ao_error(frame.ao, cp, cp.smooth);
        // Coverage of Ocular's own planes against the center pass (a sanity check: the
        // atom_id plane comes from the same center rays).
        size_t alpha_cov = 0, id_cov = 0;
        for (size_t p = 0; p < frame.pixel_count(); ++p) {
          alpha_cov += frame.rgba[4 * p + 3] > 0;
          id_cov += frame.atom_id.empty() ? 0 : frame.atom_id[p] >= 0;
        }
        json j;
        j["bench"] = "ref_render";
        j["structure"] = name;
        j["atoms"] = atoms;
        j["spheres"] = geometry.spheres.size();
        j["width"] = opt.width;
        j["height"] = opt.height;
        j["spp"] = spp;
        j["seconds"] = r6(render_s);
        j["rays_per_second"] = r6(double(st.primary_rays + st.ao_rays) / render_s);
        j["cpu_s"] = r6(render_cpu_s);
        j["rays_per_cpu_s"] = r6(double(st.primary_rays + st.ao_rays) / std::max(1e-9, render_cpu_s));
        j["primary_rays"] = st.primary_rays;
        j["ao_rays"] = st.ao_rays;
        j["bvh_build_s"] = r6(bvh_s);
        j["bvh_build_s_internal"] = r6(escene.build_seconds());
        j["ao_stderr_mean"] = r6(st.ao_stderr_mean);
        j["ao_stderr_max"] = r6(st.ao_stderr_max);
        j["ao_rmse_vs_converged"] = r6(e.rmse);
        j["ao_bias_vs_converged"] = r6(e.bias);
        j["ao_maxerr_vs_converged"] = r6(e.max_abs);
        j["ao_rmse_vs_converged_smooth"] = r6(es.rmse);
        j["eval_px"] = e.n;
        j["eval_px_smooth"] = es.n;
        j["coverage_px_alpha"] = alpha_cov;
        j["coverage_px_atom_id"] = id_cov;
        j["peak_rss_MB"] = r6(peak_rss_MB());
        j["threads"] = opt.threads;
        j["load_geometry_s"] = r6(load_s);
        j["loadavg_1m"] = load0;
        emit(j);
        std::fprintf(stderr, "  ocular %s spp %d: %.3f s, %.2f Mrays/s, AO RMSE %.5f (%zu px)\n", name.c_str(), spp,
                     render_s, double(st.primary_rays + st.ao_rays) / render_s / 1e6, e.rmse, e.n);

        if (tachyon_exe.empty()) continue;
        const double tload0 = loadavg_1m();
        TachyonResult t = tachyon_render(opt, tachyon_exe, name + "_spp" + std::to_string(spp), geometry, camera, spp,
                                         cp.covered);
        if (!t.ok) {
          std::fprintf(stderr, "  tachyon %s spp %d failed: %s\n", name.c_str(), spp, t.error.c_str());
          json jt;
          jt["bench"] = "tachyon_render";
          jt["structure"] = name;
          jt["spp"] = spp;
          jt["error"] = t.error;
          emit(jt);
          ++failures;
          continue;
        }
        ErrStats te = ao_error(t.ao.ao, cp, cp.interior, &t.ao.covered);
        ErrStats tes = ao_error(t.ao.ao, cp, cp.smooth, &t.ao.covered);
        ErrStats oe = ao_error(frame.ao, cp, cp.interior, &t.ao.covered);  // same pixels as te
        ErrStats oes = ao_error(frame.ao, cp, cp.smooth, &t.ao.covered);
        uint64_t tach_cov = 0;
        for (uint8_t c : t.ao.covered) tach_cov += c;
        json jt;
        jt["bench"] = "tachyon_render";
        jt["structure"] = name;
        jt["atoms"] = atoms;
        jt["width"] = opt.width;
        jt["height"] = opt.height;
        jt["spp"] = spp;
        jt["seconds"] = r6(t.run.wall_s);
        jt["tachyon_reported_render_s"] = r6(t.run.render_s);
        jt["cpu_s"] = r6(t.run.cpu_s);
        jt["tachyon_reported_parse_s"] = r6(t.run.parse_s);
        jt["tachyon_reported_preprocess_s"] = r6(t.run.preprocess_s);
        jt["tachyon_reported_io_s"] = r6(t.run.io_s);
        jt["scene_write_s"] = r6(t.scene_write_s);
        // Tachyon's rays: one primary ray a pixel of its (W+1)x(H+1) image, N AO rays a hit.
        const double trays = double(opt.width + 1) * (opt.height + 1) + double(tach_cov) * spp;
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
        jt["threads"] = opt.threads;
        jt["loadavg_1m"] = tload0;
        emit(jt);
        const double ratio = t.run.wall_s / render_s;
        json jc;
        jc["bench"] = "ref_vs_tachyon";
        jc["structure"] = name;
        jc["spp"] = spp;
        jc["speed_ratio"] = r6(ratio);
        jc["speed_ratio_render_only"] = r6(t.run.render_s > 0 ? t.run.render_s / render_s : kNaN);
        jc["speed_ratio_incl_bvh"] = r6(t.run.wall_s / (render_s + bvh_s));
        jc["cpu_ratio"] = r6(t.run.cpu_s / render_cpu_s);
        jc["ocular_ao_rmse"] = r6(oe.rmse);
        jc["tachyon_ao_rmse"] = r6(te.rmse);
        jc["ocular_ao_rmse_smooth"] = r6(oes.rmse);
        jc["tachyon_ao_rmse_smooth"] = r6(tes.rmse);
        jc["rmse_ratio"] = r6(te.rmse / oe.rmse);
        jc["ocular_ao_bias"] = r6(oe.bias);
        jc["tachyon_ao_bias"] = r6(te.bias);
        jc["eval_px"] = oe.n;
        jc["target_met"] = ratio >= 3.0 && oe.rmse <= te.rmse;
        emit(jc);
        std::fprintf(stderr, "  tachyon %s spp %d: %.3f s wall (%.3f s render), AO RMSE %.5f, IoU %.5f -> ratio %.2f\n",
                     name.c_str(), spp, t.run.wall_s, t.run.render_s, te.rmse, t.iou, ratio);
      }
      deferred.push_back(d);
    }

    // Breakdowns last, so that their ray buffers do not inflate the renders' peak RSS.
    if (opt.breakdown) {
      for (const Deferred& d : deferred) {
        Scene scene = scene_for_structure(d.path, ReprType::Spacefill);
        scene.image.width = opt.width;
        scene.image.height = opt.height;
        load_scene_structures(scene);
        SceneGeometry geometry = build_geometry(scene);
        Camera camera = make_camera(scene, geometry);
        EmbreeScene escene(device, geometry);
        emit(breakdown(opt, d.name, device, geometry, camera, escene, scene, d.render16, d.rays16));
      }
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "ocular_render_bench: %s\n", e.what());
    return 1;
  }
  if (made_work_dir && !opt.keep_files) rmdir(opt.work_dir.c_str());
  return failures ? 1 : 0;
}
