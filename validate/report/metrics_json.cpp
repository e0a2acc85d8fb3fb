#include "validate/report/metrics_json.h"

#include <cmath>

namespace ocular::validate {

namespace {
nlohmann::json value_or_null(const std::optional<double>& v) {
  if (!v || !std::isfinite(*v)) return nullptr;
  return *v;
}
// Pixel counts are integers in the JSON, like shared_px and compared_px.
nlohmann::json count_or_null(const std::optional<double>& v) {
  if (!v || !std::isfinite(*v)) return nullptr;
  return int64_t(std::llround(*v));
}
}  // namespace

nlohmann::json metrics_to_json(const ImageMetrics& m, std::optional<double> flip_mean) {
  nlohmann::json j = nlohmann::json::object();
  j["coverage_iou"] = value_or_null(m.coverage_iou);
  j["only_in_ref_px"] = count_or_null(m.only_in_ref_px);
  j["only_in_test_px"] = count_or_null(m.only_in_test_px);
  j["depth_mae_A"] = value_or_null(m.depth_mae_A);
  j["depth_max_A"] = value_or_null(m.depth_max_A);
  j["depth_p50_A"] = value_or_null(m.depth_p50_A);
  j["depth_p95_A"] = value_or_null(m.depth_p95_A);
  j["depth_p99_A"] = value_or_null(m.depth_p99_A);
  j["normal_mean_deg"] = value_or_null(m.normal_mean_deg);
  j["normal_p99_deg"] = value_or_null(m.normal_p99_deg);
  j["ao_mae"] = value_or_null(m.ao_mae);
  j["ao_rmse"] = value_or_null(m.ao_rmse);
  j["ao_bias"] = value_or_null(m.ao_bias);
  j["ao_pearson"] = value_or_null(m.ao_pearson);
  j["ao_z_reject_fraction"] = value_or_null(m.ao_z_reject_fraction);
  j["psnr_db"] = value_or_null(m.psnr_db);
  j["ssim"] = value_or_null(m.ssim);
  j["holes_px"] = count_or_null(m.holes_px);
  j["speckles_px"] = count_or_null(m.speckles_px);
  j["nonfinite_px"] = count_or_null(m.nonfinite_px);
  j["flip_mean"] = value_or_null(flip_mean);
  j["shared_px"] = m.shared_px;
  j["compared_px"] = m.compared_px;
  return j;
}

}  // namespace ocular::validate
