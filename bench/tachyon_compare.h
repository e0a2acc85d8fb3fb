// Tachyon as ocular_render_bench's peer: one aligned Tachyon render, its JSON lines, its
// comparison with an Ocular render, and the calibration scenes that check Tachyon's AO
// encoding and camera alignment (see tachyon_scene.h for the conventions).
#pragma once
#include <string>
#include <vector>

#include "bench/bench_util.h"
#include "bench/converged_reference.h"
#include "bench/render_bench_options.h"
#include "bench/tachyon_scene.h"
#include "common/render/camera.h"
#include "common/scene/geometry.h"
#include "cpu_ref/render/embree_scene.h"

namespace ocular::bench {

struct TachyonResult {
  bool ok = false;
  int samples = 0;
  TachyonRun run;
  TachyonAo ao;
  double iou = kNaN;
  size_t mismatches = 0;
  double scene_write_s = 0;
  double loadavg_1m = kNaN;   // when it started
  std::string error;
};

// Writes the scene, runs Tachyon with `samples` AO samples, reads its image, and aligns it
// with `covered` (the crop among the four possible ones with the best coverage IoU; on
// this Tachyon build it is (0, 1): see tachyon_scene.h).
TachyonResult tachyon_render(const Options& opt, const std::string& exe, const std::string& stem,
                             const SceneGeometry& g, const Camera& cam, int samples,
                             const std::vector<uint8_t>& covered);

// The `tachyon_render` line (errors against the converged reference included).
json tachyon_json(const std::string& structure, size_t atoms, const TachyonResult& t, const CenterPass& cp,
                  int threads);

// What the comparison needs of an Ocular render.
struct OcularTiming {
  const std::vector<float>* ao = nullptr;
  double wall_s = 0, cpu_s = 0, bvh_s = 0;
};

// The `ref_vs_tachyon` line: speed ratios (Tachyon / Ocular) and both errors on the same
// pixels. `target_met`: speed_ratio >= 3 and Ocular's RMSE <= Tachyon's.
json compare_json(const std::string& structure, const OcularTiming& o, const TachyonResult& t, const CenterPass& cp);

// The `tachyon_calibration` lines: an isolated sphere (AO = 1 exactly), a sphere just
// above a near-plane, and the first structure at a low resolution with many samples.
void calibrate_tachyon(const Options& opt, const std::string& exe, const EmbreeDevice& device);

}  // namespace ocular::bench
