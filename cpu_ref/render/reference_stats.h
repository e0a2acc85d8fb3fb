// What one reference render did: passes, samples, rays, the AO standard error reached and
// why it stopped (cpu_ref/render/reference_renderer.h).
#pragma once
#include <cstdint>

namespace ocular {

struct ReferenceStats {
  double render_seconds = 0;
  uint64_t primary_rays = 0;   // incl. the center rays
  uint64_t ao_rays = 0;
  uint64_t samples = 0;        // pixel samples taken
  int passes = 0;
  int max_spp_taken = 0;
  double ao_stderr_mean = 0;   // over covered pixels
  double ao_stderr_max = 0;
  bool stopped_by_time = false;
  bool converged = false;      // every covered pixel reached target_error
};

}  // namespace ocular
