// `ocular render [SCENE.json | STRUCTURE] [-o OUT.exr] [--backend ref|rt] [--spp N]
//  [--target-error E] [--time-budget S] [--size WxH] [--seed S] [--threads T]
//  [--repr R] [--selection SEL] [--color SCHEME|COLOR] [--model N]
//  [--background COLOR|transparent] [--png-bits 8|16] [--dpi D]
//  [--ao ray|object|screen|darkening|none] [--ao-distance A] [--stats] [--quiet]`
#include <cmath>
#include <cstdio>
#include <memory>
#include <map>
#include <optional>
#include <string>

#include "cli/cli_util.h"
#include "cli/frame_distributor.h"
#include "cli/movie_encoder.h"
#include "cli/trajectory_frames.h"
#include "cli/commands.h"
#include "cli/progress_bar.h"
#include "common/base/hash.h"
#include "common/base/text.h"
#include "common/render/frame_memory.h"
#include "common/scene/default_scene.h"
#include "common/base/error.h"
#include "common/render/image_io.h"
#include "common/scene/representation.h"
#include "common/render/framing.h"
#include "common/chem/selection.h"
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
  std::optional<std::string> selection;
  std::string color;
  std::optional<int> model;
  std::string background;
  std::optional<int> png_bits;
  std::optional<double> dpi;
  std::string ao;
  std::string ao_distance;
  bool stats = false;
  bool quiet = false;
  std::string trajectory;       // with it: one image a frame of --frames (trajectory_frames.h)
  std::string frames = ":";
  std::string fit;              // superpose each frame onto frame 0 on these atoms (empty: no fit)
  bool unwrap = false;
  size_t smooth = 1;
  size_t interpolate = 1;       // images a frame step: N - 1 in-between images, linear in coordinates
  std::string movie;            // with a trajectory: the images also as an MP4 (cli/movie_encoder.h)
  double fps = 25;
};

// "out_%05d.exr" with frame 7 -> "out_00007.exr": exactly one %d conversion (flags 0 and a
// width allowed), "%%" for a literal percent; InputError naming -o otherwise.
std::string frame_path(const std::string& pattern, size_t frame) {
  std::string out;
  int conversions = 0;
  for (size_t i = 0; i < pattern.size(); ++i) {
    if (pattern[i] != '%') {
      out += pattern[i];
      continue;
    }
    if (i + 1 < pattern.size() && pattern[i + 1] == '%') {
      out += '%';
      ++i;
      continue;
    }
    size_t j = i + 1;
    bool zero = false;
    if (j < pattern.size() && pattern[j] == '0') { zero = true; ++j; }
    int width = 0;
    while (j < pattern.size() && pattern[j] >= '0' && pattern[j] <= '9' && width < 100) width = width * 10 + (pattern[j++] - '0');
    if (j >= pattern.size() || pattern[j] != 'd' || width > 20)
      throw InputError("-o '" + pattern + "': only %d (e.g. %05d: the frame index, zero-padded) and %% may follow %");
    std::string digits = std::to_string(frame);
    if (int(digits.size()) < width) digits.insert(0, size_t(width) - digits.size(), zero ? '0' : ' ');
    out += digits;
    ++conversions;
    i = j;
  }
  if (conversions != 1)
    throw InputError("-o '" + pattern + "': a frame sequence needs exactly one %d in the name (e.g. out_%05d.exr)");
  return out;
}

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

// What a structure file draws by default: everything but the waters (as `ocular area`
// leaves them out; `--selection all` brings them back).
constexpr const char* kDefaultRenderSelection = "not water";

ReprType parse_repr_flag(const std::string& text) {
  ReprType t;
  if (!parse_repr_type(text, &t))
    throw InputError("--repr '" + shorten(text, 40) +
                     "': unknown representation (spacefill, sas, sticks, ball-and-stick, gaussian, ses)");
  return t;
}

// `--color`: a scheme (element, chain, residue, bfactor) or one color ("#rrggbb", a name).
ColorSpec parse_color_flag(const std::string& text) {
  ColorSpec c;
  if (text != "uniform" && parse_color_scheme(text, &c.scheme)) return c;
  c.scheme = ColorScheme::Uniform;
  Rgb srgb;
  if (text.empty() || (text[0] != '#' && !named_color_srgb(text, &srgb)))
    throw InputError("--color '" + shorten(text, 40) + "': expected element, chain, residue, bfactor, an sRGB color "
                     "#rrggbb or a color name (docs/colors.md)");
  c.uniform = parse_color(text, "--color");
  return c;
}

