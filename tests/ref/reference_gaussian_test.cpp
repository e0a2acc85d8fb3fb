// The reference renderer on Gaussian density surfaces: a single atom's surface is the
// sphere of radius alpha sqrt(-2 ln I), so it must render like that sphere (coverage,
// depth, normals, AO), 1e5 A from the origin too; AO rays must see the surface.
#include <gtest/gtest.h>

#include <cmath>

#include "common/render/camera.h"
#include "common/scene/scene.h"
#include "cpu_ref/render/embree_scene.h"
#include "cpu_ref/render/reference_renderer.h"

namespace ocular {
namespace {

GaussianSurfacePrim one_atom(const Vec3d& c, double alpha, double iso, int32_t id) {
  GaussianSurfacePrim s;
  s.atoms.push_back({c, alpha, Rgb(0.2f, 0.6f, 0.3f), id});
  s.isovalue = iso;
  return s;
}

Scene settings(int w, int h) {
  Scene s;
  s.image.width = w;
  s.image.height = h;
  return s;
}

TEST(ReferenceGaussian, SingleAtomRendersLikeTheSphereOfSameRadius) {
  EmbreeDevice dev;
  const double alpha = 1.7, iso = 0.5;
  const double R = alpha * std::sqrt(-2 * std::log(iso));
  const Scene st = settings(48, 40);
  for (const Vec3d c : {Vec3d{0.5, -1, 2}, Vec3d{1e5, 2e4, -3e4}}) {
    SceneGeometry gs, gg;
    gs.spheres.push_back({c, R, Rgb(0.2f, 0.6f, 0.3f), 3});
    gg.gaussian_surfaces.push_back(one_atom(c, alpha, iso, 3));
    EmbreeScene ss(dev, gs), sg(dev, gg);
    const int W = 48, H = 40;
    Camera cam(Projection::Perspective, c + Vec3d{3, 4, 12}, c, {0, 1, 0}, 30, 50, W, H);
    RenderSpec opt;
    opt.spp = 2;
    const Frame fs = render_reference(ss, cam, st, opt);
    const Frame fg = render_reference(sg, cam, st, opt);
    int covered = 0;
    for (int j = 0; j < H; ++j)
      for (int i = 0; i < W; ++i) {
        const size_t p = size_t(j) * W + i;
        ASSERT_EQ(fs.atom_id[p], fg.atom_id[p]) << i << "," << j;
        if (fs.atom_id[p] < 0) continue;
        ++covered;
        // Exact depths of both, compared in double through the scenes (the frame stores float).
        const Ray ray = cam.generate_ray(i + 0.5, j + 0.5);
        SurfaceHit hs, hg;
        ASSERT_TRUE(ss.intersect(ray, 0, HUGE_VAL, &hs));
        ASSERT_TRUE(sg.intersect(ray, 0, HUGE_VAL, &hg));
        EXPECT_NEAR(hg.t, hs.t, 1e-6) << i << "," << j;
        EXPECT_NEAR(dot(hg.normal, hs.normal), 1.0, 1e-9) << i << "," << j;
        EXPECT_EQ(hg.atom_id, 3);
        EXPECT_NEAR(hg.albedo.g, 0.6f, 1e-6);
        EXPECT_NEAR(fs.z[p], fg.z[p], 1e-6 * fs.z[p]);
      }
    EXPECT_GT(covered, 200);
  }
}

TEST(ReferenceGaussian, AoRaysSeeTheSurface) {
  // A sphere resting against a Gaussian blob: its AO near the contact matches the scene
  // where the blob is replaced by the sphere of the same radius (same random streams).
  EmbreeDevice dev;
  const double alpha = 1.5, iso = 0.4;
  const double R = alpha * std::sqrt(-2 * std::log(iso));
  SceneGeometry ga, gb;
  ga.spheres.push_back({{0, 0, 0}, 1.5, Rgb(1, 1, 1), 0});
  gb.spheres.push_back({{0, 0, 0}, 1.5, Rgb(1, 1, 1), 0});
  ga.spheres.push_back({{1.5 + R + 0.1, 0, 0}, R, Rgb(1, 1, 1), 1});
  gb.gaussian_surfaces.push_back(one_atom({1.5 + R + 0.1, 0, 0}, alpha, iso, 1));
  EmbreeScene sa(dev, ga), sb(dev, gb);
  const int W = 40, H = 30;
  Scene st = settings(W, H);
  Camera cam = frame_sphere({1.5, 0, 0}, 4.5, st.camera, W, H);
  RenderSpec opt;
  opt.spp = 8;
  const Frame fa = render_reference(sa, cam, st, opt);
  const Frame fb = render_reference(sb, cam, st, opt);
  double occluded = 0, diff = 0;
  int n = 0;
  for (size_t p = 0; p < fa.pixel_count(); ++p) {
    ASSERT_EQ(fa.atom_id[p], fb.atom_id[p]) << p;
    if (fa.atom_id[p] < 0) continue;
    ++n;
    occluded += 1.0 - fb.ao[p];
    diff += std::fabs(fa.ao[p] - fb.ao[p]);
  }
  ASSERT_GT(n, 100);
  EXPECT_GT(occluded / n, 0.01);  // the blob occludes the sphere and itself
  EXPECT_LT(diff / n, 1e-3);      // and exactly as the equivalent sphere does
}

TEST(ReferenceGaussian, EmptySurfacesRenderNothing) {
  EmbreeDevice dev;
  SceneGeometry g;
  g.gaussian_surfaces.push_back(one_atom({0, 0, 0}, 1.0, 1.5, 0));  // isovalue above max D
  g.gaussian_surfaces.push_back(GaussianSurfacePrim{});               // no atoms
  EmbreeScene s(dev, g);
  SurfaceHit h;
  EXPECT_FALSE(s.intersect(Ray{{0, 0, -10}, {0, 0, 1}}, 0, HUGE_VAL, &h));
  EXPECT_FALSE(s.occluded({0, 0, -10}, {0, 0, 1}, 0, HUGE_VAL));
}

}  // namespace
}  // namespace ocular
