// True Monte-Carlo ambient occlusion: the cosine-weighted fraction of the hemisphere
// above a surface point that is not occluded within a maximum distance,
//   AO(p, n) = (1/pi) * integral over the hemisphere of V(p, w, d_max) cos(theta) dw,
// estimated with cosine-weighted (importance-sampled) directions, so each sample is a
// visibility test (0 or 1) and the estimate's standard error comes from the sample
// variance.
#pragma once
#include <cstdint>

#include "common/render/sampler.h"
#include "cpu_ref/render/embree_scene.h"

namespace ocular {

struct AoEstimate {
  double mean = 1;
  double std_error = 0;  // standard error of the mean (sample standard deviation / sqrt(n))
  uint32_t samples = 0;
};

// The unoccluded fraction of `count` directions at (p, n): directions number
// first_index .. first_index + count - 1 of `stream` (one basis for all of them).
double ao_visibility_fraction(const EmbreeScene& scene, const Vec3d& p, const Vec3d& n, double max_distance_A,
                              const SampleStream2D& stream, uint32_t first_index, uint32_t count);

// `samples` visibility samples at (p, n).
AoEstimate estimate_ao(const EmbreeScene& scene, const Vec3d& p, const Vec3d& n, uint32_t samples,
                       double max_distance_A, uint64_t seed, uint64_t stream);

}  // namespace ocular
