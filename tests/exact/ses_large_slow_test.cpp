// The SES of large structures (issue 6, item 7): GroEL-GroES 1AON (~59k atoms, in
// scenes/structures) and the 165k-atom ribosome 6ZU5 (../shared/data, skipped when absent):
// the Contour-Buildup and the exact area and volume finish with finite, positive values;
// the reference renders the surface with no NaN or infinite depth or normal, and every
// pixel the van der Waals spheres cover is covered by the SES in front of them.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>

#include "common/render/camera.h"
#include "common/chem/protor_radii.h"
#include "common/scene/representation.h"
#include "common/render/framing.h"
#include "cpu_ref/exact/ses_area.h"
#include "common/chem/structure_io.h"
#include "cpu_ref/render/embree_scene.h"
#include "tests/support/test_paths.h"

namespace ocular {
namespace {

void check_large(const std::string& path) {
  Structure s = load_structure(path);
  const ProtorAtoms atoms = protor_atoms(s);
  const std::vector<Vec3d>& c = atoms.centers;
  const std::vector<double>& r = atoms.radii_A;
  SceneGeometry ses, vdw;
  SesSurfacePrim surf;
  for (size_t k = 0; k < c.size(); ++k) {
    surf.atoms.push_back({c[k], r[k], Rgb(0.7f, 0.7f, 0.7f), int32_t(k)});
    vdw.spheres.push_back({c[k], r[k], Rgb(), int32_t(k)});
  }
  ses.ses_surfaces.push_back(surf);
  const auto t0 = std::chrono::steady_clock::now();
  const SesArea a = ses_area(c, r, 1.4);
  const double t_area = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("{\"test\":\"ses_large\",\"structure\":\"%s\",\"atoms\":%zu,\"area_A2\":%.4f,\"volume_A3\":%.4f,"
              "\"time_s\":%.3f}\n",
              path.c_str(), c.size(), a.total_A2, a.volume_A3, t_area);
  ASSERT_TRUE(std::isfinite(a.total_A2) && std::isfinite(a.volume_A3));
  EXPECT_GT(a.total_A2, 0);
  EXPECT_GT(a.volume_A3, 0);
  double per_atom = 0;
  for (double x : a.per_atom_A2) per_atom += x;
  EXPECT_NEAR(per_atom, a.total_A2, 1e-9 * a.total_A2);

  EmbreeDevice dev;
  EmbreeScene es(dev, ses), ev(dev, vdw);
  Scene sc;
  sc.image.width = 96;
  sc.image.height = 72;
  const Camera cam = make_camera(sc, vdw);
  int covered = 0, nonfinite = 0, uncovered_vdw = 0, behind = 0;
  for (int j = 0; j < 72; ++j)
    for (int i = 0; i < 96; ++i) {
      const Ray ray = cam.generate_ray(i + 0.5, j + 0.5);
      SurfaceHit h, hv;
      const bool hit = es.intersect(ray, 0, HUGE_VAL, &h);
      bool hit_v = ev.intersect(ray, 0, HUGE_VAL, &hv);
      if (hit_v) {  // Embree's spheres are padded by 1e-6 relative: keep exact hits only
        const Vec3d cc = c[size_t(hv.atom_id)];
        const double rr = r[size_t(hv.atom_id)];
        const Vec3d f = ray.origin - cc;
        hit_v = length2(f - ray.dir * dot(f, ray.dir)) < rr * rr;
      }
      if (hit) {
        ++covered;
        nonfinite += !(std::isfinite(h.t) && is_finite(h.normal) && std::fabs(length(h.normal) - 1) < 1e-9);
      }
      if (hit_v && !hit) ++uncovered_vdw;
      if (hit_v && hit && h.t > hv.t + 1e-7) ++behind;
    }
  EXPECT_GT(covered, 96 * 72 / 4);
  EXPECT_EQ(nonfinite, 0);
  EXPECT_EQ(uncovered_vdw, 0);
  EXPECT_EQ(behind, 0);
}

TEST(SesLarge, GroEL_1AON) { check_large(test::scenes_dir() + "/structures/1aon.pdb.gz"); }

TEST(SesLarge, Ribosome_6ZU5) {
  const std::string dir = test::shared_data_dir();
  const std::string path = dir + "/structures/mmcif_6zu5.cif.gz";
  if (dir.empty() || !test::file_exists(path)) GTEST_SKIP() << "../shared/data/structures/mmcif_6zu5.cif.gz is absent";
  check_large(path);
}

}  // namespace
}  // namespace ocular
