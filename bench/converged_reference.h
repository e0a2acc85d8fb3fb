// The converged AO reference of ocular_render_bench, and the error of an AO plane against it.
//
// Ocular's AO plane is, per pixel, the mean over jittered samples inside the pixel (each:
// a primary ray at a jittered position and K cosine-weighted AO rays from its hit);
// Tachyon (without antialiasing) takes all its AO rays from the pixel-center hit. A full
// 1024x768 render at thousands of samples would take hours on 2 cores, so the reference
// is computed on a subsampled grid of pixels (every `stride`-th pixel in x and y): at
// each, the exact pixel-center hit (the same hit as Ocular's Z/N/atom_id planes and as
// Tachyon's primary ray), and Ocular's own estimator (estimate_ao: cosine-weighted,
// Owen-scrambled Sobol directions) with many samples and a seed unrelated to the renders'
// (so its errors are independent of theirs). The comparison is of AO only, over grid
// pixels covered in both images and not within one pixel of a coverage edge (all 8
// neighbours' center rays hit): there, the footprint mean and the center value differ
// only at the silhouette. They also differ where a pixel straddles a depth discontinuity
// inside the molecule (an atom in front of another far behind); `smooth` excludes those
// pixels too (|dz| to a neighbour > kDepthJumpA), to show how much of the RMSE that
// footprint effect accounts for.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

#include "bench/bench_util.h"
#include "common/render/camera.h"
#include "cpu_ref/render/embree_scene.h"

namespace ocular::bench {

constexpr uint64_t kRefSeed = 0x0c0ffee5eedULL;  // unrelated to the renders' seed 0
constexpr double kDepthJumpA = 0.5;              // "smooth" mask: |dz| to any neighbour at most this

struct CenterPass {
  int width = 0, height = 0, stride = 1, samples = 0;
  std::vector<uint8_t> covered;   // center ray hits
  std::vector<float> z;           // +inf where not covered
  std::vector<uint8_t> interior;  // covered and all 8 neighbours covered
  std::vector<uint8_t> smooth;    // interior and no depth jump > kDepthJumpA to a neighbour
  std::vector<uint8_t> grid;      // converged AO computed here (grid pixel and covered)
  std::vector<float> ref_ao, ref_se;
  double coverage_seconds = 0, ao_seconds = 0;
  uint64_t primary_rays = 0, ao_rays = 0;
  size_t grid_pixels = 0;
};

// Exact pixel-center hits for every pixel (coverage, depth, masks), and the converged AO
// (`samples` directions) at the grid pixels.
CenterPass center_pass(const EmbreeScene& scene, const Camera& cam, int stride, int samples, uint64_t seed);

// The `ref_converged` JSON line of a center pass.
json converged_json(const CenterPass& cp, const char* structure);

struct ErrStats {
  size_t n = 0;
  double rmse = kNaN, bias = kNaN, max_abs = kNaN;
};

// AO error against the converged reference over the grid pixels where mask[p] (and
// also[p] when given, and both values are finite).
ErrStats ao_error(const std::vector<float>& ao, const CenterPass& cp, const std::vector<uint8_t>& mask,
                  const std::vector<uint8_t>* also = nullptr);

}  // namespace ocular::bench
