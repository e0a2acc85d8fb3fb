// The JSON scene format (docs/scene-format.md): values, defaults, shorthands, every error
// class with its exact message, path resolution and the scene_to_json round trip.
#include "common/scene/scene_json.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <tuple>

#include "common/base/error.h"
#include "tests/support/test_paths.h"

namespace ocular {
namespace {

Rgb hex(int r, int g, int b) {
  return Rgb(srgb_to_linear(r / 255.0f), srgb_to_linear(g / 255.0f), srgb_to_linear(b / 255.0f));
}

Scene parse(const std::string& text, const std::string& base = "/data/scenes") {
  return parse_scene_json(text, "scene.json", base);
}

// The message of the InputError that parsing `text` throws.
std::string error_of(const std::string& text) {
  try {
    parse(text);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

// A minimal scene with `extra` (a JSON fragment starting with a comma) appended.
std::string with(const std::string& extra) { return R"({"structures": ["a.pdb"])" + extra + "}"; }

// Every field of the scene model as tuples, so that EXPECT_EQ compares (and prints) them
// all; NaN B-factor bounds compare equal, eye/target only count for explicit cameras.
double nan_free(double v) { return std::isnan(v) ? -1e300 : v; }
auto fields(const StructureSource& s) { return std::make_tuple(s.path, s.model); }
auto fields(const Representation& r) {
  return std::make_tuple(r.type, r.structure, r.selection, r.color.scheme, r.color.uniform, r.color.low,
                         r.color.high, nan_free(r.color.bfactor_min), nan_free(r.color.bfactor_max),
                         r.radius_scale, r.probe_radius_A, r.stick_radius_A, r.ball_scale, r.isovalue, r.grid_spacing_A,
                         r.cutoff_sigmas);
}
auto fields(const DirectionalLight& l) { return std::make_tuple(l.direction, l.space, l.color, l.intensity); }
auto fields(const CameraSpec& c) {
  return std::make_tuple(c.projection, c.auto_frame, c.frame_selection, c.view_direction,
                         c.auto_frame ? Vec3d() : c.eye, c.auto_frame ? Vec3d() : c.target, c.up, c.fov_deg,
                         c.ortho_height_A, c.margin);
}
auto fields(const Scene& s) {
  const Material& m = s.material;
  const AovRequest& v = s.aovs;
  return std::make_tuple(m.ambient, m.diffuse, m.specular, m.shininess, s.image.width, s.image.height,
                         s.image.background, s.ao.method, s.ao.max_distance_A, s.render.spp,
                         s.render.target_error, s.render.time_budget_s, s.render.seed, v.depth, v.normal, v.ao,
                         v.albedo, v.atom_id);
}
auto fields(const MetricBound& b) { return std::make_tuple(b.method, b.metric, b.min, b.max); }
auto fields(const ValidationSpec& v) {
  return std::make_tuple(v.name, v.ao_methods, v.reference.target_error, v.reference.spp, v.reference.ao_rays_per_sample,
                         v.silhouette_band_px, v.z_alpha);
}
template <typename T>
void expect_same_items(const std::vector<T>& a, const std::vector<T>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) EXPECT_EQ(fields(a[i]), fields(b[i])) << "item " << i;
}

void expect_same_scene(const Scene& a, const Scene& b) {
  expect_same_items(a.structures, b.structures);
  expect_same_items(a.representations, b.representations);
  EXPECT_EQ(fields(a.camera), fields(b.camera));
  expect_same_items(a.lights, b.lights);
  EXPECT_EQ(fields(a), fields(b));
  EXPECT_EQ(fields(a.validation), fields(b.validation));
  expect_same_items(a.validation.expect, b.validation.expect);
}

const char* FULL = R"({
  "structures": [{"path": "structures/1crn.pdb", "model": 2}, "/abs/other.cif"],
  "representations": [
    {"type": "sas", "structure": 1, "selection": "protein and not hydrogen",
     "color": {"scheme": "bfactor", "low": "#0000ff", "high": "#ff0000", "min": 5, "max": 60},
     "radius_scale": 0.9, "probe_radius_A": 1.2, "stick_radius_A": 0.3, "ball_scale": 0.4},
    {"type": "ball-and-stick", "color": {"scheme": "uniform", "rgb": "#cccccc"}}
  ],
  "camera": {"projection": "orthographic", "auto_frame": false, "eye": [1, 2, 30], "target": [1, 2, 3],
             "up": [0, 0.5, 0], "fov_deg": 45, "ortho_height_A": 40, "margin": 1.2,
             "frame_selection": "chain A", "view_direction": [1, 0, 0]},
  "lights": [{"direction": [0, 0, 1], "space": "world", "color": "#ff8800", "intensity": 0.5},
             {"direction": [-1, 1, 1]}],
  "material": {"ambient": 0.2, "diffuse": 0.7, "specular": 0.1, "shininess": 20},
  "image": {"width": 640, "height": 480, "background": "#000000"},
  "ao": {"method": "none", "max_distance_A": 12.5},
  "render": {"spp": 16, "target_error": 0.01, "time_budget_s": 2.5, "seed": 18446744073709551615},
  "aovs": ["Z", "atom_id"]
})";

TEST(SceneJson, FullExampleParsesToTheExpectedValues) {
  Scene s = parse(FULL);
  EXPECT_EQ(s.base_dir, "/data/scenes");
  ASSERT_EQ(s.structures.size(), 2u);
  EXPECT_EQ(s.structures[0].path, "/data/scenes/structures/1crn.pdb");
  EXPECT_EQ(s.structures[0].model, 2);
  EXPECT_EQ(s.structures[0].data, nullptr);
  EXPECT_EQ(s.structures[1].path, "/abs/other.cif");
  EXPECT_EQ(s.structures[1].model, 1);
  ASSERT_EQ(s.representations.size(), 2u);
  const Representation& r = s.representations[0];
  EXPECT_EQ(r.type, ReprType::Sas);
  EXPECT_EQ(r.structure, 1);
  EXPECT_EQ(r.selection, "protein and not hydrogen");
  EXPECT_EQ(r.color.scheme, ColorScheme::BFactor);
  EXPECT_EQ(r.color.low, Rgb(0, 0, 1));
  EXPECT_EQ(r.color.high, Rgb(1, 0, 0));
  EXPECT_EQ(r.color.bfactor_min, 5);
  EXPECT_EQ(r.color.bfactor_max, 60);
  EXPECT_EQ(r.radius_scale, 0.9);
  EXPECT_EQ(r.probe_radius_A, 1.2);
  EXPECT_EQ(r.stick_radius_A, 0.3);
  EXPECT_EQ(r.ball_scale, 0.4);
  EXPECT_EQ(s.representations[1].type, ReprType::BallAndStick);
  EXPECT_EQ(s.representations[1].structure, 0);
  EXPECT_EQ(s.representations[1].color.scheme, ColorScheme::Uniform);
  EXPECT_EQ(s.representations[1].color.uniform, hex(0xcc, 0xcc, 0xcc));
  EXPECT_FLOAT_EQ(s.representations[1].color.uniform.r, 0.6038274f);
  EXPECT_EQ(s.camera.projection, Projection::Orthographic);
  EXPECT_FALSE(s.camera.auto_frame);
  EXPECT_EQ(s.camera.eye, Vec3d(1, 2, 30));
  EXPECT_EQ(s.camera.target, Vec3d(1, 2, 3));
  EXPECT_EQ(s.camera.up, Vec3d(0, 0.5, 0));
  EXPECT_EQ(s.camera.fov_deg, 45);
  EXPECT_EQ(s.camera.ortho_height_A, 40);
  EXPECT_EQ(s.camera.margin, 1.2);
  EXPECT_EQ(s.camera.frame_selection, "chain A");
  EXPECT_EQ(s.camera.view_direction, Vec3d(1, 0, 0));
  ASSERT_EQ(s.lights.size(), 2u);
  EXPECT_EQ(s.lights[0].direction, Vec3d(0, 0, 1));
  EXPECT_EQ(s.lights[0].space, LightSpace::World);
  EXPECT_EQ(s.lights[0].color, hex(0xff, 0x88, 0x00));
  EXPECT_EQ(s.lights[0].intensity, 0.5);
  EXPECT_EQ(s.lights[1].space, LightSpace::Camera);
  EXPECT_EQ(s.lights[1].color, Rgb(1, 1, 1));
  EXPECT_EQ(s.material.ambient, 0.2);
  EXPECT_EQ(s.material.diffuse, 0.7);
  EXPECT_EQ(s.material.specular, 0.1);
  EXPECT_EQ(s.material.shininess, 20);
  EXPECT_EQ(s.image.width, 640);
  EXPECT_EQ(s.image.height, 480);
  EXPECT_EQ(s.image.background, Rgb(0, 0, 0));
  EXPECT_EQ(s.ao.method, AoMethod::None);
  EXPECT_EQ(s.ao.max_distance_A, 12.5);
  EXPECT_EQ(s.render.spp, 16);
  EXPECT_EQ(s.render.target_error, 0.01);
  EXPECT_EQ(s.render.time_budget_s, 2.5);
  EXPECT_EQ(s.render.seed, 18446744073709551615ull);
  EXPECT_TRUE(s.aovs.depth);
  EXPECT_FALSE(s.aovs.normal);
  EXPECT_FALSE(s.aovs.ao);
  EXPECT_FALSE(s.aovs.albedo);
  EXPECT_TRUE(s.aovs.atom_id);
}

TEST(SceneJson, DefaultsMatchTheSceneModel) {
  Scene s = parse(R"({"structures": ["a.pdb", "b.pdb"]})");
  Scene expected;
  expected.structures.resize(2);
  expected.structures[0].path = "/data/scenes/a.pdb";
  expected.structures[1].path = "/data/scenes/b.pdb";
  expected.representations.resize(2);  // one default representation per structure
  expected.representations[1].structure = 1;
  expect_same_scene(s, expected);
  EXPECT_TRUE(s.camera.auto_frame);
  EXPECT_TRUE(std::isinf(s.ao.max_distance_A));
  EXPECT_TRUE(std::isnan(s.representations[0].color.bfactor_min));
  EXPECT_EQ(s.lights.size(), 1u);
  // Explicit null means unbounded AO; an empty light list means no lights.
  Scene t = parse(with(R"(, "ao": {"max_distance_A": null}, "lights": [], "aovs": [])"));
  EXPECT_TRUE(std::isinf(t.ao.max_distance_A));
  EXPECT_TRUE(t.lights.empty());
  EXPECT_FALSE(t.aovs.depth || t.aovs.normal || t.aovs.ao || t.aovs.albedo || t.aovs.atom_id);
  // An integral float is an integer.
  EXPECT_EQ(parse(with(R"(, "image": {"width": 800.0})")).image.width, 800);
}

TEST(SceneJson, StringShorthands) {
  Scene s = parse(with(R"(, "representations": [
      {"type": "spacefill", "color": "chain"},
      {"type": "sticks", "color": "#ff8800"},
      {"type": "sas", "color": "uniform"},
      {"type": "spacefill", "color": "residue"}])"));
  EXPECT_EQ(s.structures[0].path, "/data/scenes/a.pdb");
  EXPECT_EQ(s.structures[0].model, 1);
  EXPECT_EQ(s.representations[0].color.scheme, ColorScheme::Chain);
  EXPECT_EQ(s.representations[1].color.scheme, ColorScheme::Uniform);
  EXPECT_EQ(s.representations[1].color.uniform, hex(0xff, 0x88, 0x00));
  EXPECT_EQ(s.representations[2].color.scheme, ColorScheme::Uniform);
  EXPECT_EQ(s.representations[2].color.uniform, ColorSpec().uniform);
  EXPECT_EQ(s.representations[3].color.scheme, ColorScheme::ResidueIndex);
  // Giving eye or target without auto_frame implies auto_frame false.
  EXPECT_FALSE(parse(with(R"(, "camera": {"eye": [0, 0, 50]})")).camera.auto_frame);
  EXPECT_FALSE(parse(with(R"(, "camera": {"target": [0, 0, 5]})")).camera.auto_frame);
  EXPECT_TRUE(parse(with(R"(, "camera": {"fov_deg": 20})")).camera.auto_frame);
}

TEST(SceneJson, UnknownKeysSuggestTheNearestKnownKey) {
  EXPECT_EQ(error_of(with(
                R"(, "representations": [{"type": "spacefill"}, {"type": "sticks", "colour": "chain"}])")),
            "scene.json: $.representations[1].colour: unknown key (did you mean \"color\"?)");
  EXPECT_EQ(error_of(with(R"(, "image": {"widht": 10})")),
            "scene.json: $.image.widht: unknown key (did you mean \"width\"?)");
  EXPECT_EQ(error_of(with(R"(, "camera": {"fov": 10})")),
            "scene.json: $.camera.fov: unknown key (did you mean \"fov_deg\"?)");
  EXPECT_EQ(error_of(with(R"(, "ao": {"max_distance": 10})")),
            "scene.json: $.ao.max_distance: unknown key (did you mean \"max_distance_A\"?)");
  EXPECT_EQ(error_of(with(R"(, "material": {"Ambient": 1})")),
            "scene.json: $.material.Ambient: unknown key (did you mean \"ambient\"?)");
  EXPECT_EQ(error_of(with(R"(, "zzzzzz": 1)")),
            "scene.json: $.zzzzzz: unknown key (known keys: \"structures\", \"representations\", \"camera\", "
            "\"lights\", \"material\", \"image\", \"ao\", \"render\", \"aovs\", \"validate\", \"trajectory\")");
  EXPECT_EQ(error_of(with(R"(, "render": {"my key": 1})")),
            "scene.json: $.render[\"my key\"]: unknown key (known keys: \"spp\", \"ao_rays_per_sample\", \"target_error\", "
            "\"time_budget_s\", \"seed\")");
  EXPECT_EQ(error_of(R"({"structures": [{"path": "a.pdb", "modle": 1}]})"),
            "scene.json: $.structures[0].modle: unknown key (did you mean \"model\"?)");
}

TEST(SceneJson, WrongTypes) {
  EXPECT_EQ(error_of(with(R"(, "image": {"width": "800"})")),
            "scene.json: $.image.width: expected an integer, got \"800\"");
  EXPECT_EQ(error_of(with(R"(, "image": {"height": 2.5})")),
            "scene.json: $.image.height: expected an integer, got 2.5");
  EXPECT_EQ(error_of(with(R"(, "material": {"ambient": true})")),
            "scene.json: $.material.ambient: expected a number, got true");
  EXPECT_EQ(error_of(with(R"(, "camera": {"auto_frame": 1})")),
            "scene.json: $.camera.auto_frame: expected true or false, got 1");
  EXPECT_EQ(error_of(with(R"(, "camera": {"eye": [1, 2]})")),
            "scene.json: $.camera.eye: expected an array of 3 numbers, got [1,2]");
  EXPECT_EQ(error_of(with(R"(, "image": [])")), "scene.json: $.image: expected an object, got []");
  EXPECT_EQ(error_of(with(R"(, "lights": {"direction": [0, 0, 1]})")),
            "scene.json: $.lights: expected an array, got an object of 1 key");
  EXPECT_EQ(error_of(with(R"(, "image": {"background": "#ff880"})")),
            "scene.json: $.image.background: expected an sRGB color \"#rrggbb\", got \"#ff880\"");
  EXPECT_EQ(error_of(with(R"(, "image": {"background": 16777215})")),
            "scene.json: $.image.background: expected an sRGB color \"#rrggbb\" or a color name, got 16777215");
  EXPECT_EQ(error_of(with(R"(, "representations": [{"type": "sas", "selection": 3}])")),
            "scene.json: $.representations[0].selection: expected a string, got 3");
  EXPECT_EQ(error_of(R"({"structures": [7]})"),
            "scene.json: $.structures[0]: expected a path string or an object {\"path\": ..., \"model\": "
            "...}, got 7");
  EXPECT_EQ(error_of(R"([1])"), "scene.json: $: expected an object, got [1]");
  EXPECT_EQ(error_of(with(R"(, "render": {"seed": -1})")), "scene.json: $.render.seed: must be >= 0, got -1");
}

TEST(SceneJson, OutOfRangeValues) {
  EXPECT_EQ(error_of(with(R"(, "image": {"width": 0})")),
            "scene.json: $.image.width: must be an integer in 1..16384, got 0");
  EXPECT_EQ(error_of(with(R"(, "image": {"height": 16385})")),
            "scene.json: $.image.height: must be an integer in 1..16384, got 16385");
  EXPECT_EQ(error_of(with(R"(, "image": {"width": -3})")),
            "scene.json: $.image.width: must be an integer in 1..16384, got -3");
  EXPECT_EQ(error_of(with(R"(, "representations": [{"type": "sas", "probe_radius_A": -1.4}])")),
            "scene.json: $.representations[0].probe_radius_A: must be between 0 and 100 A, got -1.4");
  EXPECT_EQ(error_of(with(R"(, "representations": [{"type": "spacefill", "radius_scale": 0}])")),
            "scene.json: $.representations[0].radius_scale: must be in (0, 10], got 0");
  EXPECT_EQ(error_of(with(R"(, "representations": [{"type": "sticks", "stick_radius_A": -0.2}])")),
            "scene.json: $.representations[0].stick_radius_A: must be in (0, 10] A, got -0.2");
  EXPECT_EQ(error_of(with(R"(, "render": {"spp": 0})")),
            "scene.json: $.render.spp: must be an integer in 1..2147483647, got 0");
  EXPECT_EQ(error_of(with(R"(, "render": {"target_error": -0.5})")),
            "scene.json: $.render.target_error: must be in [0, 1], got -0.5");
  EXPECT_EQ(error_of(with(R"(, "camera": {"fov_deg": 180})")),
            "scene.json: $.camera.fov_deg: must be in [0.01, 179] degrees, got 180");
  EXPECT_EQ(error_of(with(R"(, "camera": {"fov_deg": 0})")),
            "scene.json: $.camera.fov_deg: must be in [0.01, 179] degrees, got 0");
  EXPECT_EQ(error_of(with(R"(, "ao": {"max_distance_A": 0})")),
            "scene.json: $.ao.max_distance_A: must be in (0, 1000000000] A, got 0");
  EXPECT_EQ(error_of(with(R"(, "lights": [{"direction": [0, 0, 0]}])")),
            "scene.json: $.lights[0].direction: must not be the zero vector");
  EXPECT_EQ(error_of(R"({"structures": [{"path": "a.pdb", "model": 0}]})"),
            "scene.json: $.structures[0].model: must be an integer in 1..2147483647, got 0");
  EXPECT_EQ(error_of(R"({"structures": []})"),
            "scene.json: $.structures: at least one structure is required");
  EXPECT_EQ(error_of(R"({"image": {}})"), "scene.json: $: missing required key \"structures\"");
  EXPECT_EQ(error_of(with(R"(, "representations": [{"selection": "all"}])")),
            "scene.json: $.representations[0]: missing required key \"type\"");
  EXPECT_EQ(
      error_of(with(
          R"(, "representations": [{"type": "sas", "color": {"scheme": "bfactor", "min": 9, "max": 2}}])")),
      "scene.json: $.representations[0].color.max: must be greater than \"min\" (9), got 2");
  // JSON has no NaN (see MalformedJsonGivesLineAndColumn); no infinity either.
  EXPECT_EQ(error_of(with(R"(, "material": {"ambient": 1e999})")),
            "scene.json:1:51: malformed JSON: number overflow parsing '1e999'");
}

TEST(SceneJson, UnknownNamesListTheValidOnes) {
  EXPECT_EQ(error_of(with(R"(, "representations": [{"type": "spacefil"}])")),
            "scene.json: $.representations[0].type: unknown representation type \"spacefil\" (did you mean "
            "\"spacefill\"?); valid: \"spacefill\", \"sas\", \"sticks\", \"ball-and-stick\", \"gaussian\", \"ses\"");
  EXPECT_EQ(
      error_of(with(R"(, "representations": [{"type": "cartoon"}])")),
      "scene.json: $.representations[0].type: unknown representation type \"cartoon\"; valid: \"spacefill\", "
      "\"sas\", \"sticks\", \"ball-and-stick\", \"gaussian\", \"ses\"");
  EXPECT_EQ(error_of(with(R"(, "representations": [{"type": "sas", "color": "chian"}])")),
            "scene.json: $.representations[0].color: unknown color scheme or color name \"chian\" (did you mean "
            "\"chain\"?); valid: "
            "\"element\", \"chain\", \"residue\", \"bfactor\", \"uniform\"");
  EXPECT_EQ(
      error_of(with(R"(, "representations": [{"type": "sas", "color": {"scheme": "rainbow"}}])")),
      "scene.json: $.representations[0].color.scheme: unknown color scheme \"rainbow\"; valid: \"element\", "
      "\"chain\", \"residue\", \"bfactor\", \"uniform\"");
  EXPECT_EQ(
      error_of(with(
          R"(, "representations": [{"type": "sas", "color": {"scheme": "element", "rgb": "#ffffff"}}])")),
      "scene.json: $.representations[0].color.rgb: only used with \"scheme\": \"uniform\"");
  EXPECT_EQ(
      error_of(with(
          R"(, "representations": [{"type": "sas", "color": {"scheme": "uniform", "low": "#ffffff"}}])")),
      "scene.json: $.representations[0].color.low: only used with \"scheme\": \"bfactor\"");
  EXPECT_EQ(error_of(with(R"(, "camera": {"projection": "ortho"})")),
            "scene.json: $.camera.projection: unknown projection \"ortho\" (did you mean \"orthographic\"?); "
            "valid: "
            "\"perspective\", \"orthographic\"");
  EXPECT_EQ(error_of(with(R"(, "ao": {"method": "ssao"})")),
            "scene.json: $.ao.method: unknown AO method \"ssao\"; valid: \"ray\", \"object\", \"screen\", \"darkening\", \"none\"");
  EXPECT_EQ(error_of(with(R"(, "lights": [{"space": "view"}])")),
            "scene.json: $.lights[0].space: unknown light space \"view\"; valid: \"camera\", \"world\"");
  EXPECT_EQ(error_of(with(R"(, "aovs": ["Z", "z"])")),
            "scene.json: $.aovs[1]: unknown AOV \"z\" (did you mean \"Z\"?); valid: \"Z\", \"N\", \"AO\", "
            "\"albedo\", \"atom_id\"");
  EXPECT_EQ(error_of(with(R"(, "aovs": ["AO", "AO"])")), "scene.json: $.aovs[1]: listed twice");
}

TEST(SceneJson, StructureIndexMustExist) {
  EXPECT_EQ(
      error_of(with(R"(, "representations": [{"type": "sas"}, {"type": "sas", "structure": 1}])")),
      "scene.json: $.representations[1].structure: no structure 1 (the scene has 1 structure, index 0)");
  EXPECT_EQ(
      error_of(R"({"structures": ["a.pdb", "b.pdb"], "representations": [{"type": "sas", "structure": 5}]})"),
      "scene.json: $.representations[0].structure: no structure 5 (the scene has 2 structures, indices "
      "0..1)");
  EXPECT_EQ(error_of(with(R"(, "representations": [{"type": "sas", "structure": -1}])")),
            "scene.json: $.representations[0].structure: must be an integer in 0..2147483647, got -1");
}

TEST(SceneJson, DegenerateCameras) {
  EXPECT_EQ(error_of(with(R"(, "camera": {"eye": [1, 2, 3], "target": [1, 2, 3]})")),
            "scene.json: $.camera.eye: \"eye\" and \"target\" are the same point");
  EXPECT_EQ(error_of(with(R"(, "camera": {"eye": [0, 10, 0], "target": [0, 0, 0], "up": [0, 2, 0]})")),
            "scene.json: $.camera.up: \"up\" is parallel to the view direction (target - eye)");
  EXPECT_EQ(
      error_of(with(R"(, "camera": {"eye": [0, 10, 0]})")),
      "scene.json: $.camera: the default \"up\" [0, 1, 0] is parallel to the view direction (target - eye)");
  EXPECT_EQ(error_of(with(R"(, "camera": {"view_direction": [0, -1, 0]})")),
            "scene.json: $.camera: the default \"up\" [0, 1, 0] is parallel to \"view_direction\"");
  EXPECT_EQ(error_of(with(R"(, "camera": {"auto_frame": true, "eye": [0, 0, 9]})")),
            "scene.json: $.camera.eye: not used when \"auto_frame\" is true (set \"auto_frame\": false to "
            "place the camera)");
  EXPECT_EQ(error_of(with(R"(, "camera": {"up": [0, 0, 0]})")),
            "scene.json: $.camera.up: must not be the zero vector");
}

TEST(SceneJson, MalformedJsonGivesLineAndColumn) {
  const std::string text = "{\n  \"structures\": [\"a.pdb\"],\n  \"image\": {\"width\": 80,}\n}";
  std::string e = error_of(text);
  EXPECT_EQ(e, "scene.json:3:25: malformed JSON: syntax error while parsing object key - unexpected '}'; "
               "expected string literal");
  EXPECT_EQ(e.find("[json.exception"), std::string::npos) << e;
  EXPECT_EQ(error_of("").rfind("scene.json:1:1: malformed JSON: ", 0), 0u);
  EXPECT_EQ(error_of("{\"structures\": [\"a.pdb\"]} x").rfind("scene.json:1:27: malformed JSON: ", 0), 0u);
  EXPECT_EQ(error_of("{\n\"structures\": [\n\"a.pdb\"\n").rfind("scene.json:4:1: malformed JSON: ", 0), 0u)
      << error_of("{\n\"structures\": [\n\"a.pdb\"\n");
  EXPECT_EQ(error_of(with(R"(, "ao": {"method": NaN})")).rfind("scene.json:1:44: malformed JSON: ", 0), 0u)
      << error_of(with(R"(, "ao": {"method": NaN})"));
  // Columns count characters, not bytes.
  EXPECT_EQ(error_of("{\"structures\": [\"\xc3\xa5\", x]}").rfind("scene.json:1:22: malformed JSON: ", 0),
            0u);
  EXPECT_EQ(error_of(with(R"(, "image": {"width": 8, "width": 9})")),
            "scene.json: $.image.width: duplicate key");
  EXPECT_EQ(error_of(R"({"structures": ["a.pdb", {"path": "b", "path": "c"}]})"),
            "scene.json: $.structures[1].path: duplicate key");
}

TEST(SceneJson, RelativePathsResolveAgainstTheSceneFolder) {
  EXPECT_EQ(parse(R"({"structures": ["../pdb/./x.pdb"]})", "/data/scenes/").structures[0].path,
            "/data/pdb/x.pdb");
  EXPECT_EQ(parse(R"({"structures": ["/abs/x.pdb"]})").structures[0].path, "/abs/x.pdb");
  Scene rel = parse(R"({"structures": ["x.pdb"]})", "");
  EXPECT_EQ(rel.base_dir, std::filesystem::current_path().string());
  EXPECT_EQ(rel.structures[0].path, (std::filesystem::current_path() / "x.pdb").string());

  std::string dir = test::make_temp_dir("scene_json");
  std::filesystem::create_directories(dir + "/sub");
  test::write_file(dir + "/sub/s.json", R"({"structures": ["../m.pdb", {"path": "n.cif", "model": 3}]})");
  Scene s = load_scene_file(dir + "/sub/s.json");
  EXPECT_EQ(s.base_dir, dir + "/sub");
  EXPECT_EQ(s.structures[0].path, dir + "/m.pdb");
  EXPECT_EQ(s.structures[1].path, dir + "/sub/n.cif");
  EXPECT_EQ(s.structures[1].model, 3);
  test::write_file(dir + "/bad.json", "{\"structures\": [\"a\"], \"image\": {\"width\": 0}}");
  try {
    load_scene_file(dir + "/bad.json");
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), dir + "/bad.json: $.image.width: must be an integer in 1..16384, got 0");
  }
  try {
    load_scene_file(dir + "/missing.json");
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              dir + "/missing.json: no such file");
  }
  std::filesystem::remove_all(dir);
}

TEST(SceneJson, ExampleScenesParse) {
  Scene a = load_scene_file(test::scenes_dir() + "/crambin_spacefill.json");
  ASSERT_EQ(a.structures.size(), 1u);
  EXPECT_TRUE(test::file_exists(a.structures[0].path)) << a.structures[0].path;
  EXPECT_EQ(a.representations.at(0).type, ReprType::Spacefill);
  EXPECT_EQ(a.representations[0].color.scheme, ColorScheme::Element);
  EXPECT_EQ(a.ao.method, AoMethod::Ray);
  Scene b = load_scene_file(test::scenes_dir() + "/crambin_ball_and_stick.json");
  EXPECT_TRUE(test::file_exists(b.structures.at(0).path)) << b.structures[0].path;
  EXPECT_EQ(b.representations.at(0).type, ReprType::BallAndStick);
  EXPECT_EQ(b.representations[0].color.scheme, ColorScheme::ResidueIndex);
  EXPECT_EQ(b.camera.projection, Projection::Orthographic);
}

// Every ```json block of docs/scene-format.md parses: complete scenes as they are,
// fragments ("key": value) next to a structure.
TEST(SceneJson, DocumentedExamplesParse) {
  std::ifstream in(test::source_dir() + "/docs/scene-format.md");
  ASSERT_TRUE(in);
  std::stringstream doc;
  doc << in.rdbuf();
  const std::string text = doc.str();
  int blocks = 0;
  for (size_t at = text.find("```json\n"); at != std::string::npos; at = text.find("```json\n", at)) {
    at += 8;
    const size_t end = text.find("```", at);
    ASSERT_NE(end, std::string::npos);
    const std::string block = text.substr(at, end - at);
    const std::string scene = block[0] == '{'                       ? block
                              : block.rfind("\"structures\"", 0) == 0 ? "{" + block + "}"
                                                                      : with(", " + block);
    EXPECT_NO_THROW(parse(scene)) << error_of(scene) << "\n" << block;
    ++blocks;
    at = end + 3;
  }
  EXPECT_GE(blocks, 12);
}

TEST(SceneJson, RoundTrip) {
  for (const std::string& text :
       {std::string(FULL), std::string(R"({"structures": ["a.pdb"]})"),
        with(R"(, "validate": {"name": "v", "ao_methods": ["screen", "none"], "reference": {"max_spp": 7},
                 "expect": {"all": {"coverage_iou": {"min": 0.5}},
                            "screen": {"ao_mae": {"max": 0.25}, "ao_bias": {"min": -0.1, "max": 0.1}}}})"),
        with(R"(, "camera": {"auto_frame": true, "view_direction": [1, 1, 0], "up": [0, 0, 1]},
                 "representations": [{"type": "sas", "color": {"scheme": "bfactor", "min": 3}}],
                 "ao": {"max_distance_A": null})")}) {
    Scene s = parse(text);
    std::string json = scene_to_json(s);
    Scene t = parse(json, "/elsewhere");
    SCOPED_TRACE(json);
    expect_same_scene(s, t);
    EXPECT_EQ(scene_to_json(t), json);
  }
  // A programmatic scene with non-default values everywhere the format can carry them.
  Scene s;
  s.structures.resize(1);
  s.structures[0].path = "/x/y.pdb";
  s.structures[0].model = 4;
  Representation r;
  r.type = ReprType::Sticks;
  r.color.scheme = ColorScheme::Uniform;
  r.color.uniform = hex(12, 200, 255);
  r.selection = "resname HOH";
  r.stick_radius_A = 0.123456789;
  s.representations = {r};
  s.camera.auto_frame = false;
  s.camera.eye = {1e5, -2.5, 1.0 / 3.0};
  s.render.seed = 12345678901234567ull;
  s.ao.max_distance_A = 7.25;
  s.aovs.normal = false;
  expect_same_scene(s, parse(scene_to_json(s)));
  // Every 8-bit sRGB value survives the linear round trip.
  Scene c = s;
  for (int k = 0; k < 256; ++k) {
    c.image.background = hex(k, 255 - k, k / 2);
    ASSERT_EQ(parse(scene_to_json(c)).image.background, c.image.background) << k;
  }
}

TEST(Color, SrgbTransferAndHex) {
  EXPECT_EQ(srgb_to_linear(0.0f), 0.0f);
  EXPECT_EQ(srgb_to_linear(1.0f), 1.0f);
  EXPECT_FLOAT_EQ(srgb_to_linear(0.04045f), 0.04045f / 12.92f);
  EXPECT_NEAR(srgb_to_linear(0.5f), 0.2140411, 1e-6);
  EXPECT_NEAR(linear_to_srgb(0.2140411f), 0.5, 1e-6);
  EXPECT_FLOAT_EQ(linear_to_srgb(0.001f), 0.01292f);
  for (int k = 0; k <= 255; ++k) EXPECT_NEAR(linear_to_srgb(srgb_to_linear(k / 255.0f)), k / 255.0, 1e-6);
  EXPECT_EQ(parse_hex_color("#FFffFF", "here"), Rgb(1, 1, 1));
  EXPECT_EQ(parse_hex_color("#ff0000", "here"), Rgb(1, 0, 0));
  for (const char* bad : {"ff0000", "#ff00", "#ff00000", "#gg0000", "", "#ff 000"}) {
    try {
      parse_hex_color(bad, "x.json: $.c");
      ADD_FAILURE() << bad;
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()),
                std::string("x.json: $.c: expected an sRGB color \"#rrggbb\", got \"") + bad + "\"");
    }
  }
}

TEST(SceneNames, RoundTrip) {
  for (ReprType t : {ReprType::Spacefill, ReprType::Sas, ReprType::Sticks, ReprType::BallAndStick}) {
    ReprType u = ReprType::Spacefill;
    EXPECT_TRUE(parse_repr_type(to_string(t), &u));
    EXPECT_EQ(u, t);
  }
  for (ColorScheme c : {ColorScheme::Element, ColorScheme::Chain, ColorScheme::ResidueIndex,
                        ColorScheme::BFactor, ColorScheme::Uniform}) {
    ColorScheme d = ColorScheme::Element;
    EXPECT_TRUE(parse_color_scheme(to_string(c), &d));
    EXPECT_EQ(d, c);
  }
  EXPECT_STREQ(to_string(ReprType::BallAndStick), "ball-and-stick");
  EXPECT_STREQ(to_string(ColorScheme::ResidueIndex), "residue");
  EXPECT_FALSE(parse_repr_type("Spacefill", nullptr));
  EXPECT_FALSE(parse_color_scheme("", nullptr));
}

}  // namespace
}  // namespace ocular

