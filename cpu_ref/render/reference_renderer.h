// The reference renderer: progressive, TBB-parallel over tiles, deterministic (every
// random number is a function of seed, pixel, sample and dimension, and every pixel
// accumulates its samples in order, so 1 or N threads give the same bytes).
//
// Per pixel: the primary ray through the pixel center gives Z, N, albedo and atom_id;
// each sample s then traces a ray jittered inside the pixel (box filter), and from its
// hit `ao_rays_per_sample` cosine-weighted AO rays (directions s*K .. s*K+K-1 of one
// stratified stream per pixel); the sample's AO value is their unoccluded fraction, its
// color the local lighting times that value. Color and AO are the means over samples, AO_stderr the standard error.
// Rendering stops at `spp` samples, when every covered pixel's AO standard error is at
// most `target_error` (per pixel: a converged pixel stops taking samples), or when the
// time budget is spent (checked between passes).
#pragma once
#include <cstdint>

#include "common/render/camera.h"
#include "common/render/frame.h"
#include "common/base/interrupter.h"
#include "common/scene/scene.h"
#include "cpu_ref/render/embree_scene.h"

namespace ocular {

struct ReferenceOptions {
  int spp = 16;
  int ao_rays_per_sample = 4;  // K: AO samples per pixel = spp * K
  double target_error = 0;     // 0: off
  double time_budget_s = 0;    // 0: off
  uint64_t seed = 0;
  int min_spp = 16;            // samples before a pixel may be judged converged
  Interrupter* interrupter = nullptr;
};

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

Frame render_reference(const EmbreeScene& scene, const Camera& camera, const Scene& settings,
                       const ReferenceOptions& options, ReferenceStats* stats = nullptr);

}  // namespace ocular
