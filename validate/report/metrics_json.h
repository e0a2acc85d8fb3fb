// ImageMetrics as a JSON object (for `ocular compare --json` and reports).
#pragma once
#include <optional>

#include <nlohmann/json.hpp>

#include "validate/metrics/image_metrics.h"

namespace ocular::validate {

// Keys (nlohmann::json keeps them sorted): coverage_iou, only_in_ref_px, only_in_test_px, depth_mae_A,
// depth_max_A, depth_p50_A, depth_p95_A, depth_p99_A, normal_mean_deg, normal_p99_deg,
// ao_mae, ao_rmse, ao_bias, ao_pearson, ao_z_reject_fraction, psnr_db, ssim, flip_mean,
// shared_px, compared_px. An absent value (or a non-finite one) is null.
nlohmann::json metrics_to_json(const ImageMetrics& m, std::optional<double> flip_mean = std::nullopt);

}  // namespace ocular::validate