namespace ocular {
namespace {

TEST(SceneJsonValidate, DefaultsWhenLeftOut) {
  const ValidationSpec v = parse(with("")).validation;
  EXPECT_EQ(v.name, "");
  EXPECT_EQ(v.ao_methods,
            (std::vector<AoMethod>{AoMethod::Object, AoMethod::Screen, AoMethod::Darkening, AoMethod::None}));
  EXPECT_EQ(v.reference.target_error, 0.02);
  EXPECT_EQ(v.reference.spp, 1024);
  EXPECT_EQ(v.reference.ao_rays_per_sample, 8);
  EXPECT_EQ(v.silhouette_band_px, 1);
  EXPECT_EQ(v.z_alpha, 0.01);
  EXPECT_TRUE(v.expect.empty());
}

TEST(SceneJsonValidate, Values) {
  const ValidationSpec v = parse(with(R"(, "validate": {
      "name": "n1", "ao_methods": ["darkening", "object"],
      "reference": {"target_error": 0.005, "max_spp": 4096, "ao_rays_per_sample": 2},
      "compare": {"silhouette_band_px": 0, "z_alpha": 0.05},
      "expect": {"all": {"depth_mae_A": {"max": 0.001}}, "object": {"ao_pearson": {"min": 0.8, "max": 1}}}})"))
                                .validation;
  EXPECT_EQ(v.name, "n1");
  EXPECT_EQ(v.ao_methods, (std::vector<AoMethod>{AoMethod::Darkening, AoMethod::Object}));
  EXPECT_EQ(v.reference.target_error, 0.005);
  EXPECT_EQ(v.reference.spp, 4096);
  EXPECT_EQ(v.reference.ao_rays_per_sample, 2);
  EXPECT_EQ(v.silhouette_band_px, 0);
  EXPECT_EQ(v.z_alpha, 0.05);
  ASSERT_EQ(v.expect.size(), 2u);
  EXPECT_EQ(v.expect[0].method, "all");
  EXPECT_EQ(v.expect[0].metric, "depth_mae_A");
  EXPECT_EQ(v.expect[0].min, -HUGE_VAL);
  EXPECT_EQ(v.expect[0].max, 0.001);
  EXPECT_EQ(v.expect[0].where, "$.validate.expect.all.depth_mae_A");
  EXPECT_EQ(v.expect[1].method, "object");
  EXPECT_EQ(v.expect[1].metric, "ao_pearson");
  EXPECT_EQ(v.expect[1].min, 0.8);
  EXPECT_EQ(v.expect[1].max, 1.0);
}

TEST(SceneJsonValidate, Errors) {
  auto err = [](const std::string& block) { return error_of(with(R"(, "validate": )" + block)); };
  EXPECT_EQ(err(R"({"ao_methods": ["ray"]})"),
            "scene.json: $.validate.ao_methods[0]: \"ray\" is the reference's own AO, which every method is "
            "compared with; list real-time methods: \"object\", \"screen\", \"darkening\", \"none\"");
  EXPECT_NE(err(R"({"ao_methods": ["objekt"]})").find("did you mean \"object\""), std::string::npos);
  EXPECT_EQ(err(R"({"ao_methods": ["none", "none"]})"), "scene.json: $.validate.ao_methods[1]: listed twice");
  EXPECT_NE(err(R"({"ao_methods": []})").find("at least one AO method"), std::string::npos);
  EXPECT_NE(err(R"({"expect": {"all": {"ao_mea": {"max": 1}}}})").find("did you mean \"ao_mae\""), std::string::npos);
  EXPECT_NE(err(R"({"ao_methods": ["object"], "expect": {"screen": {"ao_mae": {"max": 1}}}})")
                .find("$.validate.expect"),
            std::string::npos);
  EXPECT_EQ(err(R"({"expect": {"all": {"ao_mae": {}}}})"),
            "scene.json: $.validate.expect.all.ao_mae: a bound needs \"min\", \"max\" or both");
  EXPECT_EQ(err(R"({"expect": {"all": {"ao_mae": {"min": 2, "max": 1}}}})"),
            "scene.json: $.validate.expect.all.ao_mae.max: must be at least \"min\" (2), got 1");
  EXPECT_NE(err(R"({"expect": {"all": {"ao_mae": {"max": "1"}}}})").find("$.validate.expect.all.ao_mae.max"),
            std::string::npos);
  EXPECT_NE(err(R"({"compare": {"z_alpha": 1}})").find("must be in (0, 1)"), std::string::npos);
  EXPECT_NE(err(R"({"reference": {"max_spp": 0}})").find("$.validate.reference.max_spp"), std::string::npos);
  EXPECT_NE(err(R"({"referense": {}})").find("did you mean \"reference\""), std::string::npos);
}

// The validation suite: every scene parses, names itself, finds its structures, and
// bounds every AO method it lists (a scene without bounds could never fail CI).
TEST(SceneJsonValidate, SuiteScenesAreComplete) {
  int scenes = 0;
  for (const auto& entry : std::filesystem::directory_iterator(test::scenes_dir() + "/validation")) {
    if (entry.path().extension() != ".json") continue;
    ++scenes;
    SCOPED_TRACE(entry.path().string());
    const Scene s = load_scene_file(entry.path().string());
    EXPECT_EQ(s.validation.name, entry.path().stem().string());
    for (const StructureSource& src : s.structures) EXPECT_TRUE(test::file_exists(src.path)) << src.path;
    for (AoMethod m : s.validation.ao_methods) {
      int own = 0, ao_bounds = 0;
      for (const MetricBound& b : s.validation.expect) {
        if (b.method == to_string(m)) ++own;
        if ((b.method == to_string(m) || b.method == "all") && b.metric.rfind("ao_", 0) == 0) ++ao_bounds;
      }
      EXPECT_GE(own, 1) << to_string(m);
      EXPECT_GE(ao_bounds, 1) << to_string(m);
    }
  }
  EXPECT_GE(scenes, 6);
}

}  // namespace
}  // namespace ocular

