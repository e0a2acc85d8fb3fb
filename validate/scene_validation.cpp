#include "validate/scene_validation.h"
#include "common/render/frame_memory.h"
#include "common/base/math.h"
#include "common/base/timer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>

#include "common/base/error.h"
#include "common/scene/representation.h"
#include "common/scene/scene_json.h"
#include "common/render/framing.h"
#include "cpu_ref/ref_backend.h"
#include "validate/report/aov_images.h"
#include "validate/metrics/expectations.h"
#include "validate/metrics/flip.h"
#include "validate/metrics/image_metrics.h"
#include "validate/report/metrics_json.h"
#include "validate/report/png_data_uri.h"
#include "validate/reference_cache.h"
#include "validate/trade_sweep.h"

namespace ocular::validate {

namespace {

using Json = nlohmann::json;


int scaled(int n, double s) { return std::max(16, int(std::lround(n * s))); }

// rt's camera moved sideways by `pixels` pixels at the distance of the scene's center.
Camera shifted_camera(const Camera& c, const SceneGeometry& g, double pixels) {
  const Bounds3d b = g.bounds();  // every primitive, Gaussian surfaces included
  const Vec3d center = b.empty() ? c.eye() + c.forward() : b.center();
  const double dist = std::max(1e-3, dot(center - c.eye(), c.forward()));
  const double px_A = c.projection() == Projection::Orthographic
                          ? c.ortho_height_A() / c.height()
                          : 2 * dist * std::tan(c.fov_deg() * kPi / 360) / c.height();
  const Vec3d shift = c.right() * (pixels * px_A);
  return Camera(c.projection(), c.eye() + shift, c.eye() + c.forward() * dist + shift, c.up(), c.fov_deg(),
                c.ortho_height_A(), c.width(), c.height());
}

Json rt_stats_json(const rt::Stats& st, double first_frame_s) {
  return {{"first_frame_s", first_frame_s}, {"upload_s", st.upload_s},     {"ao_volume_s", st.ao_volume_s},
          {"geometry_s", st.geometry_s},    {"ao_pass_s", st.ao_pass_s},   {"shade_s", st.shade_s},
          {"readback_s", st.readback_s},    {"total_s", st.total_s},       {"gl_renderer", st.gl_renderer},
          {"cl_device", st.cl_device}};
}

// Near and far Z over the covered pixels of both frames (for one depth scale).
void depth_range(const Frame& a, const Frame& b, double* lo, double* hi) {
  *lo = HUGE_VAL;
  *hi = -HUGE_VAL;
  for (const Frame* f : {&a, &b})
    for (float z : f->z)
      if (std::isfinite(z)) {
        *lo = std::min(*lo, double(z));
        *hi = std::max(*hi, double(z));
      }
  if (!(*lo <= *hi)) *lo = *hi = 0;
}

// The four AOV pictures of a frame, in the order the page pairs them.
std::vector<HtmlFigure> aov_figures(const Frame& f, const std::string& who, double z_lo, double z_hi) {
  std::vector<HtmlFigure> out;
  out.push_back({who + " color", png_data_uri(color_image(f)), {}});
  if (!f.ao.empty()) out.push_back({who + " AO", png_data_uri(ao_image(f)), {}});
  if (!f.z.empty())
    out.push_back({who + " depth (" + std::to_string(int(z_lo)) + "–" + std::to_string(int(std::ceil(z_hi))) + " Å)",
                   png_data_uri(depth_image(f, z_lo, z_hi)), {}});
  if (!f.normal.empty()) out.push_back({who + " normals", png_data_uri(normal_image(f)), {}});
  return out;
}

double finite_max(const std::vector<float>& v) {
  double m = 0;
  for (float x : v)
    if (std::isfinite(x)) m = std::max(m, double(x));
  return m;
}

std::vector<HtmlFigure> heat_maps(const Frame& ref, const Frame& test, const DifferenceMaps& d,
                                  const FlipResult& flip) {
  std::vector<HtmlFigure> out;
  const int w = d.width, h = d.height;
  if (!d.ao_diff.empty())
    out.push_back({"AO error (rt − ref)", png_data_uri(diverging_map(d.ao_diff, w, h, 0.5)),
                   {ColorBar::Diverging, -0.5, 0.5, ""}});
  if (!d.depth_abs_A.empty()) {
    const double top = std::max(1e-4, finite_max(d.depth_abs_A));
    out.push_back({"|depth error|", png_data_uri(sequential_map(d.depth_abs_A, w, h, top)),
                   {ColorBar::Sequential, 0, top, "Å"}});
  }
  if (!d.normal_deg.empty()) {
    const double top = std::max(1.0, std::min(90.0, finite_max(d.normal_deg)));
    out.push_back({"normal angle error", png_data_uri(sequential_map(d.normal_deg, w, h, top)),
                   {ColorBar::Sequential, 0, top, "°"}});
  }
  out.push_back({"coverage (gray both, red ref only, blue rt only)", png_data_uri(coverage_image(ref, test)), {}});
  out.push_back({"ꟻLIP error", png_data_uri(sequential_map(flip.error_map, w, h, 1.0)),
                 {ColorBar::Sequential, 0, 1, ""}});
  return out;
}

Json geometry_metrics(const ImageMetrics& m) {
  auto v = [](const std::optional<double>& x) { return x && std::isfinite(*x) ? Json(*x) : Json(nullptr); };
  return {{"coverage_iou", v(m.coverage_iou)},       {"only_in_ref_px", v(m.only_in_ref_px)},
          {"only_in_test_px", v(m.only_in_test_px)}, {"depth_mae_A", v(m.depth_mae_A)},
          {"depth_p99_A", v(m.depth_p99_A)},         {"normal_mean_deg", v(m.normal_mean_deg)},
          {"normal_p99_deg", v(m.normal_p99_deg)}};
}

// A Gaussian surface's geometric error in two parts: the reference renders the real-time
// backend's own marching-cubes mesh (Embree triangles, 1 sample per pixel, no AO), so
// rt against that image is the rasterizer's error alone (same triangles), and that image
// against the exact level set is the mesh's (discretization) error alone.
Json mesh_decomposition(const SceneGeometry& geometry, const Camera& camera, const Camera& rt_camera,
                        const Scene& scene, const Frame& ref_exact, ref::Backend& ref_backend,
                        rt::Backend& rt) {
  const auto t0 = Clock::now();
  SceneGeometry mg;
  mg.spheres = geometry.spheres;
  mg.cylinders = geometry.cylinders;
  ref::RenderOptions with_meshes;
  size_t triangles = 0;
  for (const GaussianSurfacePrim& s : geometry.gaussian_surfaces) {
    with_meshes.meshes.push_back(rt::gaussian_surface_mesh(s));
    triangles += with_meshes.meshes.back().triangle_count();
  }
  Scene flat = scene;
  flat.ao.method = AoMethod::None;
  RenderSpec o;
  o.spp = 1;
  o.min_spp = 1;
  o.ao_rays_per_sample = 1;
  const Frame ref_mesh = ref_backend.render(mg, camera, flat, o, nullptr, with_meshes);
  const Frame rt_flat = rt.render(geometry, rt_camera, flat, scene.render);
  return {{"triangles", triangles},
          {"rt_vs_ref_mesh", geometry_metrics(compare_frames(ref_mesh, rt_flat))},
          {"ref_mesh_vs_exact", geometry_metrics(compare_frames(ref_exact, ref_mesh))},
          {"time_s", seconds_since(t0)}};
}

}  // namespace

bool parse_fault(const std::string& s, Fault* out) {
  const std::pair<const char*, Fault> names[] = {
      {"none", Fault::None}, {"camera-shift", Fault::CameraShift}, {"ao-one", Fault::AoOne}};
  for (const auto& [n, f] : names)
    if (s == n) {
      if (out) *out = f;
      return true;
    }
  return false;
}

const char* to_string(Fault f) {
  switch (f) {
    case Fault::CameraShift: return "camera-shift";
    case Fault::AoOne: return "ao-one";
    default: return "none";
  }
}

SceneValidation validate_scene(Scene scene, const std::string& name, const std::string& source,
                               const ValidationOptions& opt, rt::Backend& rt) {
  const ValidationSpec& spec = scene.validation;
  if (!(opt.image_scale > 0 && opt.image_scale <= 16)) throw InputError("validate: image scale must be in (0, 16]");
  scene.image.width = scaled(scene.image.width, opt.image_scale);
  scene.image.height = scaled(scene.image.height, opt.image_scale);
  if (scene.image.width > 16384 || scene.image.height > 16384)
    throw InputError(source + ": the image scaled by " + std::to_string(opt.image_scale) + " is " +
                     std::to_string(scene.image.width) + "x" + std::to_string(scene.image.height) +
                     ", above the 16384 limit of a side");
  // Two backends' frames, their difference images and the report's thumbnails.
  check_frame_memory(2 * scene.image.width, scene.image.height, source + " (scaled by " + std::to_string(opt.image_scale) + ")");
  if (opt.seed) scene.render.seed = *opt.seed;
  std::vector<AoMethod> methods;
  for (AoMethod m : spec.ao_methods)
    if (opt.only_methods.empty() ||
        std::find(opt.only_methods.begin(), opt.only_methods.end(), m) != opt.only_methods.end())
      methods.push_back(m);
  if (methods.empty()) throw InputError(name + ": none of the requested AO methods is listed by the scene");

  load_scene_structures(scene);
  SceneGeometry geometry = build_geometry(scene);
  if (geometry.empty()) throw InputError(name + ": nothing to render: no representation selects any atom");
  const Camera camera = make_camera(scene, geometry);

  // Reference: Monte-Carlo AO until the target standard error or the sample budget.
  RenderSpec ro = spec.reference;
  if (opt.target_error) ro.target_error = *opt.target_error;
  if (opt.max_spp) ro.spp = *opt.max_spp;
  ro.time_budget_s = scene.render.time_budget_s;
  ro.seed = scene.render.seed;
  if (ro.spp < 1) throw InputError("validate: the reference sample budget must be at least 1");
  ro.min_spp = std::min(ro.min_spp, ro.spp);
  Scene ref_scene = scene;
  ref_scene.ao.method = AoMethod::Ray;
  std::string cache_key;
  if (!opt.reference_cache_dir.empty()) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "target %.17g spp %d rays %d budget %.17g seed %llu min %d", ro.target_error,
                  ro.spp, ro.ao_rays_per_sample, ro.time_budget_s, (unsigned long long)ro.seed, ro.min_spp);
    cache_key = reference_key(ref_scene, buf);
  }
  Frame ref;
  Json ref_stats;
  std::optional<CachedReference> cached;
  if (!cache_key.empty()) cached = load_cached_reference(opt.reference_cache_dir, cache_key);
  std::unique_ptr<ref::Backend> ref_backend;  // the Embree device, made only when the reference renders
  if (cached && cached->frame.width == scene.image.width && cached->frame.height == scene.image.height) {
    ref = std::move(cached->frame);
    ref_stats = std::move(cached->stats);
    ref_stats["cached"] = true;
  } else {
    const auto t_ref = Clock::now();
    if (!ref_backend) ref_backend = std::make_unique<ref::Backend>();
    ref::Stats rs;
    ref::RenderOptions ref_options;
    ref_options.interrupter = opt.interrupter;
    ref = ref_backend->render(geometry, camera, ref_scene, ro, &rs, ref_options);
    ref_stats = {{"time_s", seconds_since(t_ref)},
                 {"bvh_build_s", rs.bvh_build_s},
                 {"render_s", rs.render_seconds},
                 {"target_error", ro.target_error},
                 {"max_spp", ro.spp},
                 {"ao_rays_per_sample", ro.ao_rays_per_sample},
                 {"seed", ro.seed},
                 {"passes", rs.passes},
                 {"max_spp_taken", rs.max_spp_taken},
                 {"samples", rs.samples},
                 {"ao_rays", rs.ao_rays},
                 {"ao_stderr_mean", rs.ao_stderr_mean},
                 {"ao_stderr_max", rs.ao_stderr_max},
                 {"converged", rs.converged},
                 {"stopped_by_time", rs.stopped_by_time}};
    if (!cache_key.empty()) store_cached_reference(opt.reference_cache_dir, cache_key, ref, ref_stats);
    ref_stats["cached"] = false;
  }
  const double time_ref_s = ref_stats["time_s"].get<double>();

  SceneValidation out;
  Json& j = out.report;
  j["name"] = name;
  j["source"] = source;
  j["image"] = {{"width", scene.image.width}, {"height", scene.image.height}};
  j["geometry"] = {{"spheres", geometry.spheres.size()}, {"cylinders", geometry.cylinders.size()}};
  j["reference"] = ref_stats;
  j["parameters"] = Json::parse(scene_to_json(scene));
  j["areas"] = opt.areas ? surface_areas(scene, opt.area_options) : Json::array();
  j["methods"] = Json::array();

  double z_lo, z_hi;
  depth_range(ref, ref, &z_lo, &z_hi);
  out.html.reference = aov_figures(ref, "ref", z_lo, z_hi);
  const CompareOptions copt{spec.silhouette_band_px, spec.z_alpha};
  const Camera rt_camera = opt.fault == Fault::CameraShift ? shifted_camera(camera, geometry, 2.0) : camera;

  for (AoMethod method : methods) {
    const AoMethod rendered = opt.fault == Fault::AoOne ? AoMethod::None : method;
    // The first frame pays for buffers, shader warm-up and (object AO) the OpenCL
    // program; the timing reported is the second, steady-state frame.
    rt::Stats first, st;
    Scene rt_scene = scene;
    rt_scene.ao.method = rendered;
    const auto t_first = Clock::now();
    rt.render(geometry, rt_camera, rt_scene, scene.render, &first);
    const double first_frame_s = seconds_since(t_first);
    const auto t_rt = Clock::now();
    const Frame test = rt.render(geometry, rt_camera, rt_scene, scene.render, &st);
    const double time_rt_s = seconds_since(t_rt);

    const ImageMetrics m = compare_frames(ref, test, copt);
    const FlipResult flip = compute_flip(ref, test);
    Json metrics = metrics_to_json(m, flip.mean);
    metrics["time_ref_s"] = time_ref_s;
    metrics["time_rt_s"] = time_rt_s;
    metrics["time_ratio"] = time_rt_s > 0 ? Json(time_ref_s / time_rt_s) : Json(nullptr);

    const std::vector<Violation> violations = check_expectations(metrics, method, spec.expect);
    Json mj;
    mj["ao_method"] = to_string(method);
    mj["pass"] = violations.empty();
    mj["metrics"] = metrics;
    mj["bounds"] = bounds_to_json(method, spec.expect);
    mj["violations"] = Json::array();
    for (const Violation& v : violations) {
      mj["violations"].push_back({{"metric", v.metric}, {"message", v.message}});
      out.failures.push_back(std::string(to_string(method)) + ": " + v.message);
    }
    mj["rt"] = rt_stats_json(st, first_frame_s);
    j["methods"].push_back(mj);
    out.pass = out.pass && violations.empty();

    const DifferenceMaps d = difference_maps(ref, test, copt.silhouette_band_px);
    HtmlMethod hm;
    hm.images = aov_figures(test, std::string("rt ") + to_string(method), z_lo, z_hi);
    hm.heat_maps = heat_maps(ref, test, d, flip);
    if (!d.ao_diff.empty()) hm.ao_error = histogram(d.ao_diff, -0.5, 0.5, 50);
    out.html.methods.push_back(std::move(hm));
  }
  if (opt.trade && opt.fault == Fault::None) {
    if (!ref_backend) ref_backend = std::make_unique<ref::Backend>();
    j["trade"] = trade_sweep(geometry, camera, rt_camera, scene, methods, ref, ro,
                             ref_stats.value("max_spp_taken", ro.spp), *ref_backend, rt);
  }
  if (!geometry.gaussian_surfaces.empty()) {
    if (!ref_backend) ref_backend = std::make_unique<ref::Backend>();
    j["mesh_decomposition"] = mesh_decomposition(geometry, camera, rt_camera, scene, ref, *ref_backend, rt);
  }
  j["pass"] = out.pass;
  return out;
}

}  // namespace ocular::validate
