// The speed/accuracy trade of one scene, measured (`ocular validate --trade`): every
// real-time AO method across its parameters (object: the AO volume's resolution; screen:
// the SSAO sample count and radius; darkening: the blur sigma), each frame timed and its
// AO MAE and mean FLIP taken against the converged reference; the reference itself at
// growing sample counts (1, 2, 4, ... spp below the converged one), timed and compared
// with its converged frame; the Pareto front over both, and the fastest configuration
// for each AO-error budget. The JSON is report.json's "trade" (docs/report-format.md);
// validate/report/trade_plot.h draws it.
#pragma once
#include <vector>

#include <nlohmann/json.hpp>

#include "common/render/camera.h"
#include "common/render/frame.h"
#include "common/scene/geometry.h"
#include "common/scene/scene.h"
#include "cpu_ref/ref_backend.h"
#include "gpu/rt_backend.h"

namespace ocular::validate {

// The AO-error budgets the advice is given for.
inline const std::vector<double> kTradeBudgets{0.1, 0.05, 0.02, 0.01};

// `ref` is the converged reference of `scene` through `camera` (spp_converged samples
// a pixel at most); rt renders through `rt_camera`.
nlohmann::json trade_sweep(const SceneGeometry& geometry, const Camera& camera, const Camera& rt_camera,
                           const Scene& scene, const std::vector<AoMethod>& methods, const Frame& ref,
                           const RenderSpec& reference_spec, int spp_converged, ref::Backend& ref_backend,
                           rt::Backend& rt);

// Marks the points of `points` (each with "time_s" and "ao_mae") that no other point
// beats in both ("pareto": true) and returns the advice: for each budget, the fastest
// point whose ao_mae is within it (or null).
nlohmann::json pareto_and_advice(nlohmann::json& points, const std::vector<double>& budgets);

}  // namespace ocular::validate
