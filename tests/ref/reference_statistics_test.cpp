// The reference's statistical machinery, end to end (issue 4, item 7): two reference
// renders with independent seeds pass the per-pixel AO Z-test (validate/metrics/image_metrics.h:
// two-sided, Benjamini–Hochberg) at the stated level; the reported standard errors are
// calibrated (z² averages about 1, or less: stratified sampling beats its iid estimate);
// a render with a bias of a few standard errors fails.
#include <gtest/gtest.h>

#include <cmath>

#include "common/scene/default_scene.h"
#include "common/scene/representation.h"
#include "common/render/framing.h"
#include "cpu_ref/render/embree_scene.h"
#include "cpu_ref/render/reference_renderer.h"
#include "tests/support/test_paths.h"
#include "validate/metrics/image_metrics.h"

namespace ocular {
namespace {

class ReferenceStatistics : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    Scene scene = scene_for_structure(test::scenes_dir() + "/structures/1crn.pdb", ReprType::Spacefill);
    scene.image.width = 80;
    scene.image.height = 60;
    load_scene_structures(scene);
    const SceneGeometry g = build_geometry(scene);
    const Camera cam = make_camera(scene, g);
    EmbreeDevice device;
    EmbreeScene embree(device, g);
    RenderSpec o;
    o.spp = 32;
    o.ao_rays_per_sample = 2;
    o.min_spp = 32;
    for (uint64_t seed : {11u, 12u, 13u}) {
      o.seed = seed;
      frames_.push_back(render_reference(embree, cam, scene, o));
    }
  }
  static std::vector<Frame> frames_;
};
std::vector<Frame> ReferenceStatistics::frames_;

validate::ImageMetrics z_test(const Frame& a, const Frame& b, double alpha) {
  validate::CompareOptions c;
  c.z_alpha = alpha;
  return validate::compare_frames(a, b, c);
}

TEST_F(ReferenceStatistics, IndependentSeedsPassAtTheStatedLevel) {
  // Under the global null (same distribution everywhere) BH controls the probability of
  // any rejection at alpha; three pairs at three levels.
  for (double alpha : {0.01, 0.05, 0.2})
    for (auto [i, j] : {std::pair{0, 1}, std::pair{0, 2}, std::pair{1, 2}}) {
      const validate::ImageMetrics m = z_test(frames_[size_t(i)], frames_[size_t(j)], alpha);
      ASSERT_GT(m.compared_px, 1000u);
      EXPECT_LE(*m.ao_z_reject_fraction, alpha) << "alpha " << alpha << " seeds " << i << "," << j;
      EXPECT_LT(std::abs(*m.ao_bias), 0.005);
    }
}

TEST_F(ReferenceStatistics, StandardErrorsAreCalibrated) {
  const Frame &a = frames_[0], &b = frames_[1];
  const std::vector<uint8_t> cov = validate::coverage(a);
  double sum_z2 = 0;
  size_t n = 0;
  for (size_t p = 0; p < a.pixel_count(); ++p) {
    if (!cov[p]) continue;
    const double se = std::sqrt(double(a.ao_stderr[p]) * a.ao_stderr[p] + double(b.ao_stderr[p]) * b.ao_stderr[p]);
    if (!(se > 0)) continue;
    const double z = (double(a.ao[p]) - double(b.ao[p])) / se;
    sum_z2 += z * z;
    ++n;
  }
  ASSERT_GT(n, 1000u);
  const double mean_z2 = sum_z2 / double(n);
  // 1 for exact iid standard errors; below 1 where scrambled-Sobol stratification makes
  // the true error smaller than the iid estimate (conservative: never above ~1).
  EXPECT_LT(mean_z2, 1.15) << "standard errors too small: the Z-test would reject good renders";
  EXPECT_GT(mean_z2, 0.2) << "standard errors far too large: the Z-test would pass anything";
  RecordProperty("mean_z2", std::to_string(mean_z2));
}

TEST_F(ReferenceStatistics, BiasOfAFewStandardErrorsFails) {
  // The standard error of a difference of two renders: sqrt(se_a² + se_b²), averaged.
  const Frame &a = frames_[0], &b0 = frames_[1];
  double mean_se = 0;
  size_t n = 0;
  const std::vector<uint8_t> cov = validate::coverage(a);
  for (size_t p = 0; p < a.pixel_count(); ++p)
    if (cov[p]) {
      mean_se += std::sqrt(double(a.ao_stderr[p]) * a.ao_stderr[p] + double(b0.ao_stderr[p]) * b0.ao_stderr[p]);
      ++n;
    }
  mean_se /= double(n);
  double last = -1;
  for (double k : {1.0, 3.0, 5.0}) {  // b = an independent render shifted by k mean standard errors
    Frame b = b0;
    for (float& v : b.ao) v += float(k * mean_se);
    const double rejected = *z_test(a, b, 0.01).ao_z_reject_fraction;
    EXPECT_GT(rejected, last) << k;  // more bias, more rejections
    last = rejected;
    if (k >= 3) {
      EXPECT_GT(rejected, 0.3) << "a bias of " << k << " standard errors must fail";
    }
  }
}

}  // namespace
}  // namespace ocular
