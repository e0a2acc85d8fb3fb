// `ocular validate SCENE [TRAJECTORY]... [--frames A:B[:STEP]] [--report DIR] [--scale F] [--methods LIST] [--target-error E]
//  [--max-spp N] [--seed S] [--threads T] [--fault camera-shift|ao-one]
//  [--reference-cache DIR] [--no-areas] [--no-peer] [--peer-slices N] [--trade] [--quiet]`:
// every scene through the validation harness (validate/scene_validation.h); a summary
// line per scene and method on stdout; DIR/report.json and DIR/index.html when asked.
// A scene (or structure) followed by an XTC/TRR/DCD trajectory, or a scene with a
// "trajectory" key, is validated frame by frame: one report scene a frame ("NAME@FRAME"),
// and the frames' summary in report.json's "trajectories" (validate/report/trajectory_summary.h).
// Exit 5 when any "expect" bound of any scene is violated (each is named on stderr).
#include <algorithm>
#include <chrono>
#include <ctime>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli/cli_util.h"
#include "cli/commands.h"
#include "cli/report_folder.h"
#include "common/base/interrupt_cleanup.h"
#include "cli/progress_bar.h"
#include "cli/frame_distributor.h"
#include "cli/trajectory_frames.h"
#include "common/traj/trajectory_format.h"
#include "validate/report/html_scene_json.h"
#include "validate/report/trajectory_summary.h"
#include "common/base/atomic_file.h"
#include "common/scene/default_scene.h"
#include "common/scene/representation.h"
#include "common/base/error.h"
#include "common/scene/scene_json.h"
#include "validate/report/html_report.h"
#include "validate/scene_validation.h"

