// One scene through the validation harness (`ocular validate`): the reference render
// converged to the scene's target AO error (or its sample budget), one real-time render
// per AO method the scene lists, the metrics of each against the reference
// (validate/metrics/image_metrics.h, ꟻLIP, timings), the scene's "expect" bounds checked, and
// the pictures for the HTML page. The report.json entry it returns is the contract of
// docs/report-format.md.
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/base/interrupter.h"
#include "common/scene/scene.h"
#include "gpu/rt_backend.h"
#include "validate/report/html_report.h"
#include "validate/areas/surface_areas.h"

namespace ocular::validate {

// Deliberate breakage of the real-time side, to check that the bounds catch it:
// camera-shift moves rt's camera sideways by 2 pixels; ao-one renders every method with
// AO forced to 1 (method none) while reporting it under the method's name.
enum class Fault { None, CameraShift, AoOne };
bool parse_fault(const std::string& s, Fault* out);
const char* to_string(Fault f);

struct ValidationOptions {
  double image_scale = 1.0;               // the scene's image size times this (each side >= 16 px)
  std::optional<double> target_error;     // override the scene's reference target error
  std::optional<int> max_spp;             // override the scene's reference sample budget
  std::optional<uint64_t> seed;           // override the scene's seed
  std::vector<AoMethod> only_methods;     // non-empty: only these of the scene's methods
  Fault fault = Fault::None;
  std::string reference_cache_dir;        // non-empty: validate/reference_cache.h
  bool areas = true;                      // the report's "areas" section (validate/areas/surface_areas.h)
  bool trade = false;                     // the report's "trade" section (validate/trade_sweep.h)
  AreaOptions area_options;
  Interrupter* interrupter = nullptr;     // reference progress
};

struct SceneValidation {
  nlohmann::json report;             // one element of report.json's "scenes"
  HtmlScene html;
  bool pass = true;
  std::vector<std::string> failures;  // "method: message", one per violated bound
};

// `scene` as parsed (structures not yet loaded); `name` its report name, `source` the
// file it came from. The reference runs on the CPU (Embree, TBB); `rt` is reused
// across scenes. Throws InputError for scenes that cannot be validated (nothing
// covered, an empty method list after filtering).
SceneValidation validate_scene(Scene scene, const std::string& name, const std::string& source,
                               const ValidationOptions& options, rt::Backend& rt);

}  // namespace ocular::validate
