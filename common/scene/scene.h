// The backend-neutral scene: what to draw, how to color it, from where, and how to
// render it. Parsed from JSON by scene_json.h, or built by default_scene.h.
// Lengths in Angstrom; angles in degrees only where they come from the user (fov_deg).
#pragma once
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "common/base/color.h"
#include "common/chem/structure.h"
#include "common/base/vec3.h"

namespace ocular {

enum class ReprType { Spacefill, Sas, Sticks, BallAndStick, Gaussian, Ses };
enum class ColorScheme { Element, Chain, ResidueIndex, BFactor, Uniform };
enum class Projection { Perspective, Orthographic };
enum class LightSpace { Camera, World };
// Ambient occlusion: `ray` is the reference's true Monte-Carlo AO; `object`, `screen`
// and `darkening` are the real-time approximations (object-space AO from a density
// volume, Grottel et al. 2012; screen-space AO, Kajalin 2009; depth darkening, Luft et
// al. 2006); `none` means AO = 1. The reference renders `ray` for every method but none.
enum class AoMethod { Ray, Object, Screen, Darkening, None };
const char* to_string(AoMethod m);
bool parse_ao_method(const std::string& s, AoMethod* out);

// Names used in JSON and on the command line ("spacefill", "sas", "sticks",
// "ball-and-stick", "gaussian", "ses"; "element", "chain", "residue", "bfactor", "uniform").
const char* to_string(ReprType t);
const char* to_string(ColorScheme c);
bool parse_repr_type(const std::string& s, ReprType* out);
bool parse_color_scheme(const std::string& s, ColorScheme* out);

struct ColorSpec {
  ColorScheme scheme = ColorScheme::Element;
  Rgb uniform{0.8f, 0.8f, 0.8f};          // linear, for Uniform
  Rgb low{0.05f, 0.15f, 0.9f};            // BFactor gradient ends (linear)
  Rgb high{0.9f, 0.05f, 0.05f};
  // BFactor range; NaN = take min/max over the selection.
  double bfactor_min = std::numeric_limits<double>::quiet_NaN();
  double bfactor_max = std::numeric_limits<double>::quiet_NaN();
};

struct Representation {
  ReprType type = ReprType::Spacefill;
  int structure = 0;               // index into Scene::structures
  std::string selection = "all";   // selection.h language
  ColorSpec color;
  // The van der Waals radius of each atom: "element" (the structure's element radii,
  // common/chem/element_data.h), "protor" (ProtOr, FreeSASA's default), "bondi" (element
  // radii to the table's 0.01 A) or a radius file (common/chem/protor_radii.h formats;
  // the scene reader resolves it against the scene's folder, like structure paths).
  std::string radii = "element";
  double radius_scale = 1.0;       // spacefill/SAS sphere = scale * vdW (+ probe)
  double probe_radius_A = 1.4;     // SAS, SES
  double stick_radius_A = 0.2;     // sticks, ball-and-stick
  double ball_scale = 0.25;        // ball-and-stick: sphere = ball_scale * vdW
  // gaussian (common/scene/gaussian_surface.h): alpha = radius_scale * vdW, surface D = isovalue
  double isovalue = 0.5;
  double grid_spacing_A = 1.0;     // grid methods (marching cubes, VDB)
  double cutoff_sigmas = 4.0;      // each Gaussian truncated at cutoff_sigmas * alpha
};

struct StructureSource {
  std::string path;                // as given (resolved against the scene's folder)
  int model = 1;                   // 1-based model index
  std::shared_ptr<const Structure> data;  // filled by load_scene_structures()
};

struct CameraSpec {
  Projection projection = Projection::Perspective;
  bool auto_frame = true;          // fit the framed selection; eye/target then derived
  std::string frame_selection = "all";
  Vec3d view_direction{0, 0, -1};  // auto-framing looks along this (world)
  Vec3d eye{0, 0, 100}, target{0, 0, 0}, up{0, 1, 0};
  double fov_deg = 30.0;           // vertical field of view (perspective)
  double ortho_height_A = 50.0;    // visible height (orthographic, explicit camera)
  double margin = 1.05;            // auto-framing: >1 leaves a border
};

struct DirectionalLight {
  Vec3d direction{-1, 1, 1};       // towards the light (normalized on use)
  LightSpace space = LightSpace::Camera;  // camera: x right, y up, z towards the viewer
  Rgb color{1, 1, 1};
  double intensity = 1.0;
};

// Local lighting: color = AO * (ambient*albedo + sum_l I_l*(diffuse*albedo*max(0,n.l)
//                                   + specular*max(0,n.h)^shininess))
struct Material {
  double ambient = 0.35, diffuse = 0.65, specular = 0.25, shininess = 40.0;
};

struct ImageSpec {
  int width = 800, height = 600;
  Rgb background{1, 1, 1};         // linear
  // No background ("background": "transparent"): RGB is composited over black, i.e.
  // premultiplied by A, and the PNG has an alpha channel. `background` is then black.
  bool transparent = false;
  int png_bits = 8;                // 8 or 16 bits per PNG channel
  double dpi = 72;                 // resolution metadata of the PNG and EXR
};
inline void set_transparent_background(ImageSpec* image) {
  image->transparent = true;
  image->background = Rgb(0, 0, 0);
}

struct AoSpec {
  AoMethod method = AoMethod::Ray;
  double max_distance_A = std::numeric_limits<double>::infinity();  // occlusion range (ray)
  // object: density volume with `volume_resolution` voxels along the longest axis of
  // the primitives' bounds; AO = clamp(1 - density_scale_g * density(p + lambda n), 0, 1)
  // with lambda half a voxel and density the filled volume fraction.
  int volume_resolution = 8;
  double density_scale_g = 1.0;
  // screen: hemisphere samples within ssao_radius_A of each pixel's position, compared
  // with the depth buffer, then a blur of ssao_blur_px pixels.
  int ssao_samples = 16;
  double ssao_radius_A = 4.0;
  int ssao_blur_px = 2;
  // darkening: AO = clamp(1 - darkening_strength * max(0, D - G_sigma * D), 0, 1) with D
  // the linear depth in A and G_sigma a Gaussian blur of sigma darkening_sigma_px.
  double darkening_strength = 0.25;
  double darkening_sigma_px = 8.0;
};

// How long a render runs: the one set of render settings both backends take
// (cpu_ref/ref_backend.h, gpu/rt_backend.h; rt renders one frame and uses none of them
// yet). The validation harness's reference budget is a second RenderSpec
// (ValidationSpec::reference).
struct RenderSpec {
  int spp = 16;                    // samples per pixel cap (jittered primary rays)
  int ao_rays_per_sample = 4;      // AO rays from each sample's hit: AO samples/pixel = spp * this
  double target_error = 0.0;       // stop when every covered pixel's AO stderr <= this (0: off)
  double time_budget_s = 0.0;      // stop after this much time (0: off)
  uint64_t seed = 0;
  int min_spp = 16;                // samples before a pixel may be judged converged (capped at spp)
};

// AOV layers beyond color (R G B A, always written). Defaults: all.
struct AovRequest {
  bool depth = true;      // Z
  bool normal = true;     // N.X N.Y N.Z
  bool ao = true;         // AO, AO_stderr
  bool albedo = true;     // albedo.R albedo.G albedo.B
  bool atom_id = true;    // atom_id
};

// What `ocular validate` does with the scene (its "validate" block): which real-time AO
// methods to compare with the reference, how far to converge the reference, the
// comparison options, and the expected bounds on the metrics (docs/report-format.md;
// the metric names are in common/scene/metric_names.h).
//
// A bound on one metric of the report: min <= value <= max (either side may be open).
// `method` is the AO method it applies to, or "all" for every method of the scene.
// `where` is the JSON path it came from, for messages ("$.validate.expect.object.ao_mae").
struct MetricBound {
  std::string method = "all";
  std::string metric;
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  std::string where;
};

struct ValidationSpec {
  std::string name;  // report name; "" = the scene file's name without folder and extension
  // Real-time AO methods compared with the reference (each rendered by `rt`).
  std::vector<AoMethod> ao_methods{AoMethod::Object, AoMethod::Screen, AoMethod::Darkening, AoMethod::None};
  // Reference: progressive passes until every covered pixel's AO standard error is at
  // most reference.target_error, or reference.spp samples per pixel (the scene's
  // "validate.reference.max_spp"), whichever comes first. Its seed and time budget are
  // the scene's (Scene::render).
  RenderSpec reference{/*spp=*/1024, /*ao_rays_per_sample=*/8, /*target_error=*/0.02};
  // Comparison (validate/metrics/image_metrics.h CompareOptions).
  int silhouette_band_px = 1;
  double z_alpha = 0.01;
  std::vector<MetricBound> expect;
};

// A trajectory of the scene's structure (docs/trajectories.md): `ocular render SCENE` then
// renders its frames as `ocular render TOPOLOGY TRAJECTORY` does (the command line's
// --frames, --fit, --unwrap and --smooth, when given, win).
struct TrajectorySpec {
  std::string path;                // resolved against the scene's folder
  std::string frames = ":";        // A:B[:STEP], 0-based, B exclusive
  std::string fit;                 // superpose onto frame 0 on these atoms (empty: no fit)
  bool unwrap = false;             // make molecules whole in the periodic box
  size_t smooth = 1;               // window of frames averaged (odd)
};

struct Scene {
  std::string base_dir;            // folder of the scene file (structure paths are relative to it)
  std::vector<StructureSource> structures;
  std::vector<Representation> representations;
  CameraSpec camera;
  std::vector<DirectionalLight> lights{DirectionalLight{}};
  Material material;
  ImageSpec image;
  AoSpec ao;
  RenderSpec render;
  AovRequest aovs;
  ValidationSpec validation;
  std::optional<TrajectorySpec> trajectory;  // key "trajectory"; one structure only
};

}  // namespace ocular
