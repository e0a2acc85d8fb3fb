// `ocular compare A.exr B.exr [--report DIR] [--json]`: the validation metrics for any two
// images (A is the reference: its AO_stderr, if any, enters the Z-test). Metrics that need
// a channel either image lacks are null.
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "cli/report_folder.h"
#include "common/base/atomic_file.h"
#include "common/base/error.h"
#include "common/render/image_io.h"
#include "validate/metrics/flip.h"
#include "validate/metrics/image_metrics.h"
#include "validate/report/metrics_json.h"

namespace ocular::cli {

namespace {

struct CompareArgs {
  std::string a, b;
  std::string report_dir;
  bool json = false;
  int band_px = 1;
  double alpha = 0.01;
};

int run_compare(const CompareArgs& args) {
  // --report DIR is created (and removed again if the comparison fails), as validate does.
  std::optional<ReportFolder> report_folder;
  if (!args.report_dir.empty()) report_folder.emplace(args.report_dir, "--report", "report.json");
  Frame a = read_exr(args.a);
  Frame b = read_exr(args.b);
  if (a.width != b.width || a.height != b.height)
    throw InputError("compare: " + args.a + " is " + std::to_string(a.width) + "x" + std::to_string(a.height) +
                     " but " + args.b + " is " + std::to_string(b.width) + "x" + std::to_string(b.height));
  if (args.band_px < 0 || args.band_px > 64) throw InputError("--band " + std::to_string(args.band_px) + ": must be in 0..64 pixels");
  if (!(args.alpha > 0 && args.alpha < 1)) throw InputError("--alpha: must be in (0, 1)");
  // A metric needs its plane in both images; one that is missing is said, not left as a silent null.
  const struct {
    const char* plane;
    bool in_a, in_b;
    const char* metrics;
  } planes[] = {{"Z", !a.z.empty(), !b.z.empty(), "depth"},
                {"N", !a.normal.empty(), !b.normal.empty(), "normal"},
                {"AO", !a.ao.empty(), !b.ao.empty(), "AO"},
                {"albedo", !a.albedo.empty(), !b.albedo.empty(), "albedo"},
                {"atom_id", !a.atom_id.empty(), !b.atom_id.empty(), "atom-id"}};
  for (const auto& p : planes)
    if (!p.in_a || !p.in_b)
      std::fprintf(stderr, "ocular: note: %s has no %s plane: the %s metrics are null\n",
                   (!p.in_a ? args.a : args.b).c_str(), p.plane, p.metrics);
  validate::CompareOptions opt;
  opt.silhouette_band_px = args.band_px;
  opt.z_alpha = args.alpha;
  validate::ImageMetrics m = validate::compare_frames(a, b, opt);
  validate::FlipResult flip = validate::compute_flip(a, b);
  nlohmann::json metrics = validate::metrics_to_json(m, flip.mean);
  if (report_folder) {
    nlohmann::json report = {{"reference", args.a}, {"test", args.b},
                             {"options", {{"silhouette_band_px", args.band_px}, {"z_alpha", args.alpha}}},
                             {"metrics", metrics}};
    write_text_file_atomically(args.report_dir + "/report.json", report.dump(2) + "\n");
    report_folder->keep();
  }
  if (args.json) {
    std::printf("%s\n", metrics.dump().c_str());
  } else {
    for (auto it = metrics.begin(); it != metrics.end(); ++it)
      std::printf("%-22s %s\n", it.key().c_str(), it.value().dump().c_str());
  }
  return 0;
}

}  // namespace

Runner add_compare_command(CLI::App& app) {
  auto args = std::make_shared<CompareArgs>();
  CLI::App* cmd = app.add_subcommand("compare", "Validation metrics between two EXR images (A = reference)");
  cmd->add_option("a", args->a, "Reference image (.exr)")->required();
  cmd->add_option("b", args->b, "Image to compare (.exr)")->required();
  cmd->add_option("--report", args->report_dir, "Write DIR/report.json (DIR is created when missing)");
  cmd->add_flag("--json", args->json, "Print the metrics object as one JSON line");
  cmd->add_option("--band", args->band_px, "Silhouette band excluded from the masks, pixels")->capture_default_str();
  cmd->add_option("--alpha", args->alpha, "Z-test false-discovery rate (Benjamini-Hochberg)")->capture_default_str();
  return [args] { return run_compare(*args); };
}

}  // namespace ocular::cli
