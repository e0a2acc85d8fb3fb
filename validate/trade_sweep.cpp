#include "validate/trade_sweep.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "common/base/timer.h"
#include "validate/metrics/flip.h"
#include "validate/metrics/image_metrics.h"

namespace ocular::validate {

namespace {

using Json = nlohmann::json;

// One parameter setting of a real-time method: its name in the report and the change.
struct Setting {
  Json params;
  AoSpec ao;
};

std::vector<Setting> settings_of(AoMethod method, const AoSpec& base) {
  std::vector<Setting> out;
  auto add = [&](Json params, AoSpec ao) { out.push_back({std::move(params), ao}); };
  switch (method) {
    case AoMethod::Object:
      for (int r : {4, 8, 16, 32, 64}) {
        AoSpec a = base;
        a.volume_resolution = r;
        add({{"volume_resolution", r}}, a);
      }
      break;
    case AoMethod::Screen:
      for (int n : {8, 16, 32})
        for (double radius : {2.0, 4.0, 8.0}) {
          AoSpec a = base;
          a.ssao_samples = n;
          a.ssao_radius_A = radius;
          add({{"ssao_samples", n}, {"ssao_radius_A", radius}}, a);
        }
      break;
    case AoMethod::Darkening:
      for (double sigma : {4.0, 8.0, 16.0}) {
        AoSpec a = base;
        a.darkening_sigma_px = sigma;
        add({{"darkening_sigma_px", sigma}}, a);
      }
      break;
    default:
      add(Json::object(), base);
  }
  return out;
}

Json errors(const Frame& ref, const Frame& test) {
  const ImageMetrics m = compare_frames(ref, test);
  const FlipResult flip = compute_flip(ref, test);
  return {{"ao_mae", m.ao_mae ? Json(*m.ao_mae) : Json(nullptr)},
          {"flip_mean", std::isfinite(flip.mean) ? Json(flip.mean) : Json(nullptr)}};
}

}  // namespace

Json pareto_and_advice(Json& points, const std::vector<double>& budgets) {
  auto usable = [](const Json& p) { return p["ao_mae"].is_number() && p["time_s"].is_number(); };
  for (Json& p : points) {
    bool dominated = !usable(p);
    for (const Json& q : points) {
      if (dominated) break;
      if (&q == &p || !usable(q)) continue;
      const double tp = p["time_s"], ep = p["ao_mae"], tq = q["time_s"], eq = q["ao_mae"];
      dominated = tq <= tp && eq <= ep && (tq < tp || eq < ep);
    }
    p["pareto"] = !dominated;
  }
  Json advice = Json::array();
  for (double budget : budgets) {
    const Json* best = nullptr;
    for (const Json& p : points)
      if (usable(p) && double(p["ao_mae"]) <= budget && (!best || double(p["time_s"]) < double((*best)["time_s"])))
        best = &p;
    Json a = {{"ao_mae_budget", budget}, {"use", nullptr}};
    if (best) a["use"] = {{"backend", (*best)["backend"]}, {"ao_method", (*best)["ao_method"]},
                          {"params", (*best)["params"]}, {"time_s", (*best)["time_s"]}, {"ao_mae", (*best)["ao_mae"]}};
    advice.push_back(a);
  }
  return advice;
}

Json trade_sweep(const SceneGeometry& geometry, const Camera& camera, const Camera& rt_camera, const Scene& scene,
                 const std::vector<AoMethod>& methods, const Frame& ref, const RenderSpec& reference_spec,
                 int spp_converged, ref::Backend& ref_backend, rt::Backend& rt) {
  Json points = Json::array();
  for (AoMethod method : methods) {
    const std::vector<Setting> settings = settings_of(method, scene.ao);
    for (size_t k = 0; k < settings.size(); ++k) {
      Scene s = scene;
      s.ao = settings[k].ao;
      s.ao.method = method;
      // The first frame of a setting pays for buffers and programs: the second is timed.
      rt.render(geometry, rt_camera, s, scene.render);
      const auto t0 = Clock::now();
      const Frame test = rt.render(geometry, rt_camera, s, scene.render);
      Json p = {{"backend", "rt"}, {"ao_method", to_string(method)}, {"params", settings[k].params},
                {"time_s", seconds_since(t0)}};
      p.update(errors(ref, test));
      points.push_back(p);
    }
  }
  // The reference at growing sample counts: its error against its converged frame.
  Scene rs = scene;
  rs.ao.method = AoMethod::Ray;
  for (int spp = 1; spp < spp_converged; spp *= 2) {
    RenderSpec o = reference_spec;
    o.spp = spp;
    o.min_spp = spp;
    o.target_error = 0;
    o.time_budget_s = 0;
    // Another seed: the first samples of the converged render's own stream would agree
    // with it more than with the truth (this way the error is, if anything, overstated).
    o.seed = reference_spec.seed ^ 0x9E3779B97F4A7C15ull;
    const auto t0 = Clock::now();
    const Frame f = ref_backend.render(geometry, camera, rs, o);
    Json p = {{"backend", "ref"}, {"ao_method", "ray"}, {"params", {{"spp", spp}, {"ao_rays_per_sample", o.ao_rays_per_sample}}},
              {"time_s", seconds_since(t0)}};
    p.update(errors(ref, f));
    points.push_back(p);
  }
  Json advice = pareto_and_advice(points, kTradeBudgets);
  return {{"points", points}, {"advice", advice}, {"reference_spp_converged", spp_converged}};
}

}  // namespace ocular::validate
