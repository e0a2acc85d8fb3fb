// `ocular info STRUCTURE [--model N] [--json]`: atoms, residues, chains, bonds, bounding
// box; --json prints one JSON object (docs/json-outputs.md).
#include <cstdio>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "common/chem/bonds.h"
#include "common/chem/structure_info.h"
#include "common/chem/structure_io.h"

namespace ocular::cli {

namespace {
struct InfoArgs {
  std::string path;
  int model = 1;
  bool json = false;
};

nlohmann::json summary_json(const Structure& s, int model, const StructureSummary& r) {
  auto vec = [](const Vec3d& v) { return nlohmann::json::array({v.x, v.y, v.z}); };
  nlohmann::json box = nullptr;
  if (!r.bounds.empty()) box = {{"min_A", vec(r.bounds.lo)}, {"max_A", vec(r.bounds.hi)}, {"size_A", vec(r.bounds.extent())}};
  return {{"format_version", 1},
          {"file", s.source},
          {"model", model},
          {"model_name", s.model.empty() ? "1" : s.model},
          {"atoms", {{"total", r.atoms}, {"protein", r.protein}, {"nucleic", r.nucleic}, {"water", r.water},
                     {"other_hetero", r.other_hetero}, {"hydrogen", r.hydrogen}}},
          {"residues", r.residues},
          {"chains", r.chain_names},
          {"segments", r.segments},
          {"bonds", r.bonds},
          {"bounding_box", box}};
}
}  // namespace

Runner add_info_command(CLI::App& app) {
  auto args = std::make_shared<InfoArgs>();
  CLI::App* cmd =
      app.add_subcommand("info", "Print atoms, residues, chains, bonds and the bounding box of a structure");
  cmd->add_option("structure", args->path, "Structure file (.pdb/.cif/.ent, optionally .gz)")->required();
  cmd->add_option("--model", args->model, "Model number (1-based)")->capture_default_str();
  cmd->add_flag("--json", args->json, "Print one JSON object (docs/json-outputs.md)");
  return [args] {
    LoadOptions opt;
    opt.model = args->model;
    Structure s = load_structure(args->path, opt);
    std::vector<Bond> bonds = detect_bonds(s);
    if (args->json)
      std::printf("%s\n", summary_json(s, args->model, summarize_structure(s, bonds)).dump().c_str());
    else
      std::fputs(describe_structure(s, bonds).c_str(), stdout);
    return 0;
  };
}

}  // namespace ocular::cli
