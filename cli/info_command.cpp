// `ocular info STRUCTURE [--model N]`: atoms, residues, chains, bonds, bounding box.
#include <cstdio>
#include <memory>
#include <string>

#include "cli/commands.h"
#include "common/chem/bonds.h"
#include "common/chem/structure_info.h"
#include "common/chem/structure_io.h"

namespace ocular::cli {

namespace {
struct InfoArgs {
  std::string path;
  int model = 1;
};
}  // namespace

Runner add_info_command(CLI::App& app) {
  auto args = std::make_shared<InfoArgs>();
  CLI::App* cmd =
      app.add_subcommand("info", "Print atoms, residues, chains, bonds and the bounding box of a structure");
  cmd->add_option("structure", args->path, "Structure file (.pdb/.cif/.ent, optionally .gz)")->required();
  cmd->add_option("--model", args->model, "Model number (1-based)")->capture_default_str();
  return [args] {
    LoadOptions opt;
    opt.model = args->model;
    Structure s = load_structure(args->path, opt);
    std::vector<Bond> bonds = detect_bonds(s);
    std::fputs(describe_structure(s, bonds).c_str(), stdout);
    return 0;
  };
}

}  // namespace ocular::cli
