#include "cpu_ref/render/ao_estimator.h"

#include <cmath>

#include "common/render/sampler.h"
#include "cpu_ref/render/hemisphere_sampling.h"

namespace ocular {

double ao_visibility_fraction(const EmbreeScene& scene, const Vec3d& p, const Vec3d& n, double max_distance_A,
                              const SampleStream2D& stream, uint32_t first_index, uint32_t count) {
  Vec3d t, b;
  orthonormal_basis(n, &t, &b);
  const Vec3d origin = p + n * scene.ray_epsilon(p);
  uint32_t open = 0;
  for (uint32_t k = 0; k < count; ++k) {
    Sample2 u = stream(first_index + k);
    Vec3d l = sample_cosine_hemisphere(u.u, u.v);
    Vec3d w = t * l.x + b * l.y + n * l.z;
    if (!scene.occluded(origin, w, 0.0, max_distance_A)) ++open;
  }
  return count ? double(open) / count : 1.0;
}

AoEstimate estimate_ao(const EmbreeScene& scene, const Vec3d& p, const Vec3d& n, uint32_t samples,
                       double max_distance_A, uint64_t seed, uint64_t stream) {
  AoEstimate e;
  if (samples == 0) return e;
  const SampleStream2D directions(seed, stream, 1);
  double sum = 0, sum2 = 0;
  for (uint32_t i = 0; i < samples; ++i) {
    double v = ao_visibility_fraction(scene, p, n, max_distance_A, directions, i, 1);
    sum += v;
    sum2 += v * v;
  }
  e.samples = samples;
  e.mean = sum / samples;
  double var = samples > 1 ? std::max(0.0, (sum2 - sum * sum / samples) / (samples - 1)) : 0.0;
  e.std_error = std::sqrt(var / samples);
  return e;
}

}  // namespace ocular