Scene make_scene(const RenderArgs& args) {
  Scene scene;
  const bool scene_file = ends_with(args.input, ".json");
  if (scene_file) {
    for (auto [given, flag] : {std::pair<bool, const char*>{!args.repr.empty(), "--repr"},
                               {args.selection.has_value(), "--selection"},
                               {!args.color.empty(), "--color"},
                               {args.model.has_value(), "--model"}})
      if (given)
        throw UsageError("render", std::string(flag) + " applies to a structure file, not to a scene: set it in " +
                                       args.input);
    scene = load_scene_file(args.input);
  } else {
    const ReprType t = args.repr.empty() ? ReprType::Spacefill : parse_repr_flag(args.repr);
    if (args.input.empty()) {
      scene = default_scene();
      scene.representations[0].type = t;
    } else {
      scene = scene_for_structure(args.input, t);
    }
    Representation& rep = scene.representations[0];
    rep.selection = args.selection ? *args.selection : kDefaultRenderSelection;
    check_selection_syntax(rep.selection);
    if (!args.color.empty()) rep.color = parse_color_flag(args.color);
    if (args.model) {
      if (*args.model < 1) throw InputError("--model must be at least 1 (models are counted from 1)");
      if (args.input.empty()) throw InputError("--model applies to a structure file (the embedded crambin has one model)");
      scene.structures[0].model = *args.model;
    }
  }
  if (!args.background.empty()) {
    if (args.background == "transparent")
      set_transparent_background(&scene.image);
    else
      scene.image.background = parse_color(args.background, "--background"), scene.image.transparent = false;
  }
  if (args.png_bits) {
    if (*args.png_bits != 8 && *args.png_bits != 16) throw InputError("--png-bits must be 8 or 16");
    scene.image.png_bits = *args.png_bits;
  }
  if (args.dpi) {
    if (!(*args.dpi > 0 && *args.dpi <= 1e6)) throw InputError("--dpi must be a resolution in (0, 1e6] dots per inch");
    scene.image.dpi = *args.dpi;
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
  if (rs.ses_reused > 0)
    std::fprintf(stderr, "ocular: stats: kept from the previous frame (input unchanged): %zu SES\n", rs.ses_reused);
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
  if (st.gaussian_reused + st.ses_reused > 0 || st.ao_volume_reused)
    std::fprintf(stderr, "ocular: stats: kept from the previous frame (input unchanged): %zu Gaussian mesh%s, %zu SES, "
                         "AO volume %s\n",
                 st.gaussian_reused, st.gaussian_reused == 1 ? "" : "es", st.ses_reused,
                 st.ao_volume_reused ? "yes" : "no");
}
#endif

std::string format_vector(const Vec3d& v) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "%.9g %.9g %.9g", v.x, v.y, v.z);
  return buf;
}

// What a compositor or a later comparison needs to know about the image: OpenEXR's
// camera matrices, the camera's parameters, the units, the program and the scene.
void add_provenance(const Scene& scene, const Camera& camera, Frame* frame) {
  for (auto [m, plane] : {std::pair{camera.world_to_camera_exr(), &frame->world_to_camera},
                          std::pair{camera.world_to_ndc_exr(), &frame->world_to_ndc}})
    plane->assign(m.begin(), m.end());
  auto& md = frame->metadata;
  md["ocular:version"] = OCULAR_VERSION;
  md["ocular:units"] = "Angstrom (Z, camera, world coordinates)";
  md["ocular:camera_projection"] = camera.projection() == Projection::Perspective ? "perspective" : "orthographic";
  md["ocular:camera_eye_A"] = format_vector(camera.eye());
  md["ocular:camera_forward"] = format_vector(camera.forward());
  md["ocular:camera_up"] = format_vector(camera.up());
  char buf[64];
  if (camera.projection() == Projection::Perspective) {
    std::snprintf(buf, sizeof buf, "%.9g", camera.fov_deg());
    md["ocular:camera_fov_deg"] = buf;
  } else {
    std::snprintf(buf, sizeof buf, "%.9g", camera.ortho_height_A());
    md["ocular:camera_ortho_height_A"] = buf;
  }
  // A hash of the scene as Ocular reads it (after the command line's changes).
  uint64_t h = kFnv1aBasis;
  fnv1a(h, scene_to_json(scene));
  std::snprintf(buf, sizeof buf, "%016llx", (unsigned long long)h);
  md["ocular:scene_hash"] = buf;
}

