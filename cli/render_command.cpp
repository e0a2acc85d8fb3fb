// `ocular render [SCENE.json | STRUCTURE] [-o OUT.exr] [--backend ref|rt] [--spp N]
//  [--target-error E] [--time-budget S] [--size WxH] [--seed S] [--threads T]
//  [--repr R] [--ao ray|object|screen|darkening|none] [--ao-distance A] [--stats] [--quiet]`
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>

#include "cli/cli_util.h"
#include "cli/commands.h"
#include "cli/progress_bar.h"
#include "common/base/text.h"
#include "common/render/frame_memory.h"
#include "common/scene/default_scene.h"
#include "common/base/error.h"
#include "common/render/image_io.h"
#include "common/scene/representation.h"
#include "common/render/framing.h"
#include "common/scene/scene_json.h"
#include "cpu_ref/ref_backend.h"
#if OCULAR_WITH_RT
#include "gpu/rt_backend.h"
#endif

namespace ocular::cli {

namespace {

struct RenderArgs {
  std::string input;
  std::string output = "ocular.exr";
  std::string backend = "ref";
  std::optional<int> spp;
  std::optional<int> ao_rays;
  std::optional<double> target_error;
  std::optional<double> time_budget_s;
  std::string size;
  std::optional<std::string> seed;
  int threads = 0;
  std::string repr;
  std::string ao;
  std::string ao_distance;
  bool stats = false;
  bool quiet = false;
};

std::string replace_extension(const std::string& path, const std::string& ext) {
  size_t slash = path.find_last_of('/');
  size_t dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return path + ext;
  return path.substr(0, dot) + ext;
}

void parse_size(const std::string& text, int* w, int* h) {
  const std::string shown = "--size '" + shorten(text, 40) + "'";
  const size_t x = text.find_first_of("xX");
  if (x == std::string::npos) throw InputError(shown + ": expected WIDTHxHEIGHT, e.g. 1024x768");
  const std::string what = shown + ": width and height must be whole numbers between 1 and 16384";
  *w = int(parse_count(text.substr(0, x), what, 1, 16384));
  *h = int(parse_count(text.substr(x + 1), what, 1, 16384));
}

Scene make_scene(const RenderArgs& args) {
  Scene scene;
  if (args.input.empty()) {
    scene = default_scene();
    if (!args.repr.empty()) {
      ReprType t;
      if (!parse_repr_type(args.repr, &t))
        throw InputError("--repr '" + args.repr +
                         "': unknown representation (spacefill, sas, sticks, ball-and-stick, gaussian, ses)");
      scene.representations[0].type = t;
    }
  } else if (ends_with(args.input, ".json")) {
    if (!args.repr.empty())
      throw InputError("--repr applies to a structure file, not to a scene: set it in " + args.input);
    scene = load_scene_file(args.input);
  } else {
    ReprType t = ReprType::Spacefill;
    if (!args.repr.empty() && !parse_repr_type(args.repr, &t))
      throw InputError("--repr '" + args.repr + "': unknown representation (spacefill, sas, sticks, "
                                                "ball-and-stick, gaussian, ses)");
    scene = scene_for_structure(args.input, t);
  }
  if (args.spp) {
    if (*args.spp < 1) throw InputError("--spp must be at least 1");
    scene.render.spp = *args.spp;
  }
  if (args.target_error) {
    if (!(*args.target_error >= 0) || !std::isfinite(*args.target_error))
      throw InputError("--target-error must be a finite number >= 0");
    scene.render.target_error = *args.target_error;
    // An explicit target error with no explicit --spp lets the render run until it is met.
    if (!args.spp && *args.target_error > 0) scene.render.spp = 1 << 16;
  }
  if (args.time_budget_s) {
    if (!(*args.time_budget_s >= 0) || !std::isfinite(*args.time_budget_s))
      throw InputError("--time-budget must be a finite number of seconds >= 0");
    scene.render.time_budget_s = *args.time_budget_s;
    if (!args.spp && *args.time_budget_s > 0) scene.render.spp = 1 << 16;
  }
  if (args.ao_rays) {
    if (*args.ao_rays < 1 || *args.ao_rays > 4096) throw InputError("--ao-rays must be between 1 and 4096");
    scene.render.ao_rays_per_sample = *args.ao_rays;
  }
  if (args.seed)
    scene.render.seed = parse_count(*args.seed, "--seed '" + shorten(*args.seed, 40) + "': expected a whole number in 0.." +
                                                   std::to_string(kMaxSeed) + " (as in a scene's render.seed)",
                                    0, kMaxSeed);
  if (!args.size.empty()) parse_size(args.size, &scene.image.width, &scene.image.height);
  if (!args.ao.empty() && !parse_ao_method(args.ao, &scene.ao.method))
    throw InputError("--ao '" + args.ao + "': expected ray, object, screen, darkening or none");
  if (!args.ao_distance.empty()) {
    if (args.ao_distance == "inf") {
      scene.ao.max_distance_A = HUGE_VAL;
    } else {
      char* end = nullptr;
      double d = std::strtod(args.ao_distance.c_str(), &end);
      if (end == args.ao_distance.c_str() || *end != '\0' || !(d > 0))
        throw InputError("--ao-distance '" + args.ao_distance + "': expected a positive distance in A or 'inf'");
      scene.ao.max_distance_A = d;
    }
  }
  return scene;
}

void print_ref_stats(const ref::Stats& rs) {
  std::fprintf(stderr,
               "ocular: stats: backend ref; bvh_build %.4f s; render %.4f s (%d passes, %llu samples, %llu primary "
               "rays, %llu AO rays, %.2f Mrays/s)\n",
               rs.bvh_build_s, rs.render_seconds, rs.passes, (unsigned long long)rs.samples,
               (unsigned long long)rs.primary_rays, (unsigned long long)rs.ao_rays,
               rs.render_seconds > 0 ? (rs.primary_rays + rs.ao_rays) / rs.render_seconds * 1e-6 : 0.0);
}

#if OCULAR_WITH_RT
void print_rt_stats(const rt::Stats& st) {
  std::fprintf(stderr,
               "ocular: stats: backend rt; upload %.4f s; ao_volume %.4f s; geometry %.4f s; ao_pass %.4f s; "
               "shade %.4f s; readback %.4f s; total %.4f s; GL %s%s%s\n",
               st.upload_s, st.ao_volume_s, st.geometry_s, st.ao_pass_s, st.shade_s, st.readback_s, st.total_s,
               st.gl_renderer.c_str(), st.cl_device.empty() ? "" : "; CL ", st.cl_device.c_str());
  if (st.ses_convex + st.ses_tori + st.ses_probes > 0)
    std::fprintf(stderr, "ocular: stats: SES Contour-Buildup (OpenCL) %.4f s; %zu convex, %zu saddle, %zu "
                         "concave patches\n",
                 st.ses_build_s, st.ses_convex, st.ses_tori, st.ses_probes);
}
#endif

bool any_coverage(const Frame& f) {
  for (size_t p = 0; p < f.pixel_count(); ++p)
    if (f.rgba[4 * p + 3] > 0) return true;
  return false;
}

int run_render(const RenderArgs& args) {
  const bool rt = args.backend == "rt";
  if (args.backend != "ref" && !rt)
    throw InputError("--backend '" + args.backend + "': expected ref (Embree reference) or rt (OpenCL/OpenGL "
                                                    "real time)");
  if (args.threads < 0) throw InputError("--threads must be >= 0");
  const auto limit = limit_threads(args.threads);

  const bool png_only = ends_with(args.output, ".png");
  if (!png_only && !ends_with(args.output, ".exr"))
    throw InputError("-o '" + args.output + "': the output must end in .exr (EXR + PNG preview) or .png");
  const std::string png = png_only ? args.output : replace_extension(args.output, ".png");
  Scene scene = make_scene(args);
  const std::string source = args.input.empty() ? "embedded:1crn.pdb" : args.input;
  check_frame_memory(scene.image.width, scene.image.height, source);
  // Created now, so that an output that cannot be written fails before the render.
  FrameOutput output(png_only ? "" : args.output, png);
  if (!rt && !args.ao.empty() && scene.ao.method != AoMethod::Ray && scene.ao.method != AoMethod::None)
    throw InputError("--ao " + args.ao + " is a real-time approximation: use it with --backend rt (ref renders "
                                         "ray AO)");
  if (rt && !args.ao.empty() && scene.ao.method == AoMethod::Ray)
    throw InputError("--ao ray is the reference's: use --backend ref, or --ao object|screen|darkening|none with rt");
  load_scene_structures(scene);
  GeometryStats gstats;
  SceneGeometry geometry = build_geometry(scene, &gstats);
  if (!args.quiet)
    for (const std::string& w : gstats.warnings) std::fprintf(stderr, "ocular: warning: %s\n", w.c_str());
  if (geometry.empty()) throw InputError(source + ": nothing to render: no representation selects any atom");
  Camera camera = make_camera(scene, geometry);

  Frame frame;
  std::string summary;
  char buf[256];
  if (rt) {
#if OCULAR_WITH_RT
    rt::Backend backend;
    rt::Stats st;
    const AoMethod method = rt::realtime_ao_method(scene.ao.method);
    Scene settings = scene;
    settings.ao.method = method;
    frame = backend.render(geometry, camera, settings, scene.render, &st);
    if (args.stats) print_rt_stats(st);
    std::snprintf(buf, sizeof buf, "%zu primitives + %zu Gaussian surface%s (%zu triangles)%s, rt, AO %s, %.3f s",
                  geometry.spheres.size() + geometry.cylinders.size(), geometry.gaussian_surfaces.size(),
                  geometry.gaussian_surfaces.size() == 1 ? "" : "s", size_t(st.mesh_triangles),
                  geometry.ses_surfaces.empty()
                      ? ""
                      : (" + " + std::to_string(st.ses_convex + st.ses_tori + st.ses_probes) + " SES patches").c_str(),
                  to_string(method), st.total_s);
    summary = buf;
#else
    throw DeviceError("--backend rt: this ocular was built without the real-time backend (OCULAR_WITH_RT=OFF)");
#endif
  } else {
    ref::Backend backend;
    ProgressBar bar(!args.quiet && ProgressBar::stderr_is_terminal());
    ref::RenderOptions opt;
    opt.interrupter = &bar;
    ref::Stats rs;
    frame = backend.render(geometry, camera, scene, scene.render, &rs, opt);
    bar.finish();
    if (args.stats) print_ref_stats(rs);
    std::snprintf(buf, sizeof buf, "%zu primitives, %d spp max, AO stderr mean %.4f max %.4f%s, BVH %.3f s, "
                                   "render %.2f s",
                  rs.primitives, rs.max_spp_taken, rs.ao_stderr_mean, rs.ao_stderr_max,
                  rs.stopped_by_time ? ", stopped by time budget" : (rs.converged ? ", target error reached" : ""),
                  rs.bvh_build_s, rs.render_seconds);
    summary = buf;
  }
  // Metadata for tools that read the EXR: the scene that made it.
  frame.metadata["ocular:scene"] = source;
  output.write(frame);
  if (!args.quiet) {
    if (!any_coverage(frame))
      std::fprintf(stderr, "ocular: warning: %s: the image is empty (background only): nothing is in view, or the "
                           "surfaces are empty (isovalue, radii)\n", source.c_str());
    // An AOV a backend cannot really produce is said so here and in the file's metadata.
    auto note = frame.metadata.find("ocular:ao_stderr");
    if (note != frame.metadata.end() && !frame.ao_stderr.empty())
      std::fprintf(stderr, "ocular: note: AO_stderr is %s\n", note->second.c_str());
    std::string what = png_only ? png : args.output + ", " + png;
    std::fprintf(stderr, "ocular: wrote %s (%dx%d, %s)\n", what.c_str(), frame.width, frame.height, summary.c_str());
  }
  return 0;
}

}  // namespace

Runner add_render_command(CLI::App& app) {
  auto args = std::make_shared<RenderArgs>();
  CLI::App* cmd = app.add_subcommand("render", "Render a scene (or a structure file) to a multi-layer EXR and a PNG");
  cmd->add_option(
      "scene", args->input,
      "Scene .json, or a structure file (.pdb/.cif/.ent, optionally .gz); default: embedded crambin (1CRN)");
  cmd->add_option("-o,--output", args->output, "Output .exr (a .png preview is written beside it) or .png")
      ->capture_default_str();
  cmd->add_option("--backend", args->backend, "Backend: ref (Embree reference) or rt (OpenCL + OpenGL real time)")
      ->capture_default_str();
  cmd->add_option("--spp", args->spp, "Samples per pixel: jittered primary rays (cap)");
  cmd->add_option("--ao-rays", args->ao_rays, "AO rays per sample (AO samples per pixel = spp x this)");
  cmd->add_option("--target-error", args->target_error, "Stop when every covered pixel's AO standard error <= E");
  cmd->add_option("--time-budget", args->time_budget_s, "Stop after this many seconds (checked between passes)");
  cmd->add_option("--size", args->size, "Image size WIDTHxHEIGHT");
  cmd->add_option("--seed", args->seed, "Random seed (same seed, same image, any thread count)");
  cmd->add_option("--threads", args->threads, "Worker threads (0: all cores)");
  cmd->add_option("--repr", args->repr, "Representation for a structure file: spacefill, sas, sticks, "
                                        "ball-and-stick, gaussian, ses");
  cmd->add_option("--ao", args->ao,
                  "Ambient occlusion: ray (ref: true Monte-Carlo), object|screen|darkening (rt approximations), none");
  cmd->add_option("--ao-distance", args->ao_distance, "Occlusion range in A, or inf (unbounded)");
  cmd->add_flag("--stats", args->stats, "Print per-stage times on stderr");
  cmd->add_flag("-q,--quiet", args->quiet, "No progress bar and no summary");
  return [args] { return run_render(*args); };
}

}  // namespace ocular::cli
