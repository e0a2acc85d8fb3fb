// The rt backend draws Gaussian surfaces (density -> marching cubes -> mesh pass) into the
// same G-buffer as the glyphs: a single atom's surface against a spacefill sphere of the
// closed-form radius R = alpha sqrt(-2 ln I), through Backend with every AO method
// (coverage IoU, depth, normals, atom ids via validate/metrics/image_metrics.h compare_frames),
// far from the origin, and surfaces mixed with glyphs. Skips without OpenCL and EGL
// unless OCULAR_REQUIRE_GPU=1.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>

#include "common/render/camera.h"
#include "common/scene/default_scene.h"
#include "common/scene/representation.h"
#include "common/render/framing.h"
#include "gpu/compute/cl_context.h"
#include "gpu/raster/egl_context.h"
#include "gpu/rt_backend.h"
#include "tests/support/gpu_test_support.h"
#include "tests/support/rt_test_support.h"
#include "validate/metrics/image_metrics.h"
#include "tests/support/test_paths.h"

using namespace ocular;

namespace {


rt::Backend& backend() {
  static std::unique_ptr<rt::Backend> b = std::make_unique<rt::Backend>();
  return *b;
}

Scene settings(int w, int h) {
  Scene s;
  s.image.width = w;
  s.image.height = h;
  s.image.background = Rgb(0.2f, 0.3f, 0.4f);
  return s;
}

struct Pair {
  SceneGeometry surface, sphere;
  double R = 0, H = 0;
};

Pair single_atom(Vec3d c, double alpha = 1.7, double iso = 0.5) {
  Pair p;
  p.R = single_atom_isosurface_radius_A(alpha, iso);
  p.H = p.R / 10;
  GaussianSurfacePrim s;
  s.atoms.push_back({c, alpha, Rgb(0.7f, 0.3f, 0.2f), 5});
  s.isovalue = iso;
  s.grid_spacing_A = p.H;
  p.surface.gaussian_surfaces.push_back(s);
  p.sphere.spheres.push_back({c, p.R, Rgb(0.7f, 0.3f, 0.2f), 5});
  return p;
}

Camera camera_at(Vec3d c, Projection proj, int w, int h) {
  return Camera(proj, c + Vec3d{3, 4, 12}, c, {0, 1, 0}, 30.0, 7.0, w, h);
}

TEST(RtGaussianSurfaceGpu, SingleAtomMatchesTheSphereOfItsRadius) {
  REQUIRE_CL_AND_GL();
  for (Vec3d c : {Vec3d{0.3, -0.2, 0.1}, Vec3d{1e5, -1e5, 1e5}})
    for (Projection proj : {Projection::Perspective, Projection::Orthographic}) {
      SCOPED_TRACE("center x " + std::to_string(c.x) + (proj == Projection::Orthographic ? " ortho" : " persp"));
      const Pair p = single_atom(c);
      const Camera cam = camera_at(c, proj, 160, 120);
      Scene s = settings(160, 120);
      for (AoMethod m : {AoMethod::None, AoMethod::Object, AoMethod::Screen}) {
        rt::RtStats st;
        backend().clear_kept();  // the mesh is built for this frame, not kept from the last
        const Frame mesh = backend().render(p.surface, cam, test::with_ao(s, m), s.render, &st);
        const Frame glyph = backend().render(p.sphere, cam, test::with_ao(s, m), s.render);
        EXPECT_GT(st.mesh_triangles, 1000u);
        EXPECT_GT(st.density_s, 0.0);
        EXPECT_GT(st.mc_s, 0.0);
        const validate::ImageMetrics im = validate::compare_frames(glyph, mesh);
        ASSERT_TRUE(im.coverage_iou && im.depth_max_A && im.normal_p99_deg);
        EXPECT_GE(*im.coverage_iou, 0.99);
        EXPECT_GT(im.compared_px, 2000u);
        // Marching cubes puts vertices on the sphere to O(H^2 / R) and chords lie inside
        // it by at most (edge length)^2 / (8 R); the Z difference stays of order H^2.
        EXPECT_LT(*im.depth_max_A, p.H * p.H) << "H = " << p.H;
        EXPECT_LT(*im.depth_mae_A, 0.2 * p.H * p.H);
        EXPECT_LT(*im.normal_p99_deg, 3.0);
        if (m != AoMethod::Screen) {  // one isolated surface: no occlusion in either
          ASSERT_TRUE(im.ao_mae);
          EXPECT_LT(*im.ao_mae, 1e-3) << to_string(m);
        }
        size_t ids = 0;
        for (size_t q = 0; q < mesh.pixel_count(); ++q)
          if (mesh.atom_id[q] >= 0) {
            EXPECT_EQ(mesh.atom_id[q], 5);
            ++ids;
          }
        EXPECT_GT(ids, 2000u);
      }
    }
}

TEST(RtGaussianSurfaceGpu, CrambinSurfaceRendersWithGlyphsAndEveryAoMethod) {
  REQUIRE_CL_AND_GL();
  Scene scene = scene_for_structure(test::scenes_dir() + "/structures/1crn.pdb", ReprType::Gaussian);
  load_scene_structures(scene);
  scene.image.width = 128;
  scene.image.height = 96;
  SceneGeometry g = build_geometry(scene);
  ASSERT_EQ(g.gaussian_surfaces.size(), 1u);
  // A glyph in front of the surface hides part of it.
  const Camera cam = make_camera(scene, g);
  const Vec3d front = cam.eye() + cam.forward() * 10.0;
  g.spheres.push_back({front, 1.0, Rgb(1, 1, 1), 100000});
  for (AoMethod m : {AoMethod::None, AoMethod::Object, AoMethod::Screen, AoMethod::Darkening}) {
    rt::RtStats st;
    const Frame f = backend().render(g, cam, test::with_ao(scene, m), scene.render, &st);
    size_t surface_px = 0, glyph_px = 0;
    for (size_t q = 0; q < f.pixel_count(); ++q) {
      if (f.atom_id[q] == 100000) ++glyph_px;
      else if (f.atom_id[q] >= 0) ++surface_px;
      if (f.atom_id[q] >= 0) {
        ASSERT_TRUE(std::isfinite(f.z[q]));
        ASSERT_GE(f.ao[q], 0.0f);
        ASSERT_LE(f.ao[q], 1.0f);
      }
    }
    EXPECT_GT(surface_px, f.pixel_count() / 5) << to_string(m);
    EXPECT_GT(glyph_px, 10u) << "the glyph in front occludes the surface";
    EXPECT_GT(st.mesh_triangles, 5000u);
    if (m == AoMethod::Object) {
      double mean = 0;
      for (size_t q = 0; q < f.pixel_count(); ++q)
        if (f.atom_id[q] >= 0 && f.atom_id[q] != 100000) mean += f.ao[q];
      mean /= double(surface_px);
      EXPECT_LT(mean, 0.99) << "the surface's atoms occlude each other";
      EXPECT_GT(mean, 0.2);
    }
  }
}

}  // namespace
