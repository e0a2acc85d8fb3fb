#include "common/scene/metric_names.h"

namespace ocular {

const std::vector<std::string>& validation_metric_names() {
  static const std::vector<std::string> names = {
      "coverage_iou", "only_in_ref_px", "only_in_test_px", "depth_mae_A",     "depth_max_A",
      "depth_p50_A",  "depth_p95_A",    "depth_p99_A",     "normal_mean_deg", "normal_p99_deg",
      "ao_mae",       "ao_rmse",        "ao_bias",         "ao_pearson",      "ao_z_reject_fraction",
      "psnr_db",      "ssim",           "holes_px",        "speckles_px",     "nonfinite_px",
      "flip_mean",       "shared_px",       "compared_px",
      "time_ref_s",   "time_rt_s",      "time_ratio"};
  return names;
}

}  // namespace ocular