namespace ocular {
namespace {

TEST(SceneJsonGaussian, KeysDefaultsAndRanges) {
  const Representation d = parse(with(R"(, "representations": [{"type": "gaussian"}])")).representations.at(0);
  EXPECT_EQ(d.type, ReprType::Gaussian);
  EXPECT_EQ(d.isovalue, 0.5);
  EXPECT_EQ(d.grid_spacing_A, 1.0);
  EXPECT_EQ(d.cutoff_sigmas, 4.0);
  const Representation r = parse(with(R"(, "representations": [{"type": "gaussian", "radius_scale": 0.9,
      "isovalue": 0.25, "grid_spacing_A": 0.5, "cutoff_sigmas": 5}])"))
                               .representations.at(0);
  EXPECT_EQ(r.radius_scale, 0.9);
  EXPECT_EQ(r.isovalue, 0.25);
  EXPECT_EQ(r.grid_spacing_A, 0.5);
  EXPECT_EQ(r.cutoff_sigmas, 5.0);
  // isovalue <= 0 is allowed (an empty surface, stated when the geometry is built).
  EXPECT_EQ(parse(with(R"(, "representations": [{"type": "gaussian", "isovalue": -1}])")).representations[0].isovalue,
            -1.0);
  EXPECT_NE(error_of(with(R"(, "representations": [{"type": "gaussian", "grid_spacing_A": 0}])"))
                .find("$.representations[0].grid_spacing_A"),
            std::string::npos);
  EXPECT_NE(error_of(with(R"(, "representations": [{"type": "gaussian", "cutoff_sigmas": 1}])"))
                .find("must be in [2, 10]"),
            std::string::npos);
  EXPECT_NE(error_of(with(R"(, "representations": [{"type": "gausian"}])")).find("did you mean \"gaussian\""),
            std::string::npos);
}

}  // namespace
}  // namespace ocular

