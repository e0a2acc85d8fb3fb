// Float against double at the extremes (issue 6, item 7): crambin's SES rendered by rt
// (OpenCL Contour-Buildup and GLSL ray casting in single precision) and by the reference
// (double precision) with the molecule 0 to 1e6 A from the origin, and at probe radii 0.01
// to 10 A. Both work in coordinates relative to the molecule, so rt's artifact counts
// (holes, speckles, non-finite pixels) must stay 0 and its depth error float-sized at every
// offset. One JSON line per case with the counts.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>

#include "common/render/camera.h"
#include "common/chem/protor_radii.h"
#include "common/scene/representation.h"
#include "common/render/framing.h"
#include "common/chem/structure_io.h"
#include "cpu_ref/render/embree_scene.h"
#include "cpu_ref/render/reference_renderer.h"
#include "gpu/rt_backend.h"
#include "tests/support/rt_test_support.h"
#include "tests/support/test_paths.h"
#include "validate/metrics/image_metrics.h"

namespace ocular {
namespace {

rt::Backend& backend() {
  static std::unique_ptr<rt::Backend> b = std::make_unique<rt::Backend>();
  return *b;
}

// Both backends at 200 x 150, 1 sample, no AO, camera framing the surface; rt against ref.
validate::ImageMetrics rt_against_ref(const SceneGeometry& g, rt::RtStats* st = nullptr) {
  Scene sc;
  sc.image.width = 200;
  sc.image.height = 150;
  sc.ao.method = AoMethod::None;
  const Camera cam = make_camera(sc, g);
  EmbreeDevice dev;
  EmbreeScene es(dev, g);
  RenderSpec ro;
  ro.spp = 1;
  ro.min_spp = 1;
  ro.ao_rays_per_sample = 1;
  const Frame ref = render_reference(es, cam, sc, ro);
  const Frame rt = backend().render(g, cam, test::with_ao(sc, AoMethod::None), sc.render, st);
  return validate::compare_frames(ref, rt);
}

struct Case {
  double probe;
  double offset;
};

class RtSesOffsets : public ::testing::TestWithParam<Case> {};

TEST_P(RtSesOffsets, NoArtifactsFloatAgainstDouble) {
  REQUIRE_CL_AND_GL();
  const Case cs = GetParam();
  const Structure s = load_structure(test::scenes_dir() + "/structures/1crn.pdb");
  SceneGeometry g;
  SesSurfacePrim surf;
  surf.probe_A = cs.probe;
  const Vec3d off{cs.offset, -0.5 * cs.offset, 0.25 * cs.offset};
  for (size_t i = 0; i < s.atom_count(); ++i)
    surf.atoms.push_back({s.position[i] + off, s.vdw_radius_A[i], Rgb(0.7f, 0.6f, 0.5f), int32_t(i)});
  g.ses_surfaces.push_back(surf);
  const validate::ImageMetrics m = rt_against_ref(g);
  ASSERT_TRUE(m.depth_p99_A && m.holes_px && m.speckles_px && m.nonfinite_px && m.coverage_iou);
  std::printf("{\"test\":\"rt_ses_offsets\",\"probe_A\":%g,\"offset_A\":%g,\"coverage_iou\":%.6f,\"depth_p99_A\":%.3g,"
              "\"depth_max_A\":%.3g,\"normal_p99_deg\":%.3g,\"holes_px\":%g,\"speckles_px\":%g,\"nonfinite_px\":%g}\n",
              cs.probe, cs.offset, *m.coverage_iou, *m.depth_p99_A, *m.depth_max_A, *m.normal_p99_deg, *m.holes_px,
              *m.speckles_px, *m.nonfinite_px);
  EXPECT_GT(m.compared_px, 5000u);
  EXPECT_EQ(*m.nonfinite_px, 0);
  EXPECT_EQ(*m.holes_px, 0);
  EXPECT_EQ(*m.speckles_px, 0);
  EXPECT_GE(*m.coverage_iou, 0.999);
  EXPECT_LT(*m.depth_p99_A, 1e-3);
}

INSTANTIATE_TEST_SUITE_P(ProbesAndOffsets, RtSesOffsets,
                         ::testing::Values(Case{1.4, 0}, Case{1.4, 1e4}, Case{1.4, 1e5}, Case{1.4, 1e6}, Case{0.01, 0},
                                           Case{0.5, 0}, Case{3.0, 0}, Case{10.0, 0}, Case{10.0, 1e6}));

// GroEL-GroES (1AON, ~59k atoms, ProtOr radii, FreeSASA's atoms): the same, at one size.
TEST(RtSesLarge, GroEL_1AON_NoArtifacts) {
  REQUIRE_CL_AND_GL();
  const Structure s = load_structure(test::scenes_dir() + "/structures/1aon.pdb.gz");
  const ProtorAtoms atoms = protor_atoms(s);
  SceneGeometry g;
  SesSurfacePrim surf;
  for (size_t k = 0; k < atoms.centers.size(); ++k)
    surf.atoms.push_back({atoms.centers[k], atoms.radii_A[k], Rgb(0.7f, 0.6f, 0.5f), int32_t(atoms.index[k])});
  g.ses_surfaces.push_back(surf);
  rt::RtStats st;
  const validate::ImageMetrics m = rt_against_ref(g, &st);
  ASSERT_TRUE(m.depth_p99_A && m.holes_px && m.speckles_px && m.nonfinite_px && m.coverage_iou);
  std::printf("{\"test\":\"rt_ses_1aon\",\"atoms\":%zu,\"coverage_iou\":%.6f,\"depth_p99_A\":%.3g,\"depth_max_A\":%.3g,"
              "\"holes_px\":%g,\"speckles_px\":%g,\"nonfinite_px\":%g,\"rt_ses_build_s\":%.3f}\n",
              surf.atoms.size(), *m.coverage_iou, *m.depth_p99_A, *m.depth_max_A, *m.holes_px, *m.speckles_px,
              *m.nonfinite_px, st.ses_build_s);
  EXPECT_GT(m.compared_px, 10000u);
  EXPECT_EQ(*m.nonfinite_px, 0);
  EXPECT_EQ(*m.holes_px, 0);
  EXPECT_EQ(*m.speckles_px, 0);
  EXPECT_GE(*m.coverage_iou, 0.999);
  EXPECT_LT(*m.depth_p99_A, 1e-3);
}

}  // namespace
}  // namespace ocular
