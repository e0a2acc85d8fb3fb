// LastBuilt (common/base/last_built.h): the kept result is returned only for an input equal
// to the kept one, a changed input builds again, and a build that throws keeps nothing.
#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

#include "common/base/last_built.h"
#include "common/scene/geometry.h"

namespace ocular {
namespace {

TEST(LastBuilt, KeepsTheResultForAnEqualInputOnly) {
  LastBuilt<std::vector<int>, int> kept;
  int builds = 0;
  auto sum = [&](const std::vector<int>& v) {
    return [&builds, &v] {
      ++builds;
      int s = 0;
      for (int x : v) s += x;
      return s;
    };
  };
  bool reused = true;
  const std::vector<int> a{1, 2, 3}, b{1, 2, 4};
  EXPECT_EQ(kept.get(a, sum(a), &reused), 6);
  EXPECT_FALSE(reused);
  EXPECT_EQ(kept.get(a, sum(a), &reused), 6);
  EXPECT_TRUE(reused);
  EXPECT_EQ(builds, 1);
  EXPECT_EQ(kept.get(b, sum(b), &reused), 7);
  EXPECT_FALSE(reused);
  EXPECT_EQ(kept.get(a, sum(a), &reused), 6);  // only the last input is kept
  EXPECT_FALSE(reused);
  EXPECT_EQ(builds, 3);
  kept.clear();
  EXPECT_TRUE(kept.empty());
  EXPECT_EQ(kept.get(a, sum(a), &reused), 6);
  EXPECT_FALSE(reused);
}

TEST(LastBuilt, AThrowingBuildKeepsNothing) {
  LastBuilt<int, int> kept;
  EXPECT_EQ(kept.get(1, [] { return 10; }), 10);
  EXPECT_THROW(kept.get(2, []() -> int { throw std::runtime_error("bad"); }), std::runtime_error);
  EXPECT_TRUE(kept.empty());
  bool reused = true;
  EXPECT_EQ(kept.get(1, [] { return 11; }, &reused), 11);  // 1 was dropped with the failed build
  EXPECT_FALSE(reused);
}

// The geometry's equality sees every field a build depends on.
TEST(LastBuilt, SurfaceEqualitySeesEveryField) {
  SesSurfacePrim s;
  s.atoms.push_back({{1, 2, 3}, 1.7, Rgb(0.5f, 0.5f, 0.5f), 7});
  s.atoms.push_back({{2.5, 2, 3}, 1.5, Rgb(0.5f, 0.5f, 0.5f), 8});
  SesSurfacePrim t = s;
  EXPECT_TRUE(s == t);
  t.atoms[1].center.z = std::nextafter(3.0, 4.0);
  EXPECT_FALSE(s == t);
  t = s;
  t.atoms[0].radius_A = 1.8;
  EXPECT_FALSE(s == t);
  t = s;
  t.atoms[0].color = Rgb(0.5f, 0.5f, 0.6f);
  EXPECT_FALSE(s == t);
  t = s;
  t.atoms[0].atom_id = 9;
  EXPECT_FALSE(s == t);
  t = s;
  t.probe_A = 1.5;
  EXPECT_FALSE(s == t);
  t = s;
  t.atoms.pop_back();
  EXPECT_FALSE(s == t);

  GaussianSurfacePrim g;
  g.atoms.push_back({{1, 2, 3}, 1.2, Rgb(0.5f, 0.5f, 0.5f), 7});
  GaussianSurfacePrim h = g;
  EXPECT_TRUE(g == h);
  for (int f = 0; f < 5; ++f) {
    h = g;
    if (f == 0) h.isovalue = 0.4;
    if (f == 1) h.grid_spacing_A = 0.5;
    if (f == 2) h.cutoff_sigmas = 3;
    if (f == 3) h.atoms[0].alpha_A = 1.3;
    if (f == 4) h.atoms[0].center.x = 1.5;
    EXPECT_FALSE(g == h) << f;
  }

  SceneGeometry x;
  x.spheres.push_back({{0, 0, 0}, 1.0, Rgb(1, 1, 1), 0});
  x.cylinders.push_back({{0, 0, 0}, {1, 0, 0}, 0.2, Rgb(1, 1, 1), 0, true, false});
  SceneGeometry y = x;
  EXPECT_TRUE(x == y);
  y.cylinders[0].cap1 = true;
  EXPECT_FALSE(x == y);
  y = x;
  y.spheres[0].radius = 1.1;
  EXPECT_FALSE(x == y);
  y = x;
  y.ses_surfaces.push_back(s);
  EXPECT_FALSE(x == y);
}

}  // namespace
}  // namespace ocular
