// ref::Backend keeps a solvent excluded surface from one render to the next when its
// input (atoms, probe, the scene's origin shift) is unchanged (cpu_ref/render/embree_scene.h
// SesPatchCache): the kept surface renders exactly what a rebuilt one does, a changed
// input (a moved atom, another probe) is built again, and clear_kept() forgets.
#include <gtest/gtest.h>

#include <cstring>

#include "common/render/camera.h"
#include "common/scene/scene.h"
#include "cpu_ref/ref_backend.h"

namespace ocular {
namespace {

SceneGeometry three_atoms(double probe, double z2 = 0) {
  SceneGeometry g;
  SesSurfacePrim s;
  s.probe_A = probe;
  s.atoms.push_back({{0, 0, 0}, 1.7, Rgb(0.8f, 0.3f, 0.3f), 0});
  s.atoms.push_back({{2.6, 0, 0}, 1.6, Rgb(0.3f, 0.8f, 0.3f), 1});
  s.atoms.push_back({{1.3, 2.2, z2}, 1.5, Rgb(0.3f, 0.3f, 0.8f), 2});
  g.ses_surfaces.push_back(s);
  // A sphere far from the surface, so that the scene's bounds (and its origin shift) do
  // not follow a small move of the SES atoms.
  g.spheres.push_back({{1.3, 1.0, -12}, 1.0, Rgb(1, 1, 1), 3});
  g.spheres.push_back({{1.3, 1.0, 12}, 1.0, Rgb(1, 1, 1), 4});
  g.spheres.push_back({{-12, 1.0, 0}, 1.0, Rgb(1, 1, 1), 5});
  g.spheres.push_back({{14, 1.0, 0}, 1.0, Rgb(1, 1, 1), 6});
  g.spheres.push_back({{1.3, -12, 0}, 1.0, Rgb(1, 1, 1), 7});
  g.spheres.push_back({{1.3, 14, 0}, 1.0, Rgb(1, 1, 1), 8});
  return g;
}

Scene settings() {
  Scene s;
  s.image.width = 64;
  s.image.height = 48;
  s.ao.method = AoMethod::None;
  s.render.spp = 1;
  s.render.min_spp = 1;
  return s;
}

Camera camera() { return Camera(Projection::Perspective, {1.3, 1.0, 25}, {1.3, 1.0, 0}, {0, 1, 0}, 30.0, 7.0, 64, 48); }

bool same_pixels(const Frame& a, const Frame& b) {
  return a.rgba.size() == b.rgba.size() && a.z.size() == b.z.size() &&
         std::memcmp(a.rgba.data(), b.rgba.data(), a.rgba.size() * sizeof(a.rgba[0])) == 0 &&
         std::memcmp(a.z.data(), b.z.data(), a.z.size() * sizeof(a.z[0])) == 0 &&
         std::memcmp(a.atom_id.data(), b.atom_id.data(), a.atom_id.size() * sizeof(a.atom_id[0])) == 0;
}

TEST(ReferenceSurfaceReuse, AnUnchangedSurfaceIsKeptAndRendersTheSame) {
  ref::Backend kept, fresh;
  const Scene s = settings();
  const Camera cam = camera();
  const SceneGeometry a = three_atoms(1.4), moved = three_atoms(1.4, 0.05), other_probe = three_atoms(2.0);
  ref::Stats st;
  const Frame first = kept.render(a, cam, s, s.render, &st);
  EXPECT_EQ(st.ses_reused, 0u);
  const Frame second = kept.render(a, cam, s, s.render, &st);
  EXPECT_EQ(st.ses_reused, 1u);
  EXPECT_TRUE(same_pixels(first, second));

  // A moved atom (the bounds, so the origin shift, unchanged) and another probe: built again,
  // and the image is the one a backend that never saw `a` renders.
  for (const SceneGeometry* g : {&moved, &other_probe}) {
    const Frame k = kept.render(*g, cam, s, s.render, &st);
    EXPECT_EQ(st.ses_reused, 0u);
    EXPECT_FALSE(same_pixels(k, first));
    fresh.clear_kept();
    EXPECT_TRUE(same_pixels(k, fresh.render(*g, cam, s, s.render)));
  }
  // Only the last surface is kept: back to `a` builds again, and gives the first image.
  EXPECT_TRUE(same_pixels(kept.render(a, cam, s, s.render, &st), first));
  EXPECT_EQ(st.ses_reused, 0u);
  kept.clear_kept();
  kept.render(a, cam, s, s.render, &st);
  EXPECT_EQ(st.ses_reused, 0u);
}

}  // namespace
}  // namespace ocular
