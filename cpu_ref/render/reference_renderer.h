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
#include "cpu_ref/render/reference_stats.h"

namespace ocular {

// `spec`: spp, ao_rays_per_sample (1..4096), target_error, time_budget_s, seed, min_spp.
// `interrupter` (optional) is asked between passes and shown the progress.
Frame render_reference(const EmbreeScene& scene, const Camera& camera, const Scene& settings, const RenderSpec& spec,
                       ReferenceStats* stats = nullptr, Interrupter* interrupter = nullptr);

}  // namespace ocular