bool any_coverage(const Frame& f) {
  for (size_t p = 0; p < f.pixel_count(); ++p)
    if (f.rgba[4 * p + 3] > 0) return true;
  return false;
}

// The backend, made once for all the frames of a run (rt's EGL and OpenCL contexts are
// not made again for each frame).
struct Backends {
#if OCULAR_WITH_RT
  std::unique_ptr<rt::Backend> rt;
#endif
  std::unique_ptr<ref::Backend> ref;
};

// One image of `scene` (structures loaded) into `output`; the camera is `fixed` when given,
// else framed on the geometry. Returns the camera used.
Camera render_one(const RenderArgs& args, const std::string& source, Scene& scene, const std::optional<Camera>& fixed,
                  FrameOutput& output, const std::string& what, Backends& backends,
                  const std::map<std::string, std::string>& metadata = {}) {
  const bool rt = args.backend == "rt";
  GeometryStats gstats;
  SceneGeometry geometry = build_geometry(scene, &gstats);
  if (!args.quiet)
    for (const std::string& w : gstats.warnings) std::fprintf(stderr, "ocular: warning: %s\n", w.c_str());
  if (geometry.empty()) throw InputError(source + ": nothing to render: no representation selects any atom");
  Camera camera = fixed ? *fixed : make_camera(scene, geometry);

  Frame frame;
  std::string summary;
  char buf[256];
  if (rt) {
#if OCULAR_WITH_RT
    if (!backends.rt) backends.rt = std::make_unique<rt::Backend>();
    rt::Backend& backend = *backends.rt;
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
    if (!backends.ref) backends.ref = std::make_unique<ref::Backend>();
    ref::Backend& backend = *backends.ref;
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
  // Metadata for tools that read the EXR: the scene that made it, the camera, the units.
  frame.metadata["ocular:scene"] = source;
  for (const auto& [key, value] : metadata) frame.metadata[key] = value;
  add_provenance(scene, camera, &frame);
  output.write(frame);
  if (!args.quiet) {
    if (!any_coverage(frame))
      std::fprintf(stderr, "ocular: warning: %s: the image is empty (background only): nothing is in view, or the "
                           "surfaces are empty (isovalue, radii)\n", source.c_str());
    // An AOV a backend cannot really produce is said so here and in the file's metadata.
    auto note = frame.metadata.find("ocular:ao_stderr");
    if (note != frame.metadata.end() && !frame.ao_stderr.empty())
      std::fprintf(stderr, "ocular: note: AO_stderr is %s\n", note->second.c_str());
    std::fprintf(stderr, "ocular: wrote %s (%dx%d, %s)\n", what.c_str(), frame.width, frame.height, summary.c_str());
  }
  return camera;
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
  ImageOutputOptions encoding;
  encoding.png_bits = scene.image.png_bits;
  encoding.dpi = scene.image.dpi;
  if (!rt && !args.ao.empty() && scene.ao.method != AoMethod::Ray && scene.ao.method != AoMethod::None)
    throw UsageError("render", "--ao " + args.ao + " is a real-time approximation: use it with --backend rt (ref renders "
                                         "ray AO)");
  if (rt && !args.ao.empty() && scene.ao.method == AoMethod::Ray)
    throw UsageError("render", "--ao ray is the reference's: use --backend ref, or --ao object|screen|darkening|none "
                               "with rt");
  // The trajectory: the command line's, else the scene's "trajectory" key (whose settings
  // the command line's flags override).
  TrajectorySpec traj = scene.trajectory.value_or(TrajectorySpec{});
  if (!args.trajectory.empty()) traj.path = args.trajectory;
  if (args.frames != ":") traj.frames = args.frames;
  if (!args.fit.empty()) traj.fit = args.fit;
  traj.unwrap = traj.unwrap || args.unwrap;
  if (args.smooth != 1) traj.smooth = args.smooth;
  if (traj.path.empty() && (args.frames != ":" || !args.fit.empty() || args.unwrap || args.smooth != 1 ||
                            args.interpolate != 1 || !args.movie.empty()))
    throw UsageError("render", std::string(args.frames != ":"       ? "--frames"
                                           : args.unwrap            ? "--unwrap"
                                           : args.smooth != 1       ? "--smooth"
                                           : args.interpolate != 1  ? "--interpolate"
                                           : !args.movie.empty()    ? "--movie"
                                                                    : "--fit") +
                                   " needs a TRAJECTORY after the structure (or a scene with a \"trajectory\")");
  if (traj.path.empty()) {
    // Created now, so that an output that cannot be written fails before the render.
    FrameOutput output(png_only ? "" : args.output, png, encoding);
    load_scene_structures(scene);
    Backends backends;
    render_one(args, source, scene, std::nullopt, output, png_only ? png : args.output + ", " + png, backends);
    return 0;
  }
  // A trajectory: the scene's first structure is the topology; each frame of --frames puts
  // its coordinates in and is rendered to -o with %d the frame index, the camera framed on
  // the first frame of the range and kept for all (a movie does not jump).
  if (scene.structures.size() != 1)
    throw UsageError("render", "a trajectory needs a scene with one structure (the topology), not " +
                                   std::to_string(scene.structures.size()));
  frame_path(args.output, 0);  // the pattern is checked before anything is read
  // The movie's name, rate and folder are checked before any frame is rendered; it is made
  // by rank 0 once every image is written. Without ffmpeg the images are the output.
  std::unique_ptr<MovieEncoder> movie;
  if (!args.movie.empty() && mpi_rank_from_environment() == 0) {
    movie = std::make_unique<MovieEncoder>(args.movie, args.fps);
    if (!ffmpeg_available()) {
      std::fprintf(stderr, "ocular: warning: --movie %s: ffmpeg is not installed (Debian package ffmpeg): the image "
                           "sequence %s is the output\n", args.movie.c_str(), args.output.c_str());
      movie.reset();
    }
  }
  load_scene_structures(scene);
  TrajectoryFrames tf(traj.path, traj.frames, *scene.structures[0].data, traj.fit.empty() ? "none" : traj.fit,
                      {traj.unwrap, traj.smooth});
  FrameDistributor dist;  // under mpirun: the frames spread over the ranks
  std::optional<Camera> camera;
  if (dist.distributed()) {
    // Every rank frames the first frame of the range, as one process does.
    tf.load(tf.frames()[0]);
    scene.structures[0].data = traj.fit.empty() ? tf.structure() : tf.fitted_structure();
    camera = make_camera(scene, build_geometry(scene));
  }
  // Images: one a frame, or with --interpolate N, N a step between consecutive frames of
  // the range (image i: frames a = i / N and a + 1 at t = (i mod N) / N), and the last frame;
  // then %d is the image's index, not the frame's.
  const size_t n_interp = args.interpolate;
  const size_t images = n_interp > 1 ? (tf.frames().size() - 1) * n_interp + 1 : tf.frames().size();
  auto positions = [&](size_t k) {
    tf.load(k);
    return (traj.fit.empty() ? tf.structure() : tf.fitted_structure())->position;
  };
  // The two frames an in-between image lies on, read and processed once for all N - 1.
  size_t pair_of = SIZE_MAX;
  std::vector<Vec3d> p0, p1;
  auto between = std::make_shared<Structure>(*scene.structures[0].data);
  size_t done = 0;
  Backends backends;
  // One rank's bad frame: said there (its files are not written), the other frames go on,
  // and the run fails at the end.
  auto frame_of = [&](size_t i) { return tf.frames()[n_interp > 1 ? i / n_interp : i]; };
  const bool failed = dist.run(images, frame_of, [&](size_t i) {
    const size_t a = n_interp > 1 ? i / n_interp : i, j = n_interp > 1 ? i % n_interp : 0;
    const size_t k = tf.frames()[a];
    const size_t index = n_interp > 1 ? i : k;
    std::string shown = std::to_string(k);
    if (j == 0) {
      tf.load(k);
      scene.structures[0].data = traj.fit.empty() ? tf.structure() : tf.fitted_structure();
    } else {
      const double t = double(j) / double(n_interp);
      if (pair_of != a) {
        p0 = positions(k);
        p1 = positions(tf.frames()[a + 1]);
        pair_of = a;
      }
      for (size_t n = 0; n < p0.size(); ++n) between->position[n] = p0[n] * (1 - t) + p1[n] * t;
      between->has_coordinates = true;
      scene.structures[0].data = between;
      char buf[64];
      std::snprintf(buf, sizeof buf, "%zu + %.4g", k, t);
      shown = std::string(buf) + " of the way to " + std::to_string(tf.frames()[a + 1]);
    }
    const std::string exr_k = png_only ? "" : frame_path(args.output, index);
    const std::string png_k = png_only ? frame_path(args.output, index) : replace_extension(exr_k, ".png");
    FrameOutput output(exr_k, png_k, encoding);
    std::map<std::string, std::string> meta{{"ocular:trajectory", traj.path}, {"ocular:frame", shown}};
    if (tf.frame().time_ps && j == 0) meta["ocular:time_ps"] = std::to_string(*tf.frame().time_ps);
    if (!traj.fit.empty()) meta["ocular:fit_selection"] = traj.fit;
    camera = render_one(args, source, scene, camera, output, png_only ? png_k : exr_k + ", " + png_k, backends, meta);
    ++done;
    if (!args.quiet)
      std::fprintf(stderr, "ocular: frame %s (%zu of %zu%s)%s\n", shown.c_str(), done, images,
                   dist.distributed() ? (" on MPI rank " + std::to_string(dist.rank())).c_str() : "",
                   tf.rmsd_A() && j == 0 ? (": fit RMSD " + std::to_string(*tf.rmsd_A()) + " A").c_str() : "");
  });
  if (dist.any(failed)) return 1;
  if (movie) {
    std::vector<std::string> pngs;
    for (size_t i = 0; i < images; ++i) {
      const size_t index = n_interp > 1 ? i : tf.frames()[i];
      pngs.push_back(png_only ? frame_path(args.output, index) : replace_extension(frame_path(args.output, index), ".png"));
    }
    movie->encode(pngs);
    if (!args.quiet)
      std::fprintf(stderr, "ocular: wrote %s (%zu images at %g fps, H.264)\n", movie->path().c_str(), images, args.fps);
  }
  return 0;
}


}  // namespace