namespace ocular::cli {

namespace {

struct ValidateArgs {
  std::vector<std::string> scenes;
  std::string report_dir;
  double scale = 1.0;
  std::string methods;
  std::optional<double> target_error;
  std::optional<int> max_spp;
  std::optional<uint64_t> seed;
  int threads = 0;
  std::string fault = "none";
  std::string reference_cache;
  bool no_areas = false, no_peer = false, trade = false;
  int peer_slices = 100;
  bool quiet = false;
  std::string frames = ":";  // of every trajectory (overrides the scenes')
};

// One input: a scene, validated once or, with a trajectory, once a frame.
struct Job {
  Scene scene;
  std::string path, name;
  TrajectorySpec traj;                        // path empty: no trajectory
  std::unique_ptr<TrajectoryFrames> frames;   // opened and checked before anything is rendered
};

bool is_trajectory_file(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return false;
  const TrajectoryFormat f = detect_trajectory_format(path);
  return f == TrajectoryFormat::Xtc || f == TrajectoryFormat::Trr || f == TrajectoryFormat::Dcd;
}

// A scene file, or a structure file validated with the default scene settings.
Scene load_input(const std::string& path) {
  if (ends_with(path, ".json")) return load_scene_file(path);
  if (!std::filesystem::exists(path)) throw InputError(path + ": no such file");
  return scene_for_structure(path, ReprType::Spacefill);
}

std::string default_name(const std::string& path, const Scene& s) {
  if (!s.validation.name.empty()) return s.validation.name;
  std::string stem = std::filesystem::path(path).filename().string();
  for (const char* ext : {".gz", ".json", ".pdb", ".cif", ".ent", ".mmcif"})
    if (ends_with(stem, ext)) stem = stem.substr(0, stem.size() - std::string(ext).size());
  return stem;
}

std::vector<AoMethod> parse_methods(const std::string& text) {
  std::vector<AoMethod> out;
  if (text.empty()) return out;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    AoMethod m;
    if (!parse_ao_method(item, &m) || m == AoMethod::Ray)
      throw InputError("--methods '" + item + "': expected a comma-separated list of object, screen, darkening, none");
    out.push_back(m);
  }
  return out;
}

std::string utc_now() {
  std::time_t t = std::time(nullptr);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return buf;
}

std::string number(const nlohmann::json& v, const char* f) {
  if (!v.is_number()) return "null";
  char buf[32];
  std::snprintf(buf, sizeof buf, f, v.get<double>());
  return buf;
}

int run_validate(const ValidateArgs& args) {
  if (args.threads < 0) throw InputError("--threads must be >= 0");
  if (!(args.scale > 0 && args.scale <= 16)) throw InputError("--scale must be in (0, 16]");
  if (args.target_error && !(*args.target_error >= 0)) throw InputError("--target-error must be >= 0");
  if (args.max_spp && *args.max_spp < 1) throw InputError("--max-spp must be at least 1");
  validate::ValidationOptions opt;
  if (!validate::parse_fault(args.fault, &opt.fault))
    throw InputError("--fault '" + args.fault + "': expected none, camera-shift or ao-one");
  opt.image_scale = args.scale;
  opt.target_error = args.target_error;
  opt.max_spp = args.max_spp;
  opt.seed = args.seed;
  opt.only_methods = parse_methods(args.methods);
  opt.reference_cache_dir = args.reference_cache;
  opt.areas = !args.no_areas;
  opt.trade = args.trade;
  opt.area_options.peer = !args.no_peer;
  if (args.peer_slices < 1 || args.peer_slices > 100000) throw InputError("--peer-slices must be between 1 and 100000");
  opt.area_options.peer_slices = args.peer_slices;
  if (!args.reference_cache.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(args.reference_cache, ec);
    if (ec || !std::filesystem::is_directory(args.reference_cache))
      throw InputError("--reference-cache " + args.reference_cache + ": cannot create the folder" +
                       (ec ? ": " + ec.message() : ""));
  }
  const auto limit = limit_threads(args.threads);
  // A report folder this run creates is removed again if the run fails or is interrupted
  // before the report is in it.
  std::optional<ReportFolder> report_folder;
  if (!args.report_dir.empty() && mpi_rank_from_environment() == 0)
    report_folder.emplace(args.report_dir, "--report", "report.json");

  // Every scene (and trajectory) is read and checked before anything is rendered.
  std::vector<Job> jobs;
  std::set<std::string> seen;
  for (const std::string& path : args.scenes) {
    if (is_trajectory_file(path)) {
      if (jobs.empty() || !jobs.back().traj.path.empty())
        throw InputError(path + ": a trajectory must follow its topology (a structure file, or a scene with one "
                                "structure)");
      jobs.back().traj.path = path;
      continue;
    }
    Job job;
    job.scene = load_input(path);
    job.path = path;
    if (job.scene.trajectory) job.traj = *job.scene.trajectory;
    std::string name = default_name(path, job.scene);
    for (int k = 2; seen.count(name); ++k) name = default_name(path, job.scene) + "-" + std::to_string(k);
    seen.insert(name);
    job.name = name;
    bool any = opt.only_methods.empty();
    for (AoMethod m : job.scene.validation.ao_methods)
      for (AoMethod wanted : opt.only_methods) any = any || m == wanted;
    if (!any) throw InputError(path + ": none of the requested AO methods is listed by the scene (--methods " +
                               args.methods + ")");
    jobs.push_back(std::move(job));
  }
  bool any_trajectory = false;
  for (Job& job : jobs) {
    if (job.traj.path.empty()) continue;
    any_trajectory = true;
    if (args.frames != ":") job.traj.frames = args.frames;
    if (job.scene.structures.size() != 1)
      throw InputError(job.path + ": a trajectory needs a scene with one structure (the topology), not " +
                       std::to_string(job.scene.structures.size()));
    load_scene_structures(job.scene);
    job.frames = std::make_unique<TrajectoryFrames>(job.traj.path, job.traj.frames, *job.scene.structures[0].data,
                                                    job.traj.fit.empty() ? "none" : job.traj.fit,
                                                    FrameProcessing{job.traj.unwrap, job.traj.smooth});
  }
  if (args.frames != ":" && !any_trajectory)
    throw UsageError("validate", "--frames needs a TRAJECTORY after a scene or structure (or a scene with a "
                                 "\"trajectory\")");

  FrameDistributor dist;  // under mpirun: the frames of the trajectories spread over the ranks
  rt::Backend rt;
  nlohmann::json report;
  report["ocular_version"] = "0.1.0";
  report["created_utc"] = utc_now();
  report["options"] = {
      {"image_scale", args.scale},
      {"methods", args.methods.empty() ? "scene" : args.methods},
      {"target_error", args.target_error ? nlohmann::json(*args.target_error) : nlohmann::json("scene")},
      {"max_spp", args.max_spp ? nlohmann::json(*args.max_spp) : nlohmann::json("scene")},
      {"seed", args.seed ? nlohmann::json(*args.seed) : nlohmann::json("scene")},
      {"threads", args.threads},
      {"fault", validate::to_string(opt.fault)},
      {"reference_cache", args.reference_cache},
      {"areas", !args.no_areas},
      {"trade", args.trade},
      {"peer", !args.no_peer},
      {"peer_slices", args.peer_slices}};
  report["scenes"] = nlohmann::json::array();
  std::vector<validate::HtmlScene> pages;
  std::vector<std::string> failures;
  if (!args.quiet && dist.rank() == 0)
    std::printf("%-28s %-10s %-5s %8s %8s %8s %9s %9s\n", "scene", "ao_method", "pass", "ao_mae", "ao_bias", "iou",
                "ref_s", "rt_s");
  auto print_rows = [&](const std::string& name, const nlohmann::json& r) {
    if (args.quiet) return;
    for (const auto& m : r["methods"]) {
      const auto& x = m["metrics"];
      std::printf("%-28s %-10s %-5s %8s %8s %8s %9s %9s\n", name.c_str(), m["ao_method"].get<std::string>().c_str(),
                  m["pass"].get<bool>() ? "yes" : "NO", number(x["ao_mae"], "%.4f").c_str(),
                  number(x["ao_bias"], "%+.4f").c_str(), number(x["coverage_iou"], "%.5f").c_str(),
                  number(x["time_ref_s"], "%.3f").c_str(), number(x["time_rt_s"], "%.4f").c_str());
    }
    std::fflush(stdout);
  };
  // One scene through the harness, its violated bounds named "SCENE method: ..." in
  // r.failures; the progress bar on a terminal, and not under MPI (ranks share stderr).
  auto run_one = [&](const Scene& scene, const std::string& name, const std::string& source) {
    ProgressBar bar(!args.quiet && !dist.distributed() && ProgressBar::stderr_is_terminal());
    opt.interrupter = &bar;
    validate::SceneValidation r = validate::validate_scene(scene, name, source, opt, rt);
    bar.finish();
    for (std::string& f : r.failures) f = name + " " + f;
    return r;
  };
  for (Job& job : jobs) {
    if (!job.frames) {
      if (dist.rank() != 0) continue;  // a single scene: rank 0's
      validate::SceneValidation r = run_one(job.scene, job.name, job.path);
      failures.insert(failures.end(), r.failures.begin(), r.failures.end());
      print_rows(job.name, r.report);
      report["scenes"].push_back(std::move(r.report));
      pages.push_back(std::move(r.html));
      continue;
    }
    // Frame by frame: the frame's coordinates in the topology, validated as a scene. Under
    // mpirun the frames spread over the ranks (dynamic scheduling); rank 0 gathers the
    // reports and pages in frame order and alone prints and writes.
    TrajectoryFrames& tf = *job.frames;
    struct FrameResult {
      size_t index;
      nlohmann::json report;
      validate::HtmlScene html;
      std::vector<std::string> failures;
    };
    std::vector<FrameResult> results;
    const bool failed = dist.run(
        tf.frames().size(), [&](size_t i) { return tf.frames()[i]; },
        [&](size_t i) {
          const size_t k = tf.frames()[i];
          tf.load(k);
          Scene sk = job.scene;
          sk.structures[0].data = job.traj.fit.empty() ? tf.structure() : tf.fitted_structure();
          const std::string name = job.name + "@" + std::to_string(k);
          validate::SceneValidation r = run_one(sk, name, job.path);
          r.report["trajectory_name"] = job.name;
          r.report["trajectory"] = job.traj.path;
          r.report["frame"] = k;
          r.report["time_ps"] = tf.frame().time_ps ? nlohmann::json(*tf.frame().time_ps) : nlohmann::json(nullptr);
          r.report["rmsd_A"] = tf.rmsd_A() ? nlohmann::json(*tf.rmsd_A()) : nlohmann::json(nullptr);
          if (!dist.distributed()) print_rows(name, r.report);
          results.push_back({i, std::move(r.report), std::move(r.html), std::move(r.failures)});
        });
    if (dist.distributed()) {
      nlohmann::json mine = nlohmann::json::array();
      for (const FrameResult& r : results)
        mine.push_back({{"index", r.index}, {"report", r.report}, {"html", validate::html_scene_to_json(r.html)},
                        {"failures", r.failures}});
      const std::vector<std::string> parts = dist.gather(mine.dump());
      if (dist.any(failed)) return 1;
      if (dist.rank() != 0) continue;
      results.clear();
      for (const std::string& p : parts)
        for (const nlohmann::json& j : nlohmann::json::parse(p))
          results.push_back({j.at("index").get<size_t>(), j.at("report"), validate::html_scene_from_json(j.at("html")),
                             j.at("failures").get<std::vector<std::string>>()});
      std::sort(results.begin(), results.end(),
                [](const FrameResult& a, const FrameResult& b) { return a.index < b.index; });
      for (const FrameResult& r : results) print_rows(r.report["name"].get<std::string>(), r.report);
    }
    nlohmann::json frame_entries = nlohmann::json::array();
    for (FrameResult& r : results) {
      failures.insert(failures.end(), r.failures.begin(), r.failures.end());
      frame_entries.push_back(r.report);
      report["scenes"].push_back(std::move(r.report));
      pages.push_back(std::move(r.html));
    }
    const nlohmann::json summary = validate::summarize_trajectory(frame_entries);
    if (!args.quiet)
      for (auto m = summary["methods"].begin(); m != summary["methods"].end(); ++m) {
        const nlohmann::json& mae = m->value("ao_mae", nlohmann::json::object());
        const nlohmann::json& iou = m->value("coverage_iou", nlohmann::json::object());
        std::printf("%-28s %-10s %-5s ao_mae mean %s max %s (frame %s), iou min %s (frame %s), %zu frames\n",
                    job.name.c_str(), m.key().c_str(), summary["pass"].get<bool>() ? "yes" : "NO",
                    number(mae.value("mean", nlohmann::json()), "%.4f").c_str(),
                    number(mae.value("max", nlohmann::json()), "%.4f").c_str(),
                    mae.contains("frame_max") ? mae["frame_max"].dump().c_str() : "-",
                    number(iou.value("min", nlohmann::json()), "%.5f").c_str(),
                    iou.contains("frame_min") ? iou["frame_min"].dump().c_str() : "-", tf.frames().size());
      }
    nlohmann::json frames_list = nlohmann::json::array();
    for (size_t k : tf.frames()) frames_list.push_back(k);
    report["trajectories"].push_back({{"name", job.name},
                                      {"source", job.path},
                                      {"trajectory", job.traj.path},
                                      {"format", tf.reader().format()},
                                      {"frames", frames_list},
                                      {"summary", summary}});
  }
  if (dist.rank() != 0) return 0;  // rank 0 reports for all
  report["pass"] = failures.empty();
  if (!args.report_dir.empty()) {
    write_text_file_atomically(args.report_dir + "/report.json", report.dump(2) + "\n");
    write_text_file_atomically(args.report_dir + "/index.html", validate::html_report(report, pages));
    report_folder->keep();
    if (!args.quiet) std::fprintf(stderr, "ocular: wrote %s/report.json and %s/index.html\n", args.report_dir.c_str(),
                                  args.report_dir.c_str());
  }
  for (const std::string& f : failures) std::fprintf(stderr, "ocular: validate: FAIL %s\n", f.c_str());
  if (!failures.empty()) {
    std::fprintf(stderr, "ocular: validate: %zu bound%s violated\n", failures.size(), failures.size() == 1 ? "" : "s");
    return 5;
  }
  return 0;
}

}  // namespace

