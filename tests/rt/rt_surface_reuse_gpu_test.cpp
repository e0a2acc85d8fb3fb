// rt::Backend keeps a Gaussian mesh, an SES patch set and the object-space AO volume from
// one frame to the next when their input is unchanged (common/base/last_built.h): crambin's
// SES and Gaussian surface rendered twice build once and give the same pixels; a moved
// atom or another isovalue rebuilds exactly what depends on it, with the image a backend
// that kept nothing renders. Skips without OpenCL and EGL unless OCULAR_REQUIRE_GPU=1.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <memory>

#include "common/render/framing.h"
#include "common/scene/default_scene.h"
#include "common/scene/representation.h"
#include "gpu/rt_backend.h"
#include "tests/support/rt_test_support.h"
#include "tests/support/test_paths.h"

namespace ocular {
namespace {

bool same_pixels(const Frame& a, const Frame& b) {
  return a.rgba.size() == b.rgba.size() && a.ao.size() == b.ao.size() &&
         std::memcmp(a.rgba.data(), b.rgba.data(), a.rgba.size() * sizeof(a.rgba[0])) == 0 &&
         std::memcmp(a.z.data(), b.z.data(), a.z.size() * sizeof(a.z[0])) == 0 &&
         std::memcmp(a.ao.data(), b.ao.data(), a.ao.size() * sizeof(a.ao[0])) == 0;
}

TEST(RtSurfaceReuseGpu, UnchangedSurfacesAreKeptAndAMovedAtomRebuildsWhatDependsOnIt) {
  REQUIRE_CL_AND_GL();
  const std::string pdb = test::scenes_dir() + "/structures/1crn.pdb";
  Scene scene = scene_for_structure(pdb, ReprType::Ses);
  load_scene_structures(scene);
  scene.image.width = 160;
  scene.image.height = 120;
  scene.ao.method = AoMethod::Object;
  scene.aovs.ao = true;
  SceneGeometry g = build_geometry(scene);
  Scene gauss = scene_for_structure(pdb, ReprType::Gaussian);
  load_scene_structures(gauss);
  g.gaussian_surfaces = build_geometry(gauss).gaussian_surfaces;
  ASSERT_EQ(g.ses_surfaces.size(), 1u);
  ASSERT_EQ(g.gaussian_surfaces.size(), 1u);
  const Camera cam = make_camera(scene, g);

  rt::Backend kept, fresh;
  rt::RtStats first_st, second_st;
  const Frame first = kept.render(g, cam, scene, scene.render, &first_st);
  EXPECT_EQ(first_st.gaussian_reused + first_st.ses_reused, 0u);
  EXPECT_FALSE(first_st.ao_volume_reused);
  const Frame second = kept.render(g, cam, scene, scene.render, &second_st);
  EXPECT_EQ(second_st.gaussian_reused, 1u);
  EXPECT_EQ(second_st.ses_reused, 1u);
  EXPECT_TRUE(second_st.ao_volume_reused);
  EXPECT_TRUE(same_pixels(first, second));
  EXPECT_EQ(second_st.mesh_triangles, first_st.mesh_triangles);
  EXPECT_EQ(second_st.density_s + second_st.mc_s, 0.0);  // nothing of the Gaussian surface ran
  std::printf("[crambin SES + Gaussian, object AO, %dx%d] first frame %.1f ms (SES build %.1f ms, density + MC "
              "%.1f ms, AO volume %.1f ms); second frame %.1f ms\n",
              cam.width(), cam.height(), first_st.total_s * 1e3, first_st.ses_build_s * 1e3,
              (first_st.density_s + first_st.mc_s) * 1e3, first_st.ao_volume_s * 1e3, second_st.total_s * 1e3);

  // Move one atom of the SES that is not on the bounds (the view's origin stays): the SES
  // and the AO volume (its proxies) are rebuilt, the Gaussian mesh is kept.
  SceneGeometry moved = g;
  const Bounds3d b = g.bounds();
  SesSurfacePrim& s = moved.ses_surfaces[0];
  size_t inner = 0;
  double best = -1;
  for (size_t i = 0; i < s.atoms.size(); ++i) {
    const Vec3d c = s.atoms[i].center, lo = c - b.lo, hi = b.hi - c;
    const double margin = std::min({lo.x, lo.y, lo.z, hi.x, hi.y, hi.z});
    if (margin > best) best = margin, inner = i;
  }
  ASSERT_GT(best, 5.0);
  s.atoms[inner].center.x += 0.3;
  ASSERT_TRUE(moved.bounds().lo == b.lo && moved.bounds().hi == b.hi);
  rt::RtStats st;
  const Frame after = kept.render(moved, cam, scene, scene.render, &st);
  EXPECT_EQ(st.gaussian_reused, 1u);
  EXPECT_EQ(st.ses_reused, 0u);
  EXPECT_FALSE(st.ao_volume_reused);
  EXPECT_TRUE(same_pixels(after, fresh.render(moved, cam, scene, scene.render)));

  // Another isovalue (a fatter Gaussian surface, the image changes): the mesh is rebuilt, the
  // SES kept.
  SceneGeometry fatter = moved;
  fatter.gaussian_surfaces[0].isovalue *= 0.5;
  ASSERT_TRUE(fatter.bounds().lo == b.lo && fatter.bounds().hi == b.hi);
  const Frame thick = kept.render(fatter, cam, scene, scene.render, &st);
  EXPECT_EQ(st.gaussian_reused, 0u);
  EXPECT_EQ(st.ses_reused, 1u);
  EXPECT_FALSE(same_pixels(thick, after));
  fresh.clear_kept();
  EXPECT_TRUE(same_pixels(thick, fresh.render(fatter, cam, scene, scene.render)));

  // clear_kept(): everything is built again.
  kept.clear_kept();
  kept.render(moved, cam, scene, scene.render, &st);
  EXPECT_EQ(st.gaussian_reused + st.ses_reused, 0u);
  EXPECT_FALSE(st.ao_volume_reused);
}

}  // namespace
}  // namespace ocular