Runner add_render_command(CLI::App& app) {
  auto args = std::make_shared<RenderArgs>();
  CLI::App* cmd = app.add_subcommand("render", "Render a scene (or a structure file) to a multi-layer EXR and a PNG");
  cmd->add_option(
      "scene", args->input,
      "Scene .json, or a structure file (.pdb/.cif/.ent/.gro, optionally .gz); default: embedded crambin (1CRN)");
  cmd->add_option("trajectory", args->trajectory,
                  "Trajectory of the structure (XTC, TRR, DCD, multi-model PDB): one image a frame; -o then "
                  "needs %d, e.g. out_%05d.exr");
  cmd->add_option("--frames", args->frames, "Frames A:B[:STEP] of the trajectory (0-based, B exclusive) [default: all]");
  cmd->add_flag("--unwrap", args->unwrap, "Make molecules split across the periodic box whole in each frame");
  cmd->add_option("--smooth", args->smooth,
                  "Average each frame over a window of W frames (odd), superposed on the --fit atoms");
  cmd->add_option("--interpolate", args->interpolate,
                  "N images a frame step (N - 1 in between, linear in the coordinates); %d is then the image index")
      ->check(CLI::Range(size_t(1), size_t(1000)));
  cmd->add_option("--movie", args->movie,
                  "With a trajectory: the images also as an MP4 movie (H.264 via ffmpeg, when installed)");
  cmd->add_option("--fps", args->fps, "Frames per second of --movie [default: 25]");
  cmd->add_option("--fit", args->fit,
                  "Superpose each frame onto frame 0 on these atoms before rendering (e.g. \"name CA\")");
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
  cmd->add_option("--selection", args->selection,
                  "Atoms drawn from a structure file (docs/selection-language.md; default: not water)");
  cmd->add_option("--color", args->color,
                  "Colors for a structure file: element, chain, residue, bfactor, #rrggbb or a color name");
  cmd->add_option("--model", args->model, "Model of a structure file (1-based, default 1)");
  cmd->add_option("--background", args->background,
                  "Background: #rrggbb, a color name, or transparent (PNG with alpha); default white");
  cmd->add_option("--png-bits", args->png_bits, "Bits per PNG channel: 8 (default) or 16");
  cmd->add_option("--dpi", args->dpi, "Resolution written into the PNG and EXR (dots per inch, default 72)");
  cmd->add_option("--ao", args->ao,
                  "Ambient occlusion: ray (ref: true Monte-Carlo), object|screen|darkening (rt approximations), none");
  cmd->add_option("--ao-distance", args->ao_distance, "Occlusion range in A, or inf (unbounded)");
  cmd->add_flag("--stats", args->stats, "Print per-stage times on stderr");
  cmd->add_flag("-q,--quiet", args->quiet, "No progress bar and no summary");
  return [args] { return run_render(*args); };
}

}  // namespace ocular::cli
