// The reference on explicit triangle meshes (Embree triangles, exact double re-hit):
// a tilted quad 1e5 A from the origin gives the analytic plane distance, the face normal
// (facing the viewer), vertex colors interpolated barycentrically and the nearest
// vertex's atom; an octahedron's silhouette and depth agree with the exact geometry; a
// mesh occludes AO rays; a bad index is an InputError.
#include <gtest/gtest.h>

#include <cmath>

#include "common/render/camera.h"
#include "common/base/error.h"
#include "cpu_ref/render/embree_scene.h"
#include "cpu_ref/render/ray_triangle.h"
#include "cpu_ref/render/reference_renderer.h"

namespace ocular {
namespace {

TriangleMesh quad(const Vec3d& origin) {
  TriangleMesh m;
  m.origin_A = origin;
  // The plane z = 0.25 x (tilted), over x, y in [-5, 5].
  m.positions = {{-5, -5, -1.25f}, {5, -5, 1.25f}, {5, 5, 1.25f}, {-5, 5, -1.25f}};
  const Vec3f n = {-0.25f / std::sqrt(1.0625f), 0, 1 / std::sqrt(1.0625f)};
  m.normals = {n, n, n, n};
  m.colors = {Rgb(1, 0, 0), Rgb(0, 1, 0), Rgb(0, 0, 1), Rgb(1, 1, 1)};
  m.atom_ids = {10, 11, 12, 13};
  m.indices = {0, 1, 2, 0, 2, 3};
  return m;
}

TEST(RayTriangle, HitsInsideMissesOutside) {
  TriangleHit h;
  const Vec3d a{0, 0, 0}, b{1, 0, 0}, c{0, 1, 0};
  ASSERT_TRUE(intersect_triangle({0.25, 0.25, 3}, {0, 0, -1}, a, b, c, 0, 10, &h));
  EXPECT_DOUBLE_EQ(h.t, 3);
  EXPECT_DOUBLE_EQ(h.u, 0.25);
  EXPECT_DOUBLE_EQ(h.v, 0.25);
  EXPECT_TRUE(intersect_triangle({0.25, 0.25, -3}, {0, 0, 1}, a, b, c, 0, 10, &h));  // back face
  EXPECT_FALSE(intersect_triangle({0.75, 0.75, 3}, {0, 0, -1}, a, b, c, 0, 10, &h));
  EXPECT_FALSE(intersect_triangle({0.25, 0.25, 3}, {0, 0, -1}, a, b, c, 0, 2, &h));  // beyond tmax
  EXPECT_FALSE(intersect_triangle({0.25, 0.25, 3}, {1, 0, 0}, a, b, c, 0, 10, &h));  // parallel
}

TEST(ReferenceMesh, TiltedQuadFarFromTheOrigin) {
  EmbreeDevice dev;
  for (const Vec3d o : {Vec3d{0, 0, 0}, Vec3d{1e5, -3e4, 2e4}}) {
    SceneGeometry g;
    EmbreeScene scene(dev, g, {quad(o)});
    for (const double x : {-3.0, 0.0, 1.5, 4.0})
      for (const double y : {-4.0, 0.5, 3.0}) {
        const Ray ray{o + Vec3d{x, y, 50}, {0, 0, -1}};
        SurfaceHit h;
        ASSERT_TRUE(scene.intersect(ray, 0, HUGE_VAL, &h)) << x << "," << y;
        EXPECT_NEAR(h.t, 50 - 0.25 * x, 1e-9) << x << "," << y;  // exact plane, not float traversal
        EXPECT_NEAR(h.normal.x, -0.25 / std::sqrt(1.0625), 1e-6);
        EXPECT_NEAR(h.normal.z, 1 / std::sqrt(1.0625), 1e-6);
        // Colors: barycentric blend; atom: the nearest vertex.
        EXPECT_GE(h.albedo.r + h.albedo.g + h.albedo.b, 0.99f);
        const int32_t expect_id = x > 0 ? (y > 0 ? 12 : 11) : (y > 0 ? 13 : 10);
        if (std::abs(x) > 1 && std::abs(y) > 1) {
          EXPECT_EQ(h.atom_id, expect_id) << x << "," << y;
        }
      }
    SurfaceHit h;
    EXPECT_FALSE(scene.intersect({o + Vec3d{6, 0, 50}, {0, 0, -1}}, 0, HUGE_VAL, &h));
    // Seen from below, the normal faces the viewer.
    ASSERT_TRUE(scene.intersect({o + Vec3d{0, 0, -50}, {0, 0, 1}}, 0, HUGE_VAL, &h));
    EXPECT_LT(h.normal.z, 0);
    // Occlusion: a segment through the quad is blocked, one beside it is not.
    EXPECT_TRUE(scene.occluded(o + Vec3d{0, 0, 10}, {0, 0, -1}, 0, 20));
    EXPECT_FALSE(scene.occluded(o + Vec3d{0, 0, 10}, {0, 0, -1}, 0, 5));
  }
}

TEST(ReferenceMesh, OctahedronCoverageAndDepth) {
  // The octahedron |x| + |y| + |z| <= 2 seen along -z (orthographic): the image is the
  // square |x| + |y| <= 2 and the depth is 20 - (2 - |x| - |y|).
  TriangleMesh m;
  m.positions = {{2, 0, 0}, {-2, 0, 0}, {0, 2, 0}, {0, -2, 0}, {0, 0, 2}, {0, 0, -2}};
  m.indices = {0, 2, 4, 2, 1, 4, 1, 3, 4, 3, 0, 4, 2, 0, 5, 1, 2, 5, 3, 1, 5, 0, 3, 5};
  SceneGeometry g;
  EmbreeDevice dev;
  EmbreeScene scene(dev, g, {m});
  const int W = 40, H = 40;
  Camera cam(Projection::Orthographic, {0, 0, 20}, {0, 0, 0}, {0, 1, 0}, 30, 5.0, W, H);
  Scene settings;
  settings.image.width = W;
  settings.image.height = H;
  settings.ao.method = AoMethod::None;
  RenderSpec opt;
  opt.spp = 1;
  opt.min_spp = 1;
  const Frame f = render_reference(scene, cam, settings, opt);
  int checked = 0;
  for (int j = 0; j < H; ++j)
    for (int i = 0; i < W; ++i) {
      const Ray r = cam.generate_ray(i + 0.5, j + 0.5);
      const double s = std::abs(r.origin.x) + std::abs(r.origin.y);
      const size_t p = size_t(j) * W + i;
      if (std::abs(s - 2) < 1e-3) continue;  // on the silhouette
      ASSERT_EQ(f.atom_id[p] >= 0, s < 2) << i << "," << j;
      if (s < 2) {
        EXPECT_NEAR(f.z[p], 20 - (2 - s), 1e-4) << i << "," << j;
        ++checked;
      }
    }
  EXPECT_GT(checked, 400);  // the square covers 8 / 0.125^2 = 512 pixels
}

TEST(ReferenceMesh, BadIndexIsAnInputError) {
  TriangleMesh m = quad({0, 0, 0});
  m.indices[5] = 7;
  SceneGeometry g;
  EmbreeDevice dev;
  EXPECT_THROW(EmbreeScene(dev, g, {m}), InputError);
}

}  // namespace
}  // namespace ocular
