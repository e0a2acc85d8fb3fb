// Image metrics between two Frames of the same scene (a reference and a test render),
// channel by channel (docs/aovs.md). Free functions; both frames must have the same size.
//
// Definitions used by compare_frames():
//  - Coverage of a frame: atom_id >= 0 where the frame has an atom_id plane, otherwise
//    A > 0.5. Each frame uses its own planes.
//  - Silhouette band (silhouette_band): pixel p is in the band when, in either frame, the
//    (2·band_px+1)² square around p (clipped to the image) holds both covered and
//    uncovered pixels, i.e. coverage changes within band_px (Chebyshev distance) of p.
//    band_px = 0: no band.
//  - shared_px: pixels covered in both frames (all pixels, band included).
//    compared_px: shared pixels outside the band; depth, normal and AO metrics are over
//    these. A metric is absent (nullopt) when a plane it needs is missing in either frame
//    or when compared_px = 0.
//  - coverage_iou = |covered in both| / |covered in either|, over pixels outside the
//    band; 1 when neither frame covers any pixel outside the band.
//  - only_in_ref_px / only_in_test_px: pixels covered in one frame only, over all pixels
//    (band included). Always present.
//  - depth_*_A: |Z_test − Z_ref| in Å over compared pixels with finite Z in both;
//    mae = mean, max, and percentiles p50/p95/p99 by linear interpolation between the
//    order statistics (position q·(n−1) in the sorted list). Absent without Z planes.
//  - normal_*_deg: angle between the normals, atan2(|a×b|, a·b) in degrees, over
//    compared pixels; mean and p99 (same percentile rule).
//  - AO (d = AO_test − AO_ref over compared pixels): ao_mae = mean|d|,
//    ao_rmse = sqrt(mean d²), ao_bias = mean d, ao_pearson = Pearson correlation of
//    AO_ref and AO_test (absent when either has zero variance).
//  - ao_z_reject_fraction: per compared pixel z = d / sqrt(se_ref² + se_test²) with
//    se = AO_stderr (a missing AO_stderr plane counts as 0); two-sided p = erfc(|z|/√2).
//    A pixel whose combined se is 0 gets p = 0 when |d| > 1e-6 and p = 1 otherwise.
//    The p-values are corrected for multiple testing by Benjamini–Hochberg at z_alpha
//    (reject the k smallest, k the largest rank with p_(k) ≤ k·z_alpha/m, m =
//    compared_px); the value is rejected / compared_px. BH controls the false discovery
//    rate: when every pixel agrees in distribution, almost nothing rejects.
//  - psnr_db: on linear RGB clamped to [0, 1] (NaN → 0), peak 1, MSE over all pixels
//    and the three channels: 10·log10(1/MSE). Capped at 100 dB (identical images would
//    give +inf, which JSON cannot hold).
//  - ssim: Wang et al. 2004 on Y = 0.2126 R' + 0.7152 G' + 0.0722 B' of the sRGB-encoded
//    color (R' = linear_to_srgb(clamp(R, 0, 1))), 11×11 Gaussian window with σ = 1.5
//    (normalized to sum 1), K1 = 0.01, K2 = 0.03, L = 1; the mean over the window
//    positions lying wholly inside the image. Absent when the image is smaller than
//    11×11.
//  - Artifact counts (the speckles and holes of single-precision surface ray casting):
//    holes_px = pixels the test leaves uncovered although the reference covers the whole
//    (2·band_px+3)² square around them (inside the reference's silhouette, away from its
//    edge: not a silhouette shift); speckles_px = compared pixels whose depth differs from
//    the reference's by more than speckle_depth_A while none of their compared 8
//    neighbours does (isolated outliers, not a displaced region); nonfinite_px = pixels
//    the test covers whose depth or normal is NaN or infinite. Always present.
#pragma once
#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "common/render/frame.h"

namespace ocular::validate {

struct CompareOptions {
  int silhouette_band_px = 1;  // ≥ 0
  double z_alpha = 0.01;       // Benjamini–Hochberg level, in (0, 1)
  double speckle_depth_A = 1.0;  // > 0: a compared pixel this far off in depth is an outlier (speckles_px)
};

struct ImageMetrics {  // std::optional: absent when a channel needed is missing in either frame
  std::optional<double> coverage_iou, only_in_ref_px, only_in_test_px,
      depth_mae_A, depth_max_A, depth_p50_A, depth_p95_A, depth_p99_A,
      normal_mean_deg, normal_p99_deg,
      ao_mae, ao_rmse, ao_bias, ao_pearson, ao_z_reject_fraction,
      psnr_db, ssim,
      holes_px, speckles_px, nonfinite_px;
  size_t shared_px = 0, compared_px = 0;  // covered in both / also outside the silhouette band
};

// The PSNR reported for identical images (and the ceiling of every PSNR).
constexpr double PSNR_CAP_DB = 100.0;

// Throws InputError when the frames differ in size or a present plane has the wrong
// length, or when the options are out of range.
ImageMetrics compare_frames(const Frame& ref, const Frame& test, const CompareOptions& = {});

// The per-pixel differences behind the metrics (row-major, width·height each):
// compared = 1 for the compared pixels (covered in both, outside the band);
// depth_abs_A = |Z_test − Z_ref|, normal_deg = angle between the normals, ao_diff =
// AO_test − AO_ref, each NaN where the pixel is not compared (or Z is not finite in
// both), and empty when a plane it needs is missing in either frame.
struct DifferenceMaps {
  int width = 0, height = 0;
  std::vector<uint8_t> compared;
  std::vector<float> depth_abs_A, normal_deg, ao_diff;
};
DifferenceMaps difference_maps(const Frame& ref, const Frame& test, int band_px);

// Per pixel (row-major, width·height): 1 = in the silhouette band (excluded), 0 = not.
std::vector<uint8_t> silhouette_band(const Frame& a, const Frame& b, int band_px);

// Coverage of one frame as defined above: 1 = covered.
std::vector<uint8_t> coverage(const Frame& f);

}  // namespace ocular::validate