Runner add_validate_command(CLI::App& app) {
  auto args = std::make_shared<ValidateArgs>();
  CLI::App* cmd = app.add_subcommand(
      "validate", "Render scenes with both backends and measure rt against ref (exit 5 if a bound is violated)");
  cmd->add_option("scenes", args->scenes,
                  "Scene .json files (or structure files, default settings), each optionally followed by a trajectory "
                  "(XTC, TRR, DCD) to validate frame by frame")
      ->required();
  cmd->add_option("--frames", args->frames,
                  "Frames A:B[:STEP] of the trajectories (0-based, B exclusive) [default: the scenes', else all]");
  cmd->add_option("--report", args->report_dir, "Write DIR/report.json and DIR/index.html (DIR is created)");
  cmd->add_option("--scale", args->scale, "Image size factor (e.g. 0.25 for a quick run)")->capture_default_str();
  cmd->add_option("--methods", args->methods, "Only these AO methods of the scenes (comma-separated)");
  cmd->add_option("--target-error", args->target_error, "Reference AO standard-error target (overrides the scenes)");
  cmd->add_option("--max-spp", args->max_spp, "Reference samples-per-pixel budget (overrides the scenes)");
  cmd->add_option("--seed", args->seed, "Reference random seed (overrides the scenes)");
  cmd->add_option("--threads", args->threads, "Worker threads for the reference (0: all cores)");
  cmd->add_option("--fault", args->fault,
                  "Break rt on purpose to check the bounds: camera-shift (2 px) or ao-one (AO forced to 1)")
      ->capture_default_str();
  cmd->add_option("--reference-cache", args->reference_cache,
                  "Keep converged reference renders in DIR and reuse them (keyed by scene, options and structures)");
  cmd->add_flag("--no-areas", args->no_areas, "Leave out the surface areas (exact vs FreeSASA)");
  cmd->add_flag("--no-peer", args->no_peer, "Surface areas without the FreeSASA peer");
  cmd->add_option("--peer-slices", args->peer_slices, "FreeSASA Lee-Richards slices per atom")->capture_default_str();
  cmd->add_flag("--trade", args->trade,
                "Also measure the speed/accuracy trade: every rt method across its parameters and the reference at "
                "growing spp, timed and compared with the converged reference (report \"trade\", plotted in the HTML)");
  cmd->add_flag("-q,--quiet", args->quiet, "No progress bar and no table");
  return [args] { return run_validate(*args); };
}

}  // namespace ocular::cli
