// The reference renderer: exact per-pixel AOVs against closed forms, the Frame
// contract's background values, determinism across thread counts, stopping rules.
#include <gtest/gtest.h>
#include <tbb/task_arena.h>

#include <cmath>
#include <cstring>

#include "common/render/camera.h"
#include "common/scene/scene.h"
#include "cpu_ref/render/embree_scene.h"
#include "cpu_ref/render/reference_renderer.h"

namespace ocular {
namespace {

Scene small_settings(int w, int h) {
  Scene s;
  s.image.width = w;
  s.image.height = h;
  return s;
}

SceneGeometry two_spheres() {
  SceneGeometry g;
  g.spheres.push_back({Vec3d{0, 0, 0}, 2.0, Rgb(0.9f, 0.2f, 0.1f), 0});
  g.spheres.push_back({Vec3d{2.5, 0.5, 0.5}, 1.5, Rgb(0.1f, 0.3f, 0.9f), 1});
  g.cylinders.push_back({Vec3d{0, 0, 0}, Vec3d{0, -5, 0}, 0.5, Rgb(0.5f, 0.5f, 0.5f), 2, false, true});
  return g;
}

TEST(ReferenceRenderer, CenterPixelDepthAndNormalAreExact) {
  EmbreeDevice dev;
  SceneGeometry g;
  const Vec3d c{10.0, -20.0, 30.0};
  const double r = 3.0;
  g.spheres.push_back({c, r, Rgb(1, 1, 1), 7});
  EmbreeScene scene(dev, g);
  Scene settings = small_settings(65, 65);  // odd: a pixel center lies on the axis
  Camera cam(Projection::Perspective, c + Vec3d{0, 0, 40}, c, {0, 1, 0}, 30, 50, 65, 65);
  RenderSpec opt;
  opt.spp = 4;
  Frame f = render_reference(scene, cam, settings, opt);
  const size_t p = 32 * 65 + 32;
  EXPECT_NEAR(f.z[p], 37.0, 1e-5);  // float storage of an exact double
  EXPECT_NEAR(f.normal[3 * p + 2], 1.0, 1e-6);
  EXPECT_EQ(f.atom_id[p], 7);
  EXPECT_EQ(f.ao[p], 1.0f);         // an isolated sphere is unoccluded
  EXPECT_EQ(f.ao_stderr[p], 0.0f);
  // Corner: background values of the Frame contract.
  EXPECT_TRUE(std::isinf(f.z[0]) && f.z[0] > 0);
  EXPECT_EQ(f.atom_id[0], -1);
  EXPECT_EQ(f.ao[0], 1.0f);
  EXPECT_EQ(f.rgba[3], 0.0f);
  EXPECT_EQ(f.rgba[0], settings.image.background.r);
  // Every covered pixel's depth satisfies the sphere's closed form for its center ray.
  for (int j = 0; j < 65; ++j)
    for (int i = 0; i < 65; ++i) {
      const size_t q = size_t(j) * 65 + i;
      Ray ray = cam.generate_ray(i + 0.5, j + 0.5);
      Vec3d oc = ray.origin - c;
      double b = dot(oc, ray.dir), disc = b * b - (dot(oc, oc) - r * r);
      if (disc < 1e-9) continue;  // skip grazing pixels
      double t = -b - std::sqrt(disc);
      ASSERT_EQ(f.atom_id[q], 7) << i << "," << j;
      ASSERT_NEAR(f.z[q], t, 1e-4 * t) << i << "," << j;
    }
}

TEST(ReferenceRenderer, OrthographicDepthIsDistanceFromImagePlane) {
  EmbreeDevice dev;
  SceneGeometry g;
  g.spheres.push_back({Vec3d{0, 0, 0}, 2.0, Rgb(1, 1, 1), 0});
  EmbreeScene scene(dev, g);
  Scene settings = small_settings(33, 33);
  Camera cam(Projection::Orthographic, {0, 0, 10}, {0, 0, 0}, {0, 1, 0}, 30, 8.0, 33, 33);
  RenderSpec opt;
  opt.spp = 1;
  Frame f = render_reference(scene, cam, settings, opt);
  // Pixel (i, 16): x = ((2(i+0.5)/33) - 1) * 4; depth = 10 - sqrt(4 - x^2).
  for (int i = 0; i < 33; ++i) {
    double x = ((2.0 * (i + 0.5) / 33) - 1.0) * 4.0;
    size_t q = 16 * 33 + size_t(i);
    if (x * x < 3.99) {
      EXPECT_NEAR(f.z[q], 10 - std::sqrt(4 - x * x), 1e-5) << i;
    }
    if (x * x > 4.01) {
      EXPECT_EQ(f.atom_id[q], -1) << i;
    }
  }
}

bool same_bytes(const std::vector<float>& a, const std::vector<float>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0;
}

TEST(ReferenceRenderer, BitIdenticalWithOneAndTwoThreads) {
  EmbreeDevice dev;
  SceneGeometry g = two_spheres();
  EmbreeScene scene(dev, g);
  Scene settings = small_settings(96, 72);
  settings.ao.max_distance_A = 6.0;
  Camera cam = frame_sphere(g.bounds().center(), 6.0, settings.camera, 96, 72);
  RenderSpec opt;
  opt.spp = 24;
  opt.seed = 1234;
  Frame f1, f2, f3;
  tbb::task_arena one(1), two(2);
  one.execute([&] { f1 = render_reference(scene, cam, settings, opt); });
  two.execute([&] { f2 = render_reference(scene, cam, settings, opt); });
  ASSERT_TRUE(same_bytes(f1.rgba, f2.rgba));
  ASSERT_TRUE(same_bytes(f1.ao, f2.ao));
  ASSERT_TRUE(same_bytes(f1.ao_stderr, f2.ao_stderr));
  ASSERT_TRUE(same_bytes(f1.z, f2.z));
  ASSERT_EQ(f1.atom_id, f2.atom_id);
  // A different seed changes the noise (the test can fail if seeds were ignored).
  opt.seed = 99;
  two.execute([&] { f3 = render_reference(scene, cam, settings, opt); });
  EXPECT_FALSE(same_bytes(f1.ao, f3.ao));
}

TEST(ReferenceRenderer, TargetErrorStopsEarlyAndIsMet) {
  EmbreeDevice dev;
  SceneGeometry g = two_spheres();
  EmbreeScene scene(dev, g);
  Scene settings = small_settings(48, 36);
  Camera cam = frame_sphere(g.bounds().center(), 6.0, settings.camera, 48, 36);
  RenderSpec opt;
  opt.spp = 1 << 14;
  opt.target_error = 0.02;
  ReferenceStats st;
  Frame f = render_reference(scene, cam, settings, opt, &st);
  EXPECT_TRUE(st.converged);
  EXPECT_LT(st.max_spp_taken, opt.spp);
  EXPECT_LE(st.ao_stderr_max, 0.02 * 1.05);
  // A tighter target needs more samples.
  opt.target_error = 0.005;
  ReferenceStats st2;
  render_reference(scene, cam, settings, opt, &st2);
  EXPECT_GT(st2.samples, 4 * st.samples / 2);
  EXPECT_LE(st2.ao_stderr_max, 0.005 * 1.05);
}

TEST(ReferenceRenderer, AoNoneGivesUnitAo) {
  EmbreeDevice dev;
  SceneGeometry g = two_spheres();
  EmbreeScene scene(dev, g);
  Scene settings = small_settings(40, 30);
  settings.ao.method = AoMethod::None;
  Camera cam = frame_sphere(g.bounds().center(), 6.0, settings.camera, 40, 30);
  RenderSpec opt;
  opt.spp = 4;
  ReferenceStats st;
  Frame f = render_reference(scene, cam, settings, opt, &st);
  for (float a : f.ao) ASSERT_EQ(a, 1.0f);
  EXPECT_EQ(st.ao_rays, 0u);
}

TEST(ReferenceRenderer, ContactBetweenSpheresIsOccluded) {
  // Where two spheres touch, AO must drop well below 1; far from contact it is near 1.
  EmbreeDevice dev;
  SceneGeometry g = two_spheres();
  EmbreeScene scene(dev, g);
  Scene settings = small_settings(64, 48);
  Camera cam = frame_sphere(g.bounds().center(), 6.0, settings.camera, 64, 48);
  RenderSpec opt;
  opt.spp = 64;
  Frame f = render_reference(scene, cam, settings, opt);
  float lo = 1;
  for (size_t p = 0; p < f.pixel_count(); ++p)
    if (f.atom_id[p] >= 0) lo = std::min(lo, f.ao[p]);
  EXPECT_LT(lo, 0.7f);
}

TEST(ReferenceRenderer, RejectsBadOptions) {
  EmbreeDevice dev;
  SceneGeometry g = two_spheres();
  EmbreeScene scene(dev, g);
  Scene settings = small_settings(8, 8);
  Camera cam = frame_sphere({0, 0, 0}, 6.0, settings.camera, 8, 8);
  RenderSpec opt;
  opt.spp = 0;
  EXPECT_THROW(render_reference(scene, cam, settings, opt), std::exception);
}

}  // namespace
}  // namespace ocular
