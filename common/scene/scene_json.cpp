// The scene schema on top of strict_json.h (docs/scene-format.md): which keys each
// object has, their types, ranges and defaults, and the writer for reports.
#include "common/scene/scene_json.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <vector>

#include "common/base/error.h"
#include "common/base/input_file.h"
#include "common/chem/selection.h"
#include "common/scene/metric_names.h"
#include "common/scene/strict_json.h"
#include "common/scene/value_checks.h"
#include "common/traj/frame_range.h"

namespace ocular {

namespace {

using namespace strict_json;
namespace fs = std::filesystem;

constexpr int MAX_IMAGE_SIZE = 16384;
constexpr double kMaxIsovalue = 100;
constexpr double kMaxCoordinateA = 1e9;  // points and lengths a scene may name

std::string get_selection(const Node& n) {
  std::string s = get_nonempty_string(n);
  try {
    check_selection_syntax(s);
  } catch (const InputError& e) {
    n.fail(e.what());
  }
  return s;
}

Vec3d get_point(const Node& n) {
  Vec3d p = get_vec3(n);
  for (int a = 0; a < 3; ++a)
    if (!(std::fabs(p[a]) <= kMaxCoordinateA))
      element(n, size_t(a)).fail("must be within +-" + format_number(kMaxCoordinateA) + " A, got " +
                                 describe(n.j[size_t(a)]));
  return p;
}

// ---- sections --------------------------------------------------------------------

// Directions are scaled by their largest component first: huge vectors stay finite.
Vec3d unit(const Vec3d& v) {
  const double m = std::max({std::fabs(v.x), std::fabs(v.y), std::fabs(v.z)});
  return m > 0 ? normalize(Vec3d{v.x / m, v.y / m, v.z / m}) : v;
}
bool parallel(const Vec3d& a, const Vec3d& b) { return length(cross(unit(a), unit(b))) < 1e-6; }

const std::vector<std::string> REPR_NAMES = {"spacefill", "sas", "sticks", "ball-and-stick", "gaussian", "ses"};
const std::vector<std::string> SCHEME_NAMES = {"element", "chain", "residue", "bfactor", "uniform"};
const std::vector<std::string> AOV_NAMES = {"Z", "N", "AO", "albedo", "atom_id"};

std::string absolute_dir(const std::string& dir) {
  std::error_code ec;
  fs::path p = fs::absolute(dir.empty() ? fs::path(".") : fs::path(dir), ec);
  if (ec) throw InputError(dir + ": cannot make an absolute path: " + ec.message());
  std::string s = p.lexically_normal().string();
  if (s.size() > 1 && s.back() == '/') s.pop_back();
  return s;
}

// A file a scene names, relative to the scene's folder unless absolute.
std::string resolve_path(const std::string& path, const std::string& base_dir) {
  const fs::path p(path);
  return (p.is_absolute() ? p : fs::path(base_dir) / p).lexically_normal().string();
}

StructureSource parse_structure(const Node& n, const std::string& base_dir) {
  StructureSource src;
  std::string path;
  if (n.j.is_string()) {
    path = get_nonempty_string(n);
  } else {
    if (!n.j.is_object())
      n.fail("expected a path string or an object {\"path\": ..., \"model\": ...}, got " + describe(n.j));
    check_keys(n, {"path", "model"});
    path = get_nonempty_string(required(n, "path"));
    if (auto c = opt(n, "model")) src.model = int(get_integer(*c, 1, std::numeric_limits<int>::max()));
  }
  src.path = resolve_path(path, base_dir);
  return src;
}

// "trajectory": "traj.xtc" or {"path", "frames", "fit", "unwrap", "smooth"}.
TrajectorySpec parse_trajectory(const Node& n, const std::string& base_dir) {
  TrajectorySpec t;
  std::string path;
  if (n.j.is_string()) {
    path = get_nonempty_string(n);
  } else {
    if (!n.j.is_object()) n.fail("expected a path string or an object {\"path\": ..., \"frames\": ...}, got " + describe(n.j));
    check_keys(n, {"path", "frames", "fit", "unwrap", "smooth"});
    path = get_nonempty_string(required(n, "path"));
    if (auto c = opt(n, "frames")) {
      t.frames = get_nonempty_string(*c);
      try {
        parse_frame_range(t.frames, "frames");
      } catch (const InputError& e) {
        c->fail(e.what());
      }
    }
    if (auto c = opt(n, "fit")) t.fit = get_selection(*c);
    if (auto c = opt(n, "unwrap")) t.unwrap = get_bool(*c);
    if (auto c = opt(n, "smooth")) {
      t.smooth = size_t(get_integer(*c, 1, 1001));
      if (t.smooth % 2 == 0) c->fail("the smoothing window must be an odd number of frames");
    }
  }
  t.path = resolve_path(path, base_dir);
  return t;
}

ColorSpec parse_color(const Node& n) {
  ColorSpec c;
  if (n.j.is_string() && !n.j.get<std::string>().empty() && n.j.get<std::string>()[0] == '#') {
    c.scheme = ColorScheme::Uniform;
    c.uniform = get_color(n);
    return c;
  }
  if (n.j.is_string()) {
    // A scheme name, else a color name (PyMOL/X11) for a uniform color.
    Rgb named;
    const std::string& text = n.j.get<std::string>();
    if (!parse_color_scheme(text, &c.scheme) && named_color_srgb(text, &named)) {
      c.scheme = ColorScheme::Uniform;
      c.uniform = get_color(n);
      return c;
    }
    parse_color_scheme(SCHEME_NAMES[get_choice(n, SCHEME_NAMES, "color scheme or color name")], &c.scheme);
    return c;
  }
  if (!n.j.is_object())
    n.fail("expected a scheme name, an sRGB color \"#rrggbb\" or an object, got " + describe(n.j));
  check_keys(n, {"scheme", "rgb", "low", "high", "min", "max"});
  parse_color_scheme(SCHEME_NAMES[get_choice(required(n, "scheme"), SCHEME_NAMES, "color scheme")],
                     &c.scheme);
  for (const char* key : {"rgb", "low", "high", "min", "max"}) {
    auto k = opt(n, key);
    if (!k) continue;
    bool uniform_key = std::string(key) == "rgb";
    if (uniform_key && c.scheme != ColorScheme::Uniform) k->fail("only used with \"scheme\": \"uniform\"");
    if (!uniform_key && c.scheme != ColorScheme::BFactor) k->fail("only used with \"scheme\": \"bfactor\"");
  }
  if (auto k = opt(n, "rgb")) c.uniform = get_color(*k);
  if (auto k = opt(n, "low")) c.low = get_color(*k);
  if (auto k = opt(n, "high")) c.high = get_color(*k);
  if (auto k = opt(n, "min"); k && !k->j.is_null()) c.bfactor_min = get_number(*k);
  if (auto k = opt(n, "max"); k && !k->j.is_null()) c.bfactor_max = get_number(*k);
  if (std::isfinite(c.bfactor_min) && std::isfinite(c.bfactor_max) && !(c.bfactor_max > c.bfactor_min))
    required(n, "max").fail("must be greater than \"min\" (" + format_number(c.bfactor_min) + "), got " +
                            format_number(c.bfactor_max));
  return c;
}

Representation parse_representation(const Node& n, size_t structure_count, const std::string& base_dir) {
  check_keys(n, {"type", "structure", "selection", "color", "radii", "radius_scale", "probe_radius_A",
                 "stick_radius_A", "ball_scale", "isovalue", "grid_spacing_A", "cutoff_sigmas"});
  Representation r;
  parse_repr_type(REPR_NAMES[get_choice(required(n, "type"), REPR_NAMES, "representation type")], &r.type);
  if (auto c = opt(n, "structure")) {
    r.structure = int(get_integer(*c, 0, std::numeric_limits<int>::max()));
    if (size_t(r.structure) >= structure_count)
      c->fail("no structure " + std::to_string(r.structure) + " (the scene has " +
              std::to_string(structure_count) +
              (structure_count == 1
                   ? " structure, index 0)"
                   : " structures, indices 0.." + std::to_string(structure_count - 1) + ")"));
  }
  if (auto c = opt(n, "selection")) r.selection = get_selection(*c);
  if (auto c = opt(n, "color")) r.color = parse_color(*c);
  if (auto c = opt(n, "radii")) {
    r.radii = get_nonempty_string(*c);
    if (r.radii != "element" && r.radii != "protor" && r.radii != "bondi") r.radii = resolve_path(r.radii, base_dir);
  }
  if (auto c = opt(n, "radius_scale")) r.radius_scale = get_in_range(*c, 0, 10, "", true);
  if (auto c = opt(n, "probe_radius_A")) {
    r.probe_radius_A = get_number(*c);
    if (auto problem = probe_radius_problem(r.probe_radius_A)) c->fail(*problem);
  }
  if (auto c = opt(n, "stick_radius_A")) r.stick_radius_A = get_in_range(*c, 0, 10, "A", true);
  if (auto c = opt(n, "ball_scale")) r.ball_scale = get_in_range(*c, 0, 10, "", true);
  if (auto c = opt(n, "isovalue")) {
    // <= 0: an empty surface, stated when the geometry is built; above 100 no real
    // structure's density reaches it (each atom contributes at most 1).
    r.isovalue = get_number(*c);
    if (r.isovalue > kMaxIsovalue) c->fail("must be at most " + format_number(kMaxIsovalue) + ", got " + describe(c->j));
  }
  if (auto c = opt(n, "grid_spacing_A")) r.grid_spacing_A = get_in_range(*c, 0, 10, "A", true);
  if (auto c = opt(n, "cutoff_sigmas")) {
    r.cutoff_sigmas = get_positive(*c);
    if (r.cutoff_sigmas < 2 || r.cutoff_sigmas > 10) c->fail("must be in [2, 10], got " + describe(c->j));
  }
  return r;
}

CameraSpec parse_camera(const Node& n) {
  check_keys(n, {"projection", "auto_frame", "frame_selection", "view_direction", "eye", "target", "up",
                 "fov_deg", "ortho_height_A", "margin"});
  CameraSpec c;
  if (auto k = opt(n, "projection"))
    c.projection = get_choice(*k, {"perspective", "orthographic"}, "projection") == 0
                       ? Projection::Perspective
                       : Projection::Orthographic;
  auto eye = opt(n, "eye"), target = opt(n, "target");
  if (auto k = opt(n, "auto_frame")) {
    c.auto_frame = get_bool(*k);
    if (c.auto_frame && (eye || target))
      (eye ? *eye : *target)
          .fail("not used when \"auto_frame\" is true (set \"auto_frame\": false to place the camera)");
  } else {
    c.auto_frame = !(eye || target);
  }
  if (auto k = opt(n, "frame_selection")) c.frame_selection = get_selection(*k);
  if (auto k = opt(n, "view_direction")) c.view_direction = get_direction(*k);
  if (eye) c.eye = get_point(*eye);
  if (target) c.target = get_point(*target);
  auto up = opt(n, "up");
  if (up) c.up = get_direction(*up);
  if (auto k = opt(n, "fov_deg")) c.fov_deg = get_in_range(*k, 0.01, 179, "degrees");
  if (auto k = opt(n, "ortho_height_A")) c.ortho_height_A = get_in_range(*k, 0, kMaxCoordinateA, "A", true);
  if (auto k = opt(n, "margin")) c.margin = get_in_range(*k, 0.01, 100);
  const Node up_node = up ? *up : n;
  const std::string up_name = up ? "\"up\"" : "the default \"up\" [0, 1, 0]";
  if (c.auto_frame) {
    if (parallel(c.view_direction, c.up)) up_node.fail(up_name + " is parallel to \"view_direction\"");
  } else {
    if (!(length(c.target - c.eye) > 1e-6 * std::max(length(c.eye), length(c.target))))
      (eye ? *eye : *target).fail("\"eye\" and \"target\" are the same point");
    if (parallel(c.target - c.eye, c.up))
      up_node.fail(up_name + " is parallel to the view direction (target - eye)");
  }
  return c;
}

DirectionalLight parse_light(const Node& n) {
  check_keys(n, {"direction", "space", "color", "intensity"});
  DirectionalLight l;
  if (auto k = opt(n, "direction")) l.direction = get_direction(*k);
  if (auto k = opt(n, "space"))
    l.space =
        get_choice(*k, {"camera", "world"}, "light space") == 0 ? LightSpace::Camera : LightSpace::World;
  if (auto k = opt(n, "color")) l.color = get_color(*k);
  if (auto k = opt(n, "intensity")) l.intensity = get_in_range(*k, 0, 1000);
  return l;
}

AovRequest parse_aovs(const Node& n) {
  expect_array(n);
  AovRequest a{false, false, false, false, false};
  bool* flags[] = {&a.depth, &a.normal, &a.ao, &a.albedo, &a.atom_id};
  for (size_t i = 0; i < n.j.size(); ++i) {
    Node e = element(n, i);
    bool*& flag = flags[get_choice(e, AOV_NAMES, "AOV")];
    if (*flag) e.fail("listed twice");
    *flag = true;
  }
  return a;
}

// ---- writing ---------------------------------------------------------------------

std::string to_hex(const Rgb& c) {
  auto byte = [](float v) {
    double s = linear_to_srgb(v);
    return int(std::lround(std::clamp(std::isnan(s) ? 0.0 : s, 0.0, 1.0) * 255.0));
  };
  char buf[8];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", byte(c.r), byte(c.g), byte(c.b));
  return buf;
}

Json vec_json(const Vec3d& v) { return Json::array({v.x, v.y, v.z}); }

Json color_json(const ColorSpec& c) {
  const ColorSpec defaults;
  Json j;
  j["scheme"] = to_string(c.scheme);
  if (c.scheme == ColorScheme::Uniform && !(c.uniform == defaults.uniform)) j["rgb"] = to_hex(c.uniform);
  if (c.scheme == ColorScheme::BFactor) {
    if (!(c.low == defaults.low)) j["low"] = to_hex(c.low);
    if (!(c.high == defaults.high)) j["high"] = to_hex(c.high);
    j["min"] = std::isfinite(c.bfactor_min) ? Json(c.bfactor_min) : Json(nullptr);
    j["max"] = std::isfinite(c.bfactor_max) ? Json(c.bfactor_max) : Json(nullptr);
  }
  return j;
}

const std::vector<std::string> RT_AO_NAMES = {"object", "screen", "darkening", "none"};

MetricBound parse_bound(const Node& n, const std::string& method, const std::string& metric) {
  expect_object(n);
  check_keys(n, {"min", "max"});
  MetricBound b;
  b.method = method;
  b.metric = metric;
  b.where = n.path;
  auto lo = opt(n, "min"), hi = opt(n, "max");
  if (!lo && !hi) n.fail("a bound needs \"min\", \"max\" or both");
  if (lo) b.min = get_number(*lo);
  if (hi) b.max = get_number(*hi);
  if (lo && hi && !(b.min <= b.max))
    hi->fail("must be at least \"min\" (" + format_number(b.min) + "), got " + describe(hi->j));
  return b;
}

ValidationSpec parse_validation(const Node& n) {
  check_keys(n, {"name", "ao_methods", "reference", "compare", "expect"});
  ValidationSpec v;
  if (auto k = opt(n, "name")) v.name = get_nonempty_string(*k);
  if (auto k = opt(n, "ao_methods")) {
    expect_array(*k);
    if (k->j.empty()) k->fail("at least one AO method is required (leave the key out for all four)");
    v.ao_methods.clear();
    for (size_t i = 0; i < k->j.size(); ++i) {
      Node e = element(*k, i);
      if (e.j.is_string() && e.j.get<std::string>() == "ray")
        e.fail("\"ray\" is the reference's own AO, which every method is compared with; list real-time methods: " +
               quoted_list(RT_AO_NAMES));
      AoMethod m;
      parse_ao_method(RT_AO_NAMES[get_choice(e, RT_AO_NAMES, "real-time AO method")], &m);
      for (AoMethod seen : v.ao_methods)
        if (seen == m) e.fail("listed twice");
      v.ao_methods.push_back(m);
    }
  }
  if (auto c = opt(n, "reference")) {
    check_keys(*c, {"target_error", "max_spp", "ao_rays_per_sample"});
    if (auto k = opt(*c, "target_error")) v.reference.target_error = get_at_least(*k, 0);
    if (auto k = opt(*c, "max_spp")) v.reference.spp = int(get_integer(*k, 1, 1 << 20));
    if (auto k = opt(*c, "ao_rays_per_sample")) v.reference.ao_rays_per_sample = int(get_integer(*k, 1, 4096));
  }
  if (auto c = opt(n, "compare")) {
    check_keys(*c, {"silhouette_band_px", "z_alpha"});
    if (auto k = opt(*c, "silhouette_band_px")) v.silhouette_band_px = int(get_integer(*k, 0, 64));
    if (auto k = opt(*c, "z_alpha")) {
      v.z_alpha = get_number(*k);
      if (!(v.z_alpha > 0 && v.z_alpha < 1)) k->fail("must be in (0, 1), got " + describe(k->j));
    }
  }
  if (auto c = opt(n, "expect")) {
    expect_object(*c);
    std::vector<std::string> groups = {"all"};
    for (AoMethod m : v.ao_methods) groups.push_back(to_string(m));
    check_keys(*c, groups);
    for (const std::string& g : groups) {
      auto group = opt(*c, g);
      if (!group) continue;
      expect_object(*group);
      check_keys(*group, validation_metric_names());
      for (const std::string& metric : validation_metric_names())
        if (auto b = opt(*group, metric)) v.expect.push_back(parse_bound(*b, g, metric));
    }
  }
  return v;
}

}  // namespace

Scene parse_scene_json(const std::string& text, const std::string& file_for_messages,
                       const std::string& base_dir) {
  const Json root = parse_text(text, file_for_messages);
  const Node n{root, "$", file_for_messages};
  check_keys(n, {"structures", "representations", "camera", "lights", "material", "image", "ao", "render", "aovs",
                 "validate", "trajectory"});
  Scene s;
  s.base_dir = absolute_dir(base_dir);

  Node structures = required(n, "structures");
  expect_array(structures);
  if (structures.j.empty()) structures.fail("at least one structure is required");
  for (size_t i = 0; i < structures.j.size(); ++i)
    s.structures.push_back(parse_structure(element(structures, i), s.base_dir));

  if (auto reps = opt(n, "representations")) {
    expect_array(*reps);
    if (reps->j.empty())
      reps->fail("at least one representation is required (leave the key out for the default)");
    for (size_t i = 0; i < reps->j.size(); ++i)
      s.representations.push_back(parse_representation(element(*reps, i), s.structures.size(), s.base_dir));
  } else {
    for (size_t i = 0; i < s.structures.size(); ++i) {
      Representation r;
      r.structure = int(i);
      s.representations.push_back(r);
    }
  }

  if (auto c = opt(n, "trajectory")) {
    if (s.structures.size() != 1) c->fail("a trajectory needs exactly one structure (its topology)");
    s.trajectory = parse_trajectory(*c, s.base_dir);
  }
  if (auto c = opt(n, "camera")) s.camera = parse_camera(*c);
  if (auto c = opt(n, "lights")) {
    expect_array(*c);
    s.lights.clear();
    for (size_t i = 0; i < c->j.size(); ++i) s.lights.push_back(parse_light(element(*c, i)));
  }
  if (auto c = opt(n, "material")) {
    check_keys(*c, {"ambient", "diffuse", "specular", "shininess"});
    if (auto k = opt(*c, "ambient")) s.material.ambient = get_in_range(*k, 0, 100);
    if (auto k = opt(*c, "diffuse")) s.material.diffuse = get_in_range(*k, 0, 100);
    if (auto k = opt(*c, "specular")) s.material.specular = get_in_range(*k, 0, 100);
    if (auto k = opt(*c, "shininess")) s.material.shininess = get_in_range(*k, 0, 10000);
  }
  if (auto c = opt(n, "image")) {
    check_keys(*c, {"width", "height", "background", "png_bits", "dpi"});
    if (auto k = opt(*c, "width")) s.image.width = int(get_integer(*k, 1, MAX_IMAGE_SIZE));
    if (auto k = opt(*c, "height")) s.image.height = int(get_integer(*k, 1, MAX_IMAGE_SIZE));
    if (auto k = opt(*c, "background")) {
      if (k->j.is_string() && k->j.get<std::string>() == "transparent")
        set_transparent_background(&s.image);
      else
        s.image.background = get_color(*k);
    }
    if (auto k = opt(*c, "png_bits")) {
      s.image.png_bits = int(get_integer(*k, 8, 16));
      if (s.image.png_bits != 8 && s.image.png_bits != 16) k->fail("expected 8 or 16, got " + describe(k->j));
    }
    if (auto k = opt(*c, "dpi")) s.image.dpi = get_in_range(*k, 1e-3, 1e6);
  }
  if (auto c = opt(n, "ao")) {
    check_keys(*c, {"method", "max_distance_A", "volume_resolution", "density_scale_g", "ssao_samples",
                    "ssao_radius_A", "ssao_blur_px", "darkening_strength", "darkening_sigma_px"});
    if (auto k = opt(*c, "method")) {
      static const std::vector<std::string> names = {"ray", "object", "screen", "darkening", "none"};
      parse_ao_method(names[get_choice(*k, names, "AO method")], &s.ao.method);
    }
    if (auto k = opt(*c, "max_distance_A"); k && !k->j.is_null())
      s.ao.max_distance_A = get_in_range(*k, 0, kMaxCoordinateA, "A", true);
    // The ranges are what the real-time backend can do (a 512^3 volume is 0.5 GiB of
    // 3D texture; the blur kernel's radius is compiled for 32 pixels).
    if (auto k = opt(*c, "volume_resolution")) s.ao.volume_resolution = int(get_integer(*k, 1, 512));
    if (auto k = opt(*c, "density_scale_g")) s.ao.density_scale_g = get_in_range(*k, 0, 1000);
    if (auto k = opt(*c, "ssao_samples")) s.ao.ssao_samples = int(get_integer(*k, 1, 1024));
    if (auto k = opt(*c, "ssao_radius_A")) s.ao.ssao_radius_A = get_in_range(*k, 0, 1000, "A", true);
    if (auto k = opt(*c, "ssao_blur_px")) s.ao.ssao_blur_px = int(get_integer(*k, 0, 32));
    if (auto k = opt(*c, "darkening_strength")) s.ao.darkening_strength = get_in_range(*k, 0, 100);
    if (auto k = opt(*c, "darkening_sigma_px")) s.ao.darkening_sigma_px = get_in_range(*k, 0, 1000, "px", true);
  }
  if (auto c = opt(n, "render")) {
    check_keys(*c, {"spp", "ao_rays_per_sample", "target_error", "time_budget_s", "seed"});
    if (auto k = opt(*c, "spp")) s.render.spp = int(get_integer(*k, 1, std::numeric_limits<int>::max()));
    if (auto k = opt(*c, "ao_rays_per_sample")) s.render.ao_rays_per_sample = int(get_integer(*k, 1, 4096));
    if (auto k = opt(*c, "target_error")) s.render.target_error = get_in_range(*k, 0, 1);
    if (auto k = opt(*c, "time_budget_s")) s.render.time_budget_s = get_in_range(*k, 0, 1e7, "s");
    if (auto k = opt(*c, "seed")) s.render.seed = get_uint64(*k);
  }
  if (auto c = opt(n, "aovs")) s.aovs = parse_aovs(*c);
  if (auto c = opt(n, "validate")) s.validation = parse_validation(*c);
  return s;
}

Scene load_scene_file(const std::string& path) {
  const std::string text = read_input_file(path, "scene file", InputKind::Text);
  return parse_scene_json(text, path, fs::path(path).parent_path().string());
}

std::string scene_to_json(const Scene& s) {
  Json j;
  j["structures"] = Json::array();
  for (const auto& src : s.structures) j["structures"].push_back({{"path", src.path}, {"model", src.model}});
  if (s.trajectory)
    j["trajectory"] = {{"path", s.trajectory->path},     {"frames", s.trajectory->frames},
                       {"fit", s.trajectory->fit},       {"unwrap", s.trajectory->unwrap},
                       {"smooth", s.trajectory->smooth}};
  j["representations"] = Json::array();
  for (const auto& r : s.representations) {
    j["representations"].push_back({{"type", to_string(r.type)},
                                    {"structure", r.structure},
                                    {"selection", r.selection},
                                    {"color", color_json(r.color)},
                                    {"radius_scale", r.radius_scale},
                                    {"probe_radius_A", r.probe_radius_A},
                                    {"stick_radius_A", r.stick_radius_A},
                                    {"ball_scale", r.ball_scale},
                                    {"isovalue", r.isovalue},
                                    {"grid_spacing_A", r.grid_spacing_A},
                                    {"cutoff_sigmas", r.cutoff_sigmas}});
    // Written only when set, so that scenes without it keep their text (and reference-cache keys).
    if (r.radii != "element") j["representations"].back()["radii"] = r.radii;
  }
  const CameraSpec& c = s.camera;
  Json cam;
  cam["projection"] = c.projection == Projection::Perspective ? "perspective" : "orthographic";
  cam["auto_frame"] = c.auto_frame;
  cam["frame_selection"] = c.frame_selection;
  cam["view_direction"] = vec_json(c.view_direction);
  if (!c.auto_frame) {
    cam["eye"] = vec_json(c.eye);
    cam["target"] = vec_json(c.target);
  }
  cam["up"] = vec_json(c.up);
  cam["fov_deg"] = c.fov_deg;
  cam["ortho_height_A"] = c.ortho_height_A;
  cam["margin"] = c.margin;
  j["camera"] = cam;
  j["lights"] = Json::array();
  for (const auto& l : s.lights) {
    j["lights"].push_back({{"direction", vec_json(l.direction)},
                           {"space", l.space == LightSpace::Camera ? "camera" : "world"},
                           {"color", to_hex(l.color)},
                           {"intensity", l.intensity}});
  }
  j["material"] = {{"ambient", s.material.ambient},
                   {"diffuse", s.material.diffuse},
                   {"specular", s.material.specular},
                   {"shininess", s.material.shininess}};
  j["image"] = {{"width", s.image.width},
                {"height", s.image.height},
                {"background", s.image.transparent ? std::string("transparent") : to_hex(s.image.background)},
                {"png_bits", s.image.png_bits},
                {"dpi", s.image.dpi}};
  j["ao"] = {
      {"method", to_string(s.ao.method)},
      {"max_distance_A", std::isfinite(s.ao.max_distance_A) ? Json(s.ao.max_distance_A) : Json(nullptr)},
      {"volume_resolution", s.ao.volume_resolution},
      {"density_scale_g", s.ao.density_scale_g},
      {"ssao_samples", s.ao.ssao_samples},
      {"ssao_radius_A", s.ao.ssao_radius_A},
      {"ssao_blur_px", s.ao.ssao_blur_px},
      {"darkening_strength", s.ao.darkening_strength},
      {"darkening_sigma_px", s.ao.darkening_sigma_px}};
  j["render"] = {{"spp", s.render.spp},
                 {"ao_rays_per_sample", s.render.ao_rays_per_sample},
                 {"target_error", s.render.target_error},
                 {"time_budget_s", s.render.time_budget_s},
                 {"seed", s.render.seed}};
  Json aovs = Json::array();
  const bool flags[] = {s.aovs.depth, s.aovs.normal, s.aovs.ao, s.aovs.albedo, s.aovs.atom_id};
  for (size_t i = 0; i < AOV_NAMES.size(); ++i)
    if (flags[i]) aovs.push_back(AOV_NAMES[i]);
  j["aovs"] = aovs;
  const ValidationSpec& v = s.validation;
  Json val;
  if (!v.name.empty()) val["name"] = v.name;
  val["ao_methods"] = Json::array();
  for (AoMethod m : v.ao_methods) val["ao_methods"].push_back(to_string(m));
  val["reference"] = {{"target_error", v.reference.target_error},
                      {"max_spp", v.reference.spp},
                      {"ao_rays_per_sample", v.reference.ao_rays_per_sample}};
  val["compare"] = {{"silhouette_band_px", v.silhouette_band_px}, {"z_alpha", v.z_alpha}};
  Json expect = Json::object();
  for (const MetricBound& b : v.expect) {
    Json& bound = expect[b.method][b.metric];
    if (std::isfinite(b.min)) bound["min"] = b.min;
    if (std::isfinite(b.max)) bound["max"] = b.max;
  }
  val["expect"] = expect;
  j["validate"] = val;
  return j.dump(2) + "\n";
}

}  // namespace ocular