namespace ocular {
namespace {

// The radius set of a representation: parsed, written back only when not the default, and
// one probe-radius rule (0..100 A) with one message.
TEST(SceneJson, RadiiKeyAndProbeRange) {
  const Scene s = parse(with(R"(, "representations": [{"type": "sas", "radii": "protor"}, {"type": "ses"}])"));
  ASSERT_EQ(s.representations.size(), 2u);
  EXPECT_EQ(s.representations[0].radii, "protor");
  EXPECT_EQ(s.representations[1].radii, "element");
  const std::string text = scene_to_json(s);
  EXPECT_NE(text.find("\"radii\": \"protor\""), std::string::npos) << text;
  EXPECT_EQ(text.find("\"radii\": \"element\""), std::string::npos) << text;
  EXPECT_EQ(parse(text).representations[0].radii, "protor");
  EXPECT_EQ(error_of(with(R"(, "representations": [{"type": "ses", "probe_radius_A": 100.5}])")),
            "scene.json: $.representations[0].probe_radius_A: must be between 0 and 100 A, got 100.5");
  EXPECT_EQ(parse(with(R"(, "representations": [{"type": "ses", "probe_radius_A": 100}])")).representations[0].probe_radius_A,
            100.0);
  EXPECT_NE(error_of(with(R"(, "representations": [{"type": "sas", "radii": ""}])")).find("radii"), std::string::npos);
  // A radius file is found like a structure: relative to the scene's folder.
  const Scene f = parse(with(R"(, "representations": [{"type": "sas", "radii": "r/protor.config"}])"));
  EXPECT_EQ(f.representations[0].radii, parse(R"({"structures": ["r/protor.config"]})").structures[0].path);
}

}  // namespace
TEST(SceneJson, TrajectoryKey) {
  const Scene plain = parse(with(R"(, "trajectory": "md/traj.xtc")"));
  ASSERT_TRUE(plain.trajectory.has_value());
  EXPECT_EQ(plain.trajectory->path, "/data/scenes/md/traj.xtc");
  EXPECT_EQ(plain.trajectory->frames, ":");
  EXPECT_TRUE(plain.trajectory->fit.empty());
  const Scene full = parse(with(
      R"(, "trajectory": {"path": "/md/t.dcd", "frames": "10:100:5", "fit": "name CA", "unwrap": true, "smooth": 3})"));
  ASSERT_TRUE(full.trajectory.has_value());
  EXPECT_EQ(full.trajectory->path, "/md/t.dcd");
  EXPECT_EQ(full.trajectory->frames, "10:100:5");
  EXPECT_EQ(full.trajectory->fit, "name CA");
  EXPECT_TRUE(full.trajectory->unwrap);
  EXPECT_EQ(full.trajectory->smooth, 3u);
  EXPECT_FALSE(parse(with("")).trajectory.has_value());
  // The round trip keeps it.
  const Scene again = parse(scene_to_json(full));
  ASSERT_TRUE(again.trajectory.has_value());
  EXPECT_EQ(again.trajectory->frames, "10:100:5");
  // Errors name the key.
  EXPECT_NE(error_of(with(R"(, "trajectory": {"path": "t.xtc", "frames": "5:2"})")).find("$.trajectory.frames"),
            std::string::npos);
  EXPECT_NE(error_of(with(R"(, "trajectory": {"path": "t.xtc", "smooth": 4})")).find("odd"), std::string::npos);
  EXPECT_NE(error_of(with(R"(, "trajectory": {"path": "t.xtc", "fit": "name CA and"})")).find("$.trajectory.fit"),
            std::string::npos);
  EXPECT_NE(error_of(with(R"(, "trajectory": {"path": "t.xtc", "frame": "1"})")).find("frame"), std::string::npos);
  EXPECT_NE(error_of(R"({"structures": ["a.pdb", "b.pdb"], "trajectory": "t.xtc"})").find("exactly one structure"),
            std::string::npos);
}

}  // namespace ocular
