// `ocular area STRUCTURE [--surface vdw|sas] [--probe A] [--radii bondi|protor|FILE]
//  [--selection SEL] [--model N] [--threads T] [--per-atom] [--json]`
//
// Exact area of the van der Waals surface (union of atom spheres) or of the
// solvent-accessible surface (spheres of radius + probe), per atom and in total
// (common/sphere_union_area.h). Defaults follow FreeSASA's so that the numbers compare
// with it on the same atoms: SAS with a 1.4 A probe, ProtOr radii, and the atoms
// FreeSASA reads by default: no HETATM records (ligands, waters) and no hydrogens
// (selection "not hetero and not hydrogen"). Every parameter that defines the area is
// printed. Nothing is written to files.
//
// `--surface gaussian` (with --spacing, --radius-scale, --isovalue) and `ses` are not
// implemented yet and say so.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <nlohmann/json.hpp>

#include "cli/cli_util.h"
#include "cli/commands.h"
#include "common/error.h"
#include "common/protor_radii.h"
#include "common/selection.h"
#include "common/sphere_union_area.h"
#include "common/structure_io.h"

namespace ocular::cli {

namespace {

constexpr const char* kDefaultSelection = "not hetero and not hydrogen";

struct AreaArgs {
  std::string path;
  std::string surface = "sas";
  std::optional<double> probe_A;
  std::string radii = "protor";
  std::string selection = kDefaultSelection;
  int model = 1;
  int threads = 0;
  bool per_atom = false;
  bool json = false;
  std::optional<double> spacing_A;
  std::optional<double> radius_scale;
  std::optional<double> isovalue;
};

std::string describe_radii(const std::string& radii) {
  if (radii == "protor") return "protor (ProtOr, Tsai et al. 1999; FreeSASA's default)";
  if (radii == "bondi") return "bondi (element van der Waals radii, Bondi 1964)";
  return "file " + radii;
}

int run_area(const AreaArgs& args) {
  // Surfaces and their options.
  const bool gaussian_opts = args.spacing_A || args.radius_scale || args.isovalue;
  if (args.surface == "gaussian") throw InputError("--surface gaussian: not implemented yet");
  if (args.surface == "ses") throw InputError("--surface ses: not implemented yet");
  if (args.surface != "vdw" && args.surface != "sas")
    throw InputError("--surface '" + args.surface + "': expected vdw or sas (gaussian and ses are not implemented yet)");
  if (gaussian_opts)
    throw InputError(std::string(args.spacing_A ? "--spacing" : args.radius_scale ? "--radius-scale" : "--isovalue") +
                     " applies to --surface gaussian only");
  const bool sas = args.surface == "sas";
  if (!sas && args.probe_A) throw InputError("--probe applies to --surface sas only (the vdw surface has no probe)");
  const double probe_A = sas ? args.probe_A.value_or(1.4) : 0.0;
  if (!std::isfinite(probe_A) || probe_A < 0 || probe_A > 100)
    throw InputError("--probe must be a radius between 0 and 100 A");
  if (args.threads < 0) throw InputError("--threads must be >= 0");
  const auto limit = limit_threads(args.threads);

  std::optional<RadiiTable> table;
  if (args.radii != "protor" && args.radii != "bondi") table = load_radii_table(args.radii);

  LoadOptions opt;
  opt.model = args.model;
  Structure s = load_structure(args.path, opt);
  std::vector<uint8_t> mask = evaluate_selection(s, args.selection);
  AtomRadii radii = args.radii == "protor"  ? assign_protor_radii(s)
                    : args.radii == "bondi" ? assign_element_radii(s)
                                            : assign_table_radii(s, *table);

  std::vector<uint32_t> atoms;
  std::vector<Vec3d> centers;
  std::vector<double> sphere_r;
  size_t fallbacks = 0;
  for (size_t i = 0; i < s.atom_count(); ++i) {
    if (!mask[i]) continue;
    atoms.push_back(uint32_t(i));
    centers.push_back(s.position[i]);
    sphere_r.push_back(radii.radius_A[i] + probe_A);
    fallbacks += radii.from_fallback[i];
  }
  auto t0 = std::chrono::steady_clock::now();
  SphereUnionArea area = sphere_union_area(centers, sphere_r);
  double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  const char* fallback_what = args.radii == "bondi" ? "have no published van der Waals radius (2.0 A used)"
                              : args.radii == "protor"
                                  ? "are not in the ProtOr table (element van der Waals radius used)"
                                  : "are not in the radius table (element van der Waals radius used)";
  if (fallbacks > 0)
    std::fprintf(stderr, "ocular: warning: %zu of %zu selected atoms %s\n", fallbacks, atoms.size(), fallback_what);

  auto atom_json = [&](size_t k) {
    uint32_t i = atoms[k];
    const Residue& r = s.residues[s.residue[i]];
    return nlohmann::json{{"index", i},
                          {"chain", s.chains[size_t(r.chain)].name},
                          {"resname", r.name},
                          {"resid", r.seq_num},
                          {"name", s.atom_name[i]},
                          {"radius_A", radii.radius_A[i]},
                          {"area_A2", area.per_sphere_A2[k]}};
  };

  if (args.json) {
    nlohmann::json j = {{"structure", args.path},
                        {"model", args.model},
                        {"surface", args.surface},
                        {"probe_A", probe_A},
                        {"radii", args.radii},
                        {"selection", args.selection},
                        {"method", "exact"},
                        {"atoms", atoms.size()},
                        {"fallback_radii", fallbacks},
                        {"total_area_A2", area.total_A2},
                        {"time_s", seconds}};
    if (args.per_atom) {
      nlohmann::json list = nlohmann::json::array();
      for (size_t k = 0; k < atoms.size(); ++k) list.push_back(atom_json(k));
      j["per_atom"] = std::move(list);
    }
    std::printf("%s\n", j.dump().c_str());
    return 0;
  }

  std::printf("structure: %s (model %d)\n", args.path.c_str(), args.model);
  if (sas)
    std::printf("surface: sas (solvent-accessible: atom radius + probe %.4g A)\n", probe_A);
  else
    std::printf("surface: vdw (van der Waals: atom radius, no probe)\n");
  std::printf("radii: %s; %zu atoms with element fallback radii\n", describe_radii(args.radii).c_str(), fallbacks);
  std::printf("selection: %s (%zu of %zu atoms)\n", args.selection.c_str(), atoms.size(), s.atom_count());
  std::printf("method: exact (arcs of the exposed cap boundaries, Stokes on each sphere, double precision)\n");
  if (args.per_atom) {
    std::printf("%8s %5s %-5s %6s %-5s %8s %12s\n", "index", "chain", "res", "resid", "name", "radius_A", "area_A2");
    for (size_t k = 0; k < atoms.size(); ++k) {
      uint32_t i = atoms[k];
      const Residue& r = s.residues[s.residue[i]];
      std::printf("%8u %5s %-5s %6d %-5s %8.3f %12.6f\n", i, s.chains[size_t(r.chain)].name.c_str(), r.name.c_str(),
                  r.seq_num, s.atom_name[i].c_str(), radii.radius_A[i], area.per_sphere_A2[k]);
    }
  }
  if (atoms.empty()) std::printf("note: the selection matches no atoms\n");
  std::printf("total area: %.6f A^2\n", area.total_A2);
  std::printf("time: %.4f s\n", seconds);
  return 0;
}

}  // namespace

Runner add_area_command(CLI::App& app) {
  auto args = std::make_shared<AreaArgs>();
  CLI::App* cmd = app.add_subcommand(
      "area", "Exact van der Waals or solvent-accessible surface area of a structure (total and per atom)");
  cmd->add_option("structure", args->path, "Structure file (.pdb/.cif/.ent, optionally .gz)")->required();
  cmd->add_option("--surface", args->surface, "vdw | sas (gaussian, ses: not implemented yet)")->capture_default_str();
  cmd->add_option("--probe", args->probe_A, "Probe radius for --surface sas, A [default: 1.4]");
  cmd->add_option("--radii", args->radii, "protor | bondi | FILE with lines 'RESNAME ATOMNAME RADIUS' ('*' = any residue)")
      ->capture_default_str();
  cmd->add_option("--selection", args->selection, "Atoms to include (default: FreeSASA's: no HETATM, no hydrogens)")
      ->capture_default_str();
  cmd->add_option("--model", args->model, "Model number (1-based)")->capture_default_str();
  cmd->add_option("--threads", args->threads, "Worker threads (0 = all cores)")->capture_default_str();
  cmd->add_flag("--per-atom", args->per_atom, "Also print each atom's area");
  cmd->add_flag("--json", args->json, "Print one JSON line");
  cmd->add_option("--spacing", args->spacing_A, "Grid spacing, A (--surface gaussian only)");
  cmd->add_option("--radius-scale", args->radius_scale, "Gaussian width / atom radius (--surface gaussian only)");
  cmd->add_option("--isovalue", args->isovalue, "Density isovalue (--surface gaussian only)");
  return [args] { return run_area(*args); };
}

}  // namespace ocular::cli
