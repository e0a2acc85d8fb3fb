// The rt backend's glyph ray casting (single-precision GLSL) against the reference's
// exact double-precision hits, on the same scenes and cameras: coverage, depth, normals
// and atom ids per pixel, outside a one-pixel band at silhouettes. Also the Frame
// contract (background values, metadata, requested planes) and the steady state.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "common/render/camera.h"
#include "common/scene/default_scene.h"
#include "common/base/error.h"
#include "common/scene/representation.h"
#include "common/render/framing.h"
#include "common/render/shading.h"
#include "cpu_ref/render/embree_scene.h"
#include "cpu_ref/render/reference_renderer.h"
#include "gpu/raster/egl_context.h"
#include "gpu/raster/gl_program.h"
#include "gpu/raster/rt_renderer.h"
#include "tests/support/gpu_test_support.h"
#include "tests/support/rt_test_support.h"
#include "tests/support/test_paths.h"

namespace ocular {
namespace {

using rt::RtRenderer;

RtRenderer& renderer() { return test::shared_rt_renderer(); }

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[size_t(q * double(v.size() - 1))];
}

struct Agreement {
  double iou = 0;
  size_t shared = 0;  // covered in both, not at a silhouette
  double z_median = 0, z_p99 = 0;
  double n_median_deg = 0, n_p99_deg = 0;
  double id_agreement = 0;
  double albedo_max = 0;       // where the atom ids agree
  double color_median = 0;     // |rt - ref| of R, G, B (the reference's color is one jittered sample)
};

bool covered(const Frame& f, size_t p) { return f.atom_id[p] >= 0; }

// True when pixel (i, j)'s 3x3 neighbourhood in f holds both covered and uncovered pixels.
bool at_silhouette(const Frame& f, int i, int j) {
  bool any_in = false, any_out = false;
  for (int dj = -1; dj <= 1; ++dj)
    for (int di = -1; di <= 1; ++di) {
      const int x = i + di, y = j + dj;
      if (x < 0 || y < 0 || x >= f.width || y >= f.height) continue;
      (covered(f, size_t(y) * f.width + x) ? any_in : any_out) = true;
    }
  return any_in && any_out;
}

Agreement compare(const Frame& ref, const Frame& rt) {
  Agreement a;
  size_t inter = 0, uni = 0, same_id = 0;
  std::vector<double> dz, dn, dc;
  for (int j = 0; j < ref.height; ++j)
    for (int i = 0; i < ref.width; ++i) {
      if (at_silhouette(ref, i, j) || at_silhouette(rt, i, j)) continue;
      const size_t p = size_t(j) * ref.width + i;
      const bool a_in = covered(ref, p), b_in = covered(rt, p);
      if (a_in || b_in) ++uni;
      if (!(a_in && b_in)) continue;
      ++inter;
      dz.push_back(std::fabs(double(ref.z[p]) - double(rt.z[p])));
      double d = 0;
      for (int c = 0; c < 3; ++c) d += double(ref.normal[3 * p + c]) * double(rt.normal[3 * p + c]);
      dn.push_back(std::acos(std::clamp(d, -1.0, 1.0)) * 180.0 / 3.14159265358979323846);
      for (int c = 0; c < 3; ++c) dc.push_back(std::fabs(double(ref.rgba[4 * p + c]) - double(rt.rgba[4 * p + c])));
      if (ref.atom_id[p] == rt.atom_id[p]) {
        ++same_id;
        for (int c = 0; c < 3; ++c) {
          const double d_alb = std::fabs(double(ref.albedo[3 * p + c]) - double(rt.albedo[3 * p + c]));
          a.albedo_max = std::max(a.albedo_max, d_alb);
        }
      }
    }
  a.iou = uni ? double(inter) / double(uni) : 1.0;
  a.shared = inter;
  a.z_median = percentile(dz, 0.5);
  a.z_p99 = percentile(dz, 0.99);
  a.n_median_deg = percentile(dn, 0.5);
  a.n_p99_deg = percentile(dn, 0.99);
  a.id_agreement = inter ? double(same_id) / double(inter) : 1.0;
  a.color_median = percentile(dc, 0.5);
  return a;
}

Frame render_ref(const SceneGeometry& g, const Camera& cam, const Scene& settings) {
  static EmbreeDevice device;
  EmbreeScene scene(device, g);
  Scene s = settings;
  s.ao.method = AoMethod::None;
  RenderSpec opt;
  opt.spp = 1;
  return render_reference(scene, cam, s, opt);
}

// Renders with both backends, prints the numbers and checks the agreement thresholds.
Agreement check_agreement(const std::string& name, const SceneGeometry& g, const Camera& cam, const Scene& settings) {
  const Frame ref = render_ref(g, cam, settings);
  rt::RtStats st;
  const Frame rt = renderer().render(g, cam, settings, AoMethod::None, nullptr, &st);
  const Agreement a = compare(ref, rt);
  std::printf("[agreement] %-28s %dx%d  IoU %.5f  shared %zu  |dZ| median %.2e p99 %.2e A  "
              "normal median %.4f p99 %.4f deg  ids %.5f  albedo max %.1e  color median %.1e\n",
              name.c_str(), cam.width(), cam.height(), a.iou, a.shared, a.z_median, a.z_p99, a.n_median_deg,
              a.n_p99_deg, a.id_agreement, a.albedo_max, a.color_median);
  EXPECT_GT(a.shared, size_t(1000)) << name;
  EXPECT_GE(a.iou, 0.99) << name;
  EXPECT_LE(a.z_median, 0.01) << name;
  EXPECT_LE(a.n_median_deg, 1.0) << name;
  EXPECT_GE(a.id_agreement, 0.99) << name;
  EXPECT_LE(a.albedo_max, 1e-6) << name;  // both store the primitive's float albedo
  EXPECT_LE(a.color_median, 0.01) << name;
  return a;
}

// Two overlapping spheres and two cylinders, each with one open and one capped end,
// seen so that the open ends show the inside of the wall.
SceneGeometry primitives_scene() {
  SceneGeometry g;
  g.spheres.push_back({Vec3d{0, 0, 0}, 2.0, Rgb(0.9f, 0.2f, 0.1f), 0});
  g.spheres.push_back({Vec3d{2.5, 0.5, 0.5}, 1.5, Rgb(0.1f, 0.3f, 0.9f), 1});
  g.cylinders.push_back({Vec3d{-1, -3, 1}, Vec3d{3, -4, -1}, 0.8, Rgb(0.5f, 0.6f, 0.2f), 2, false, true});
  g.cylinders.push_back({Vec3d{-3, 2, 0}, Vec3d{-3.5, 5, -2}, 0.6, Rgb(0.7f, 0.7f, 0.7f), 3, true, false});
  return g;
}

Camera frame_geometry(const SceneGeometry& g, const CameraSpec& spec, int w, int h) {
  std::vector<BoundingSphere> b;
  for (const auto& s : g.spheres) b.push_back({s.center, s.radius});
  for (const auto& c : g.cylinders) {
    b.push_back({c.p0, c.radius});
    b.push_back({c.p1, c.radius});
  }
  return frame_spheres(b, spec, w, h);
}

Scene settings_for(int w, int h) {
  Scene s;
  s.image.width = w;
  s.image.height = h;
  s.image.background = Rgb(0.2f, 0.3f, 0.4f);
  s.ao.method = AoMethod::None;
  return s;
}

struct Crambin {
  Scene scene;
  SceneGeometry geometry;
};

Crambin crambin(ReprType repr, Projection proj, int w, int h) {
  Crambin c;
  c.scene = scene_for_structure(test::scenes_dir() + "/structures/1crn.pdb", repr);
  load_scene_structures(c.scene);
  c.scene.image.width = w;
  c.scene.image.height = h;
  c.scene.image.background = Rgb(1, 1, 1);
  c.scene.camera.projection = proj;
  c.scene.ao.method = AoMethod::None;
  c.geometry = build_geometry(c.scene);
  return c;
}

Camera translated(const Camera& c, const Vec3d& off) {
  return Camera(c.projection(), c.eye() + off, c.eye() + off + c.forward(), c.up(), c.fov_deg(), c.ortho_height_A(),
                c.width(), c.height());
}

SceneGeometry translated(SceneGeometry g, const Vec3d& off) {
  for (auto& s : g.spheres) s.center += off;
  for (auto& c : g.cylinders) {
    c.p0 += off;
    c.p1 += off;
  }
  return g;
}

TEST(RtAgreement, PrimitivesPerspective) {
  REQUIRE_GL();
  const SceneGeometry g = primitives_scene();
  CameraSpec spec;
  spec.view_direction = Vec3d{0.6, -0.25, -1.0};
  check_agreement("primitives perspective", g, frame_geometry(g, spec, 400, 300), settings_for(400, 300));
}

TEST(RtAgreement, PrimitivesOrthographic) {
  REQUIRE_GL();
  const SceneGeometry g = primitives_scene();
  CameraSpec spec;
  spec.projection = Projection::Orthographic;
  spec.view_direction = Vec3d{0.6, -0.25, -1.0};
  check_agreement("primitives orthographic", g, frame_geometry(g, spec, 400, 300), settings_for(400, 300));
}

TEST(RtAgreement, OpenEndShowsInnerWall) {
  REQUIRE_GL();
  // Looking straight into an open cylinder end: the center pixel sees the far cap from
  // inside (capped far end), the ring around it the inner wall; both backends agree.
  SceneGeometry g;
  g.cylinders.push_back({Vec3d{0, 0, 0}, Vec3d{0, 0, -6}, 1.5, Rgb(0.5f, 0.5f, 0.5f), 0, false, true});
  Camera cam(Projection::Perspective, {0.4, 0.3, 8}, {0, 0, -3}, {0, 1, 0}, 30, 10, 161, 121);
  const Agreement a = check_agreement("open end, inner wall", g, cam, settings_for(161, 121));
  EXPECT_GT(a.shared, size_t(3000));
}

TEST(RtAgreement, EyeInsideSphereAndTube) {
  REQUIRE_GL();
  // The eye inside a large sphere and inside an open tube's bounding box: the glyphs
  // fall back to full-image proxies; the inner wall, the sphere seen from inside through
  // the tube's far end, and a small sphere agree with the reference.
  SceneGeometry g;
  g.spheres.push_back({Vec3d{0, 0, 0}, 20.0, Rgb(0.3f, 0.6f, 0.3f), 0});
  g.spheres.push_back({Vec3d{0.3, 0.2, -1.0}, 0.6, Rgb(0.9f, 0.1f, 0.1f), 1});
  g.cylinders.push_back({Vec3d{0, 0, 8}, Vec3d{0, 0, -3}, 1.5, Rgb(0.5f, 0.5f, 0.9f), 2, false, false});
  Camera cam(Projection::Perspective, {0.2, -0.1, 5}, {0, 0, -3}, {0, 1, 0}, 60, 10, 200, 150);
  const Agreement a = check_agreement("eye inside sphere and tube", g, cam, settings_for(200, 150));
  EXPECT_GT(a.shared, size_t(25000));
}

TEST(RtAgreement, CrambinSpacefillPerspective) {
  REQUIRE_GL();
  Crambin c = crambin(ReprType::Spacefill, Projection::Perspective, 480, 360);
  check_agreement("crambin spacefill persp", c.geometry, make_camera(c.scene, c.geometry), c.scene);
}

TEST(RtAgreement, CrambinSpacefillOrthographic) {
  REQUIRE_GL();
  Crambin c = crambin(ReprType::Spacefill, Projection::Orthographic, 480, 360);
  check_agreement("crambin spacefill ortho", c.geometry, make_camera(c.scene, c.geometry), c.scene);
}

TEST(RtAgreement, CrambinBallAndStickPerspective) {
  REQUIRE_GL();
  Crambin c = crambin(ReprType::BallAndStick, Projection::Perspective, 480, 360);
  ASSERT_FALSE(c.geometry.cylinders.empty());
  check_agreement("crambin ball-and-stick persp", c.geometry, make_camera(c.scene, c.geometry), c.scene);
}

TEST(RtAgreement, CrambinBallAndStickOrthographic) {
  REQUIRE_GL();
  Crambin c = crambin(ReprType::BallAndStick, Projection::Orthographic, 480, 360);
  check_agreement("crambin ball-and-stick ortho", c.geometry, make_camera(c.scene, c.geometry), c.scene);
}

TEST(RtAgreement, CrambinSticksPerspective) {
  REQUIRE_GL();
  Crambin c = crambin(ReprType::Sticks, Projection::Perspective, 480, 360);
  check_agreement("crambin sticks persp", c.geometry, make_camera(c.scene, c.geometry), c.scene);
}

TEST(RtAgreement, MoleculeFarFromOriginRendersLikeAtOrigin) {
  REQUIRE_GL();
  for (Projection proj : {Projection::Perspective, Projection::Orthographic}) {
    Crambin c = crambin(ReprType::BallAndStick, proj, 480, 360);
    const Vec3d off{1e5, -1e5, 1e5};
    const Camera cam = make_camera(c.scene, c.geometry);
    const SceneGeometry far_g = translated(c.geometry, off);
    const Camera far_cam = translated(cam, off);
    check_agreement(proj == Projection::Perspective ? "crambin b&s at 1e5 A persp" : "crambin b&s at 1e5 A ortho",
                    far_g, far_cam, c.scene);
    // And against rt itself at the origin: camera-relative numerics make them the same image.
    const Frame near_f = renderer().render(c.geometry, cam, c.scene, AoMethod::None, nullptr);
    const Frame far_f = renderer().render(far_g, far_cam, c.scene, AoMethod::None, nullptr);
    const Agreement a = compare(near_f, far_f);
    std::printf("[agreement] rt at origin vs rt at 1e5 A (%s): IoU %.6f |dZ| p99 %.2e A normal p99 %.4f deg ids %.6f\n",
                proj == Projection::Perspective ? "persp" : "ortho", a.iou, a.z_p99, a.n_p99_deg, a.id_agreement);
    EXPECT_GE(a.iou, 0.999);
    EXPECT_LE(a.z_p99, 1e-3);
    EXPECT_GE(a.id_agreement, 0.999);
  }
}

TEST(RtFrame, BackgroundValuesMetadataAndPlanes) {
  REQUIRE_GL();
  SceneGeometry g;
  g.spheres.push_back({Vec3d{1, 2, 3}, 2.0, Rgb(0.25f, 0.5f, 0.75f), 42});
  Scene s = settings_for(64, 48);
  Camera cam(Projection::Perspective, {1, 2, 23}, {1, 2, 3}, {0, 1, 0}, 30, 10, 64, 48);
  const Frame f = renderer().render(g, cam, s, AoMethod::None, nullptr);
  ASSERT_EQ(f.width, 64);
  ASSERT_EQ(f.height, 48);
  EXPECT_EQ(f.metadata.at("ocular:backend"), "rt");
  EXPECT_EQ(f.metadata.at("ocular:ao_method"), "none");
  EXPECT_EQ(f.metadata.at("ocular:gl_renderer"), renderer().gl_renderer());
  EXPECT_EQ(f.metadata.count("ocular:ao_stderr"), 1u);
  // Corner: background.
  EXPECT_TRUE(std::isinf(f.z[0]) && f.z[0] > 0);
  EXPECT_EQ(f.atom_id[0], -1);
  EXPECT_EQ(f.ao[0], 1.0f);
  EXPECT_EQ(f.rgba[3], 0.0f);
  EXPECT_EQ(f.rgba[0], s.image.background.r);
  EXPECT_EQ(f.normal[0], 0.0f);
  EXPECT_EQ(f.albedo[0], 0.0f);
  // Center (pixel 32, 24 has its center on the axis up to half a pixel): the sphere.
  const size_t c = 24 * 64 + 32;
  EXPECT_EQ(f.atom_id[c], 42);
  EXPECT_NEAR(f.z[c], 18.0, 0.01);
  EXPECT_EQ(f.rgba[4 * c + 3], 1.0f);
  EXPECT_EQ(f.albedo[3 * c + 1], 0.5f);
  EXPECT_GT(f.normal[3 * c + 2], 0.99f);
  for (float e : f.ao_stderr) ASSERT_EQ(e, 0.0f);
  // Rows run top to bottom: a sphere above the axis shows in the upper half.
  SceneGeometry up;
  up.spheres.push_back({Vec3d{1, 4, 3}, 1.0, Rgb(1, 1, 1), 7});
  const Frame fu = renderer().render(up, cam, s, AoMethod::None, nullptr);
  size_t upper = 0, lower = 0;
  for (size_t p = 0; p < fu.pixel_count(); ++p)
    if (fu.atom_id[p] == 7) (p / 64 < 24 ? upper : lower)++;
  EXPECT_GT(upper, 20u);
  EXPECT_EQ(lower, 0u);
  // Planes that are not requested stay empty.
  s.aovs.depth = s.aovs.normal = s.aovs.ao = s.aovs.albedo = s.aovs.atom_id = false;
  const Frame bare = renderer().render(g, cam, s, AoMethod::None, nullptr);
  EXPECT_EQ(bare.rgba.size(), 4u * 64 * 48);
  EXPECT_TRUE(bare.z.empty() && bare.normal.empty() && bare.ao.empty() && bare.ao_stderr.empty() &&
              bare.albedo.empty() && bare.atom_id.empty());
  EXPECT_EQ(bare.rgba[4 * c + 3], 1.0f);
}

TEST(RtFrame, EmptySceneIsAllBackground) {
  REQUIRE_GL();
  Scene s = settings_for(32, 16);
  Camera cam(Projection::Orthographic, {0, 0, 10}, {0, 0, 0}, {0, 1, 0}, 30, 10, 32, 16);
  const Frame f = renderer().render(SceneGeometry{}, cam, s, AoMethod::None, nullptr);
  for (size_t p = 0; p < f.pixel_count(); ++p) {
    ASSERT_EQ(f.atom_id[p], -1);
    ASSERT_EQ(f.rgba[4 * p + 3], 0.0f);
    ASSERT_TRUE(std::isinf(f.z[p]));
  }
}

TEST(RtFrame, SteadyStateReusesProgramsAndTargets) {
  REQUIRE_GL();
  Crambin c = crambin(ReprType::Spacefill, Projection::Perspective, 200, 150);
  const Camera cam = make_camera(c.scene, c.geometry);
  RtRenderer& r = renderer();
  r.render(c.geometry, cam, c.scene, AoMethod::None, nullptr);
  const int programs = r.program_builds(), targets = r.target_allocations();
  rt::RtStats st;
  const Frame f1 = r.render(c.geometry, cam, c.scene, AoMethod::Darkening, nullptr, &st);
  const Frame f2 = r.render(c.geometry, cam, c.scene, AoMethod::Darkening, nullptr);
  EXPECT_EQ(r.program_builds(), programs);
  EXPECT_EQ(r.target_allocations(), targets);
  EXPECT_EQ(f1.rgba, f2.rgba);  // deterministic
  EXPECT_EQ(f1.ao, f2.ao);
  EXPECT_EQ(st.gl_renderer, r.gl_renderer());
  EXPECT_GT(st.total_s, 0.0);
  EXPECT_GE(st.total_s, st.upload_s + st.geometry_s + st.ao_pass_s + st.shade_s + st.readback_s);
  // A new size allocates once more.
  Camera small = Camera(cam.projection(), cam.eye(), cam.eye() + cam.forward(), cam.up(), cam.fov_deg(),
                        cam.ortho_height_A(), 100, 75);
  r.render(c.geometry, small, c.scene, AoMethod::None, nullptr);
  EXPECT_EQ(r.target_allocations(), targets + 1);
}

TEST(RtFrame, RayAoIsRejected) {
  REQUIRE_GL();
  SceneGeometry g;
  g.spheres.push_back({Vec3d{0, 0, 0}, 1.0, Rgb(1, 1, 1), 0});
  Scene s = settings_for(16, 16);
  Camera cam(Projection::Perspective, {0, 0, 10}, {0, 0, 0}, {0, 1, 0}, 30, 10, 16, 16);
  try {
    renderer().render(g, cam, s, AoMethod::Ray, nullptr);
    FAIL() << "ray AO accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("rt has no ray AO"), std::string::npos) << e.what();
  }
  EXPECT_THROW(renderer().render(g, cam, s, AoMethod::Object, nullptr), InputError);
}

TEST(RtFrame, ShadingIsTheSharedFormula) {
  REQUIRE_GL();
  // The GLSL mirror of shade_local against common/render/shading.h on rt's own planes: colored
  // camera- and world-space lights, one from behind (n.l <= 0 everywhere it matters).
  Crambin c = crambin(ReprType::BallAndStick, Projection::Perspective, 240, 180);
  c.scene.lights.clear();
  c.scene.lights.push_back({Vec3d{-1, 1, 1}, LightSpace::Camera, Rgb(1.0f, 0.9f, 0.8f), 0.9});
  c.scene.lights.push_back({Vec3d{0.3, -1, 0.2}, LightSpace::World, Rgb(0.2f, 0.4f, 1.0f), 0.6});
  c.scene.lights.push_back({Vec3d{0, 0, -1}, LightSpace::Camera, Rgb(1, 1, 1), 2.0});
  c.scene.material = Material{0.3, 0.6, 0.4, 25.0};
  const Camera cam = make_camera(c.scene, c.geometry);
  const Frame f = renderer().render(c.geometry, cam, c.scene, AoMethod::Darkening, nullptr);
  std::vector<ShadingLight> lights;
  for (const DirectionalLight& L : c.scene.lights) {
    const Vec3d d = L.space == LightSpace::Camera ? cam.camera_to_world(L.direction) : L.direction;
    lights.push_back({normalize(d), Rgb(float(L.color.r * L.intensity), float(L.color.g * L.intensity),
                                        float(L.color.b * L.intensity))});
  }
  double worst = 0;
  size_t n = 0;
  for (int j = 0; j < f.height; ++j)
    for (int i = 0; i < f.width; ++i) {
      const size_t p = size_t(j) * f.width + i;
      if (f.atom_id[p] < 0) continue;
      const Vec3d nrm{f.normal[3 * p], f.normal[3 * p + 1], f.normal[3 * p + 2]};
      const Rgb alb(f.albedo[3 * p], f.albedo[3 * p + 1], f.albedo[3 * p + 2]);
      const Rgb e = shade_local(alb, nrm, -cam.generate_ray(i + 0.5, j + 0.5).dir, lights, c.scene.material, f.ao[p]);
      worst = std::max({worst, double(std::fabs(e.r - f.rgba[4 * p])), double(std::fabs(e.g - f.rgba[4 * p + 1])),
                        double(std::fabs(e.b - f.rgba[4 * p + 2]))});
      ++n;
    }
  std::printf("[shading] max |rt - shade_local| over %zu pixels: %.2e\n", n, worst);
  EXPECT_GT(n, 1000u);
  EXPECT_LT(worst, 1e-4);
}

TEST(RtGl, ContextAndProgramErrors) {
  REQUIRE_GL();
  RtRenderer& r = renderer();  // a current context for the compile test
  EXPECT_NE(r.gl_version().find("4."), std::string::npos) << r.gl_version();
  EXPECT_FALSE(r.gl_renderer().empty());
  try {
    rt::compile_shader(GL_FRAGMENT_SHADER, "broken.glsl", "#version 450 core\nvoid main() { undefined_call(); }\n");
    FAIL() << "broken shader compiled";
  } catch (const DeviceError& e) {
    const std::string m = e.what();
    EXPECT_EQ(m.rfind("GL: cannot compile fragment shader broken.glsl\n", 0), 0u) << m;
    EXPECT_GT(m.size(), std::string("GL: cannot compile fragment shader broken.glsl\n").size()) << "no info log";
  }
  EXPECT_THROW(rt::GlProgram("fullscreen_vs.glsl", "no_such_shader.glsl"), DeviceError);
  // A display path that fails reports one line (here the default display may or may
  // not work; either outcome is fine, a multi-line or non-EGL message is not).
  const char* old = std::getenv("OCULAR_EGL_PLATFORM");
  const std::string saved = old ? old : "";
  setenv("OCULAR_EGL_PLATFORM", "default", 1);
  try {
    rt::EglContext ctx;
    EXPECT_FALSE(ctx.renderer().empty());
  } catch (const DeviceError& e) {
    const std::string m = e.what();
    EXPECT_EQ(m.rfind("EGL: ", 0), 0u) << m;
    EXPECT_EQ(m.find('\n'), std::string::npos) << m;
  }
  if (old) setenv("OCULAR_EGL_PLATFORM", saved.c_str(), 1); else unsetenv("OCULAR_EGL_PLATFORM");
}

TEST(RtFrame, CrambinStageTimings) {
  REQUIRE_GL();
  Crambin c = crambin(ReprType::Spacefill, Projection::Perspective, 1024, 768);
  const Camera cam = make_camera(c.scene, c.geometry);
  RtRenderer& r = renderer();
  for (AoMethod m : {AoMethod::None, AoMethod::Screen, AoMethod::Darkening}) {
    r.render(c.geometry, cam, c.scene, m, nullptr);  // warm: first render of the size allocates
    rt::RtStats st;
    r.render(c.geometry, cam, c.scene, m, nullptr, &st);
    std::printf("[timing] crambin spacefill 1024x768 ao=%-9s upload %.4f geometry %.4f ao %.4f shade %.4f "
                "readback %.4f total %.4f s (%s)\n",
                to_string(m), st.upload_s, st.geometry_s, st.ao_pass_s, st.shade_s, st.readback_s, st.total_s,
                st.gl_renderer.c_str());
  }
}

}  // namespace
}  // namespace ocular
