// `ocular area STRUCTURE [--surface vdw|sas|gaussian] [--probe A] [--radii bondi|protor|FILE]
//  [--selection SEL] [--model N] [--threads T] [--per-atom] [--json]
//  [--spacing H] [--radius-scale R] [--isovalue I] [--mesher vdb|rt|both] [--export-mesh F]
//  [--export-vdb F.vdb]`
//
// Exact area of the van der Waals surface (union of atom spheres) or of the
// solvent-accessible surface (spheres of radius + probe), per atom and in total
// (cpu_ref/exact/sphere_union_area.h). Defaults follow FreeSASA's so that the numbers compare
// with it on the same atoms: SAS with a 1.4 A probe, ProtOr radii, and the atoms
// FreeSASA reads by default: no HETATM records (ligands, waters) and no hydrogens
// (selection "not hetero and not hydrogen"). Every parameter that defines the area is
// printed. Nothing is written to files.
//
// `--surface gaussian`: the mesh area of the Gaussian density surface
// (common/scene/gaussian_surface.h; alpha = radius scale x radius, default radii bondi as in
// `ocular render --repr gaussian`), from OpenVDB's volumeToMesh on the reference's sparse
// density grid (`vdb`, CPU), from the real-time backend's OpenCL marching cubes (`rt`), or
// both; no exact area exists for it. `--export-mesh` writes the first mesh as PLY or OBJ.
// `--surface ses`: the analytic Solvent Excluded Surface (cpu_ref/exact/ses_area.h): exact area
// (total and per atom) and enclosed volume from the Contour-Buildup patches.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <initializer_list>
#include <stdexcept>
#include <memory>
#include <optional>
#include <string>
#include <nlohmann/json.hpp>

#include "cli/cli_util.h"
#include "cli/commands.h"
#include "cli/frame_distributor.h"
#include "cli/trajectory_frames.h"
#include "common/base/text.h"
#include "common/base/atomic_file.h"
#include "common/base/error.h"
#include "common/base/mesh_io.h"
#include "common/base/svg_line_plot.h"
#include "common/chem/protor_radii.h"
#include "common/chem/selection.h"
#include "common/scene/representation.h"
#include "common/scene/value_checks.h"
#if OCULAR_AREA_GRIDS
#include "cpu_ref/grids/vdb_density.h"
#else
#include "cli/sibling_module.h"
#endif
#include "validate/areas/surface_measure.h"

namespace ocular::cli {

namespace {

constexpr const char* kDefaultSelection = kFreeSasaSelection;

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
  std::string mesher = "vdb";
  std::string export_mesh;
  std::string export_vdb;
  bool radii_given = false;
  std::string trajectory;          // with it: one measure a frame (trajectory_frames.h)
  std::string frames = ":";
  std::string csv;
  std::string plot;
  std::string fit_selection = "protein and name CA";
  bool unwrap = false;
  size_t smooth = 1;
};

// Every number printed is finite, or nothing is printed and the run fails.
void require_finite(const validate::SurfaceMeasure& m, std::initializer_list<double> more, const std::string& path) {
  auto bad = [&](double v) {
    if (!std::isfinite(v))
      throw std::runtime_error(path + ": a computed area or volume is " + std::to_string(v) +
                               " (not finite); nothing is printed");
  };
  bad(m.exact_A2);
  for (double v : more) bad(v);
  for (double v : m.per_atom_A2) bad(v);
}

std::string describe_radii(const std::string& radii) {
  if (radii == "protor") return "protor (ProtOr, Tsai et al. 1999; FreeSASA's default)";
  if (radii == "bondi") return "bondi (element van der Waals radii: Bondi 1964 where tabulated)";
  return "file " + radii;
}

// The area command's one representation: the structure, the selection, the radius set
// and the surface's parameters, as the renderer would draw it (gray: colors only reach
// an exported mesh).
Scene area_scene(const AreaArgs& args, ReprType type, const std::string& radii, double probe_A) {
  try {
    check_selection_syntax(args.selection);
  } catch (const InputError& e) {
    throw InputError(std::string("--selection: ") + e.what());
  }
  auto in_range = [](const std::optional<double>& v, const char* flag, double hi) {
    if (v && !(*v > 0 && *v <= hi))
      throw InputError(std::string(flag) + " must be in (0, " + std::to_string(int(hi)) + "], got " + std::to_string(*v));
  };
  in_range(args.spacing_A, "--spacing", 10);
  in_range(args.radius_scale, "--radius-scale", 10);
  if (args.isovalue && !(*args.isovalue <= 100)) throw InputError("--isovalue must be at most 100");
  Scene scene;
  StructureSource src;
  src.path = args.path;
  src.model = args.model;
  scene.structures.push_back(src);
  Representation rep;
  rep.type = type;
  rep.selection = args.selection;
  rep.radii = radii;
  rep.probe_radius_A = probe_A;
  rep.radius_scale = args.radius_scale.value_or(1.0);
  rep.isovalue = args.isovalue.value_or(0.5);
  rep.grid_spacing_A = args.spacing_A.value_or(1.0);
  rep.color.scheme = ColorScheme::Uniform;
  rep.color.uniform = Rgb{0.8f, 0.8f, 0.8f};
  scene.representations.push_back(rep);
  load_scene_structures(scene);
  return scene;
}

// `ocular area --json`: one object a run; every surface has the keys format_version,
// structure, model, surface, probe_A, radii, selection, method, atoms, fallback_radii,
// total_area_A2, volume_A3 (null where not computed), time_s; then its own
// (docs/json-outputs.md). The version changes when a key changes meaning or goes.
constexpr int kAreaJsonVersion = 1;

// A selection that matches nothing is said on stderr too (the area is then 0, not an error).
void warn_if_nothing_selected(const validate::SurfaceMeasure& m, const AreaArgs& args) {
  if (m.atoms.empty())
    std::fprintf(stderr, "ocular: warning: %s: selection \"%s\" matches no atom (of %zu)\n", args.path.c_str(),
                 shorten(args.selection, 80).c_str(), m.structure_atoms);
}

nlohmann::json per_atom_json(const Structure& s, const validate::SurfaceMeasure& m) {
  nlohmann::json list = nlohmann::json::array();
  for (size_t k = 0; k < m.atoms.size(); ++k) {
    const uint32_t i = m.atoms[k];
    const Residue& res = s.residues[s.residue[i]];
    list.push_back({{"index", i}, {"chain", s.chains[size_t(res.chain)].name}, {"resname", res.name},
                    {"resid", res.seq_num}, {"name", s.atom_name[i]}, {"radius_A", m.radii_A[k]},
                    {"area_A2", m.per_atom_A2[k]}});
  }
  return list;
}

void print_per_atom(const Structure& s, const validate::SurfaceMeasure& m) {
  std::printf("%8s %5s %-5s %6s %-5s %8s %12s\n", "index", "chain", "res", "resid", "name", "radius_A", "area_A2");
  for (size_t k = 0; k < m.atoms.size(); ++k) {
    const uint32_t i = m.atoms[k];
    const Residue& r = s.residues[s.residue[i]];
    std::printf("%8u %5s %-5s %6d %-5s %8.3f %12.6f\n", i, s.chains[size_t(r.chain)].name.c_str(), r.name.c_str(),
                r.seq_num, s.atom_name[i].c_str(), m.radii_A[k], m.per_atom_A2[k]);
  }
}

// The scalar leaves of a JSON object as "a.b" -> value (arrays by index), in key order.
void flatten(const nlohmann::json& j, const std::string& prefix, std::vector<std::pair<std::string, nlohmann::json>>* out) {
  if (j.is_object()) {
    for (auto it = j.begin(); it != j.end(); ++it) flatten(*it, prefix.empty() ? it.key() : prefix + "." + it.key(), out);
  } else if (j.is_array()) {
    for (size_t i = 0; i < j.size(); ++i) flatten(j[i], prefix + "." + std::to_string(i), out);
  } else {
    out->push_back({prefix, j});
  }
}

std::string csv_cell(const nlohmann::json& v) {
  if (v.is_null()) return "";
  if (v.is_string()) {
    std::string t = v.get<std::string>(), q = "\"";
    for (char c : t) q += c == '"' ? std::string("\"\"") : std::string(1, c);
    return q + "\"";
  }
  return v.dump();
}

// `ocular area TOPOLOGY TRAJECTORY`: `measure` gives a frame's single-structure JSON
// object; each gets "frame", "time_ps" and "rmsd_A". Text: one line a frame as it is done;
// --json: {"format_version", "topology", "trajectory", "frames_range", "fit_selection",
// "frames": [...]} at the end; --csv FILE: the frames' scalar keys as a table (written
// atomically, checked writable before any frame is read).
int run_area_series(const AreaArgs& args, Scene scene, const std::function<nlohmann::json(const Scene&)>& measure) {
  std::unique_ptr<AtomicFile> csv, plot;
  if (!args.csv.empty()) csv = std::make_unique<AtomicFile>(args.csv);
  if (!args.plot.empty()) {
    if (!ends_with(args.plot, ".svg")) throw InputError("--plot '" + args.plot + "': the file must end in .svg");
    plot = std::make_unique<AtomicFile>(args.plot);
  }
  try {
    check_selection_syntax(args.fit_selection);
  } catch (const InputError& e) {
    throw InputError(std::string("--fit-selection: ") + e.what());
  }
  TrajectoryFrames tf(args.trajectory, args.frames, *scene.structures[0].data, args.fit_selection,
                      {args.unwrap, args.smooth});
  FrameDistributor dist;  // under mpirun: the frames spread over the ranks
  const bool print_lines = !args.json && dist.rank() == 0;
  if (print_lines)
    std::printf("topology: %s; trajectory: %s (%s, %zu frames, %zu atoms); frames %s: %zu%s\n", args.path.c_str(),
                args.trajectory.c_str(), tf.reader().format(), tf.reader().frame_count(), tf.reader().atom_count(),
                args.frames.c_str(), tf.frames().size(),
                dist.distributed() ? (" over " + std::to_string(dist.size()) + " MPI ranks").c_str() : "");
  auto print_line = [&](const nlohmann::json& j) {
    std::printf("frame %zu", j["frame"].get<size_t>());
    if (j["time_ps"].is_number()) std::printf("  time %.3f ps", j["time_ps"].get<double>());
    std::printf("  area %.6f A^2", j["total_area_A2"].get<double>());
    if (j["volume_A3"].is_number()) std::printf("  volume %.6f A^3", j["volume_A3"].get<double>());
    if (j["rmsd_A"].is_number()) std::printf("  rmsd %.4f A", j["rmsd_A"].get<double>());
    std::printf("\n");
    std::fflush(stdout);
  };
  nlohmann::json frames = nlohmann::json::array();
  // One rank's bad frame: said there, the other frames go on, the run fails at the end.
  const bool failed = dist.run(
      tf.frames().size(), [&](size_t i) { return tf.frames()[i]; },
      [&](size_t i) {
        const size_t k = tf.frames()[i];
        tf.load(k);
        scene.structures[0].data = tf.structure();
        nlohmann::json j = measure(scene);
        j["frame"] = k;
        j["time_ps"] = tf.frame().time_ps ? nlohmann::json(*tf.frame().time_ps) : nlohmann::json(nullptr);
        j["rmsd_A"] = tf.rmsd_A() ? nlohmann::json(*tf.rmsd_A()) : nlohmann::json(nullptr);
        j["trajectory"] = args.trajectory;
        if (print_lines && !dist.distributed()) print_line(j);
        frames.push_back(std::move(j));
      });
  if (dist.distributed()) {
    // Every rank's frames to rank 0, in frame order; rank 0 alone writes the outputs.
    const std::vector<std::string> parts = dist.gather(frames.dump());
    if (dist.any(failed)) return 1;
    if (dist.rank() != 0) return 0;
    std::vector<nlohmann::json> all;
    for (const std::string& p : parts)
      for (nlohmann::json& j : nlohmann::json::parse(p)) all.push_back(std::move(j));
    std::sort(all.begin(), all.end(),
              [](const nlohmann::json& a, const nlohmann::json& b) { return a["frame"] < b["frame"]; });
    frames = nlohmann::json::array();
    for (nlohmann::json& j : all) {
      if (print_lines) print_line(j);
      frames.push_back(std::move(j));
    }
  }
  if (csv) {
    std::vector<std::pair<std::string, nlohmann::json>> head;
    flatten(frames[0], "", &head);
    std::string text;
    for (size_t c = 0; c < head.size(); ++c) text += (c ? "," : "") + head[c].first;
    text += "\n";
    for (const nlohmann::json& f : frames) {
      std::vector<std::pair<std::string, nlohmann::json>> row;
      flatten(f, "", &row);
      for (size_t c = 0; c < head.size(); ++c) {
        const nlohmann::json* v = nullptr;
        for (const auto& [key, value] : row)
          if (key == head[c].first) v = &value;
        text += (c ? "," : "") + (v ? csv_cell(*v) : std::string());
      }
      text += "\n";
    }
    std::ofstream out(csv->temp_path(), std::ios::binary);
    out << text;
    out.close();
    if (!out) fail_output(args.csv, "writing", errno);
    csv->commit();
  }
  if (plot) {
    // Against time where every frame has one, else the frame index; area, then volume and
    // RMSD where there are.
    bool timed = true, volumes = true, rmsds = true;
    for (const nlohmann::json& f : frames) {
      timed = timed && f["time_ps"].is_number();
      volumes = volumes && f["volume_A3"].is_number();
      rmsds = rmsds && f["rmsd_A"].is_number();
    }
    std::vector<double> x;
    std::vector<PlotSeries> series{{args.surface + " area (A^2)", {}}};
    if (volumes) series.push_back({args.surface + " volume (A^3)", {}});
    if (rmsds) series.push_back({"RMSD of " + args.fit_selection + " (A)", {}});
    for (const nlohmann::json& f : frames) {
      x.push_back(timed ? f["time_ps"].get<double>() : f["frame"].get<double>());
      series[0].y.push_back(f["total_area_A2"].get<double>());
      if (volumes) series[1].y.push_back(f["volume_A3"].get<double>());
      if (rmsds) series.back().y.push_back(f["rmsd_A"].get<double>());
    }
    auto base = [](const std::string& p) { return p.substr(p.find_last_of('/') + 1); };
    const std::string svg =
        svg_line_plot(base(args.path) + " + " + base(args.trajectory), timed ? "time (ps)" : "frame", x, series);
    std::ofstream out(plot->temp_path(), std::ios::binary);
    out << svg;
    out.close();
    if (!out) fail_output(args.plot, "writing", errno);
    plot->commit();
  }
  if (args.json) {
    const nlohmann::json doc = {{"format_version", kAreaJsonVersion}, {"topology", args.path},
                                {"trajectory", args.trajectory},     {"trajectory_format", tf.reader().format()},
                                {"frames_range", args.frames},        {"fit_selection", args.fit_selection},
                                {"frames", frames}};
    std::printf("%s\n", doc.dump().c_str());
  }
  return 0;
}

// The series of an exact surface from its `measure(scene, warn)` and `to_json(measure,
// structure)`: warnings for the first frame only, and on rank 0 alone under MPI.
template <typename Measure, typename ToJson>
int run_exact_series(const AreaArgs& args, const Scene& scene, const Measure& measure, const ToJson& to_json) {
  bool first = mpi_rank_from_environment() == 0;
  return run_area_series(args, scene, [&](const Scene& sc) {
    const validate::SurfaceMeasure m = measure(sc, first);
    first = false;
    return to_json(m, *sc.structures[0].data);
  });
}

#if OCULAR_AREA_GRIDS
int run_gaussian_area(const AreaArgs& args, const std::string& radii_set) {
  const double scale = args.radius_scale.value_or(1.0);
  const double spacing = args.spacing_A.value_or(1.0);
  if (!(spacing > 0) || !std::isfinite(spacing)) throw InputError("--spacing must be > 0 A");
  if (!(scale > 0) || !std::isfinite(scale)) throw InputError("--radius-scale must be > 0");
  if (!std::isfinite(args.isovalue.value_or(0.5))) throw InputError("--isovalue must be a finite number");
  // An export that cannot be written fails now, not after the surface is computed.
  for (const std::string& out : {args.export_mesh, args.export_vdb})
    if (!out.empty()) AtomicFile probe(out);
  const Scene scene = area_scene(args, ReprType::Gaussian, radii_set, 0.0);
  validate::MeasureOptions mo;
  mo.mesh_vdb = args.mesher == "vdb" || args.mesher == "both";
  mo.mesh_rt = args.mesher == "rt" || args.mesher == "both";
  mo.rt_failure_is_note = args.mesher == "both";
  auto gaussian_json = [&](const validate::SurfaceMeasure& m) {
    const GaussianSurfacePrim& surf = m.gaussian;
    const double total = m.meshes.empty() ? 0.0 : m.meshes[0].area_A2;
    nlohmann::json meshes = nlohmann::json::array();
    for (const validate::MeshMeasure& r : m.meshes)
      meshes.push_back({{"mesher", r.mesher},
                        {"area_A2", r.area_A2},
                        {"triangles", r.mesh.triangle_count()},
                        {"vertices", r.mesh.vertex_count()},
                        {"density_s", r.density_s},
                        {"mesh_s", r.mesh_s},
                        {"vdb_bytes", r.vdb_bytes},
                        {"dense_bytes", r.dense_bytes}});
    double time_s = 0;
    for (const validate::MeshMeasure& r : m.meshes) time_s += r.density_s + r.mesh_s;
    return nlohmann::json{{"format_version", kAreaJsonVersion},
                          {"structure", args.path},  {"model", args.model},
                          {"surface", "gaussian"},   {"probe_A", nullptr},
                          {"volume_A3", nullptr},    {"time_s", time_s},
                          {"radii", radii_set},      {"selection", args.selection},
                          {"method", "mesh"},        {"atoms", m.atoms.size()},
                          {"fallback_radii", m.fallback_radii}, {"radius_scale", scale},
                          {"isovalue", surf.isovalue}, {"spacing_A", surf.grid_spacing_A},
                          {"cutoff_sigmas", surf.cutoff_sigmas},
                          {"truncation_error", gaussian_truncation_error(surf.cutoff_sigmas)},
                          {"total_area_A2", total},  {"meshes", meshes},
                          {"notes", m.notes}};
  };
  if (!args.trajectory.empty()) {
    if (!args.export_mesh.empty() || !args.export_vdb.empty())
      throw InputError("--export-mesh and --export-vdb apply to one structure, not to a trajectory");
    bool first = mpi_rank_from_environment() == 0;  // warnings once, not once a rank
    return run_area_series(args, scene, [&](const Scene& sc) {
      const validate::SurfaceMeasure m = validate::measure_surface(sc, 0, mo);
      if (first) warn_if_nothing_selected(m, args);
      first = false;
      for (const auto& mesh : m.meshes) require_finite(m, {mesh.area_A2}, args.path);
      return gaussian_json(m);
    });
  }
  validate::SurfaceMeasure m = validate::measure_surface(scene, 0, mo);
  warn_if_nothing_selected(m, args);
  const GaussianSurfacePrim& surf = m.gaussian;
  const bool empty_iso = !(surf.isovalue > 0);
  if (!args.export_mesh.empty()) {
    if (m.meshes.empty()) throw InputError("--export-mesh: there is no mesh to write");
    if (ends_with(args.export_mesh, ".ply"))
      write_ply(args.export_mesh, m.meshes[0].mesh);
    else if (ends_with(args.export_mesh, ".obj"))
      write_obj(args.export_mesh, m.meshes[0].mesh);
    else
      throw InputError("--export-mesh '" + args.export_mesh + "': the file must end in .ply or .obj");
  }
  if (!args.export_vdb.empty()) {
    if (!ends_with(args.export_vdb, ".vdb"))
      throw InputError("--export-vdb '" + args.export_vdb + "': the file must end in .vdb");
    if (surf.atoms.empty() || empty_iso) throw InputError("--export-vdb: there is no density to write");
    write_density_vdb(*compute_density_vdb(surf).grid, args.export_vdb);
  }
  const double total = m.meshes.empty() ? 0.0 : m.meshes[0].area_A2;
  for (const auto& mesh : m.meshes) require_finite(m, {mesh.area_A2}, args.path);
  if (args.json) {
    std::printf("%s\n", gaussian_json(m).dump().c_str());
    return 0;
  }
  std::printf("structure: %s (model %d)\n", args.path.c_str(), args.model);
  std::printf("surface: gaussian (D = sum exp(-d^2 / 2 alpha^2) = %g, alpha = %g x radius, cutoff %g alpha: "
              "truncation <= %.2g per atom)\n",
              surf.isovalue, scale, surf.cutoff_sigmas, gaussian_truncation_error(surf.cutoff_sigmas));
  std::printf("radii: %s; %zu atoms with element fallback radii\n", describe_radii(radii_set).c_str(),
              m.fallback_radii);
  std::printf("selection: %s (%zu of %zu atoms)\n", args.selection.c_str(), m.atoms.size(), m.structure_atoms);
  std::printf("grid spacing: %g A\n", surf.grid_spacing_A);
  for (const validate::MeshMeasure& r : m.meshes)
    std::printf("mesh %-3s: area %.4f A^2, %zu triangles, density %.4f s, mesh %.4f s%s\n", r.mesher.c_str(),
                r.area_A2, r.mesh.triangle_count(), r.density_s, r.mesh_s,
                r.vdb_bytes ? (", VDB " + std::to_string(r.vdb_bytes >> 10) + " KiB vs dense " +
                               std::to_string(r.dense_bytes >> 10) + " KiB").c_str()
                            : "");
  for (const std::string& n : m.notes) std::printf("note: %s\n", n.c_str());
  std::printf("total area: %.6f A^2 (%s mesh)\n", total, m.meshes.empty() ? "no" : m.meshes[0].mesher.c_str());
  return 0;
}

#else
// The Gaussian surface needs OpenVDB and rt: the same command line runs in the module
// ocular-area-grids.so beside this one, so that vdw, sas and ses load neither.
int run_gaussian_area(const AreaArgs&, const std::string&) {
  return run_sibling_module("ocular-area-grids.so", module_command_line());
}
#endif

int run_ses_area(const AreaArgs& args) {
  if (args.spacing_A || args.radius_scale || args.isovalue || args.mesher != "vdb" || !args.export_mesh.empty() ||
      !args.export_vdb.empty())
    throw InputError("--spacing, --radius-scale, --isovalue, --mesher, --export-mesh and --export-vdb apply to "
                     "--surface gaussian only");
  const double probe_A = args.probe_A.value_or(1.4);
  check_probe_radius_A(probe_A, "--probe");
  const auto limit = limit_threads(args.threads);
  const Scene scene = area_scene(args, ReprType::Ses, args.radii, probe_A);
  validate::MeasureOptions mo;
  mo.per_atom = args.per_atom;
  auto measure = [&](const Scene& sc, bool warn) {
    validate::SurfaceMeasure m = validate::measure_exact_surface(sc, 0, mo);
    if (warn) warn_if_nothing_selected(m, args);
    const SesArea& a = m.ses;
    require_finite(m, {a.volume_A3, a.convex_A2, a.saddle_A2, a.concave_A2}, args.path);
    if (warn && m.fallback_radii > 0)
      std::fprintf(stderr, "ocular: warning: %zu of %zu selected atoms have fallback radii\n", m.fallback_radii,
                   m.atoms.size());
    return m;
  };
  auto to_json = [&](const validate::SurfaceMeasure& m, const Structure& st) {
    const SesArea& a = m.ses;
    nlohmann::json j = {{"format_version", kAreaJsonVersion},
                        {"structure", args.path}, {"model", args.model},     {"surface", "ses"},
                        {"probe_A", probe_A},     {"radii", args.radii},     {"selection", args.selection},
                        {"method", "exact"},      {"atoms", m.atoms.size()}, {"fallback_radii", m.fallback_radii},
                        {"total_area_A2", m.exact_A2}, {"volume_A3", a.volume_A3}, {"time_s", m.exact_s},
                        {"patches", {{"convex_A2", a.convex_A2}, {"saddle_A2", a.saddle_A2},
                                     {"concave_A2", a.concave_A2}, {"saddles", a.saddle_patches},
                                     {"concave", a.concave_patches}, {"spindle_saddles", a.spindle_saddles},
                                     {"overlapping_probes", a.overlapping_probes},
                                     {"cocircular_probes", a.cocircular_probes},
                                     {"clipped_probes", a.clipped_probes},
                                     {"buried_atoms", a.buried_atoms}}}};
    if (args.per_atom) j["per_atom"] = per_atom_json(st, m);
    return j;
  };
  if (!args.trajectory.empty()) return run_exact_series(args, scene, measure, to_json);
  const Structure& s = *scene.structures[0].data;
  const validate::SurfaceMeasure m = measure(scene, true);
  const SesArea& area = m.ses;
  if (args.json) {
    std::printf("%s\n", to_json(m, s).dump().c_str());
    return 0;
  }
  std::printf("structure: %s (model %d)\n", args.path.c_str(), args.model);
  std::printf("surface: ses (solvent-excluded: probe %.4g A rolled over the atom spheres)\n", probe_A);
  std::printf("radii: %s; %zu atoms with element fallback radii\n", describe_radii(args.radii).c_str(),
              m.fallback_radii);
  std::printf("selection: %s (%zu of %zu atoms)\n", args.selection.c_str(), m.atoms.size(), m.structure_atoms);
  std::printf("method: exact (Contour-Buildup patches: convex, saddle, concave; double precision)\n");
  if (args.per_atom) print_per_atom(s, m);
  if (m.atoms.empty()) std::printf("note: the selection matches no atoms\n");
  std::printf("patches: convex %.4f, saddle %.4f, concave %.4f A^2; %zu saddles (%zu spindle), %zu concave "
              "(%zu overlapping, %zu cocircular, %zu clipped by moving probes), %zu buried atoms\n",
              area.convex_A2, area.saddle_A2, area.concave_A2, area.saddle_patches, area.spindle_saddles,
              area.concave_patches, area.overlapping_probes, area.cocircular_probes, area.clipped_probes,
              area.buried_atoms);
  std::printf("total area: %.6f A^2\n", m.exact_A2);
  std::printf("volume: %.6f A^3\n", area.volume_A3);
  std::printf("time: %.4f s\n", m.exact_s);
  return 0;
}

int run_area(const AreaArgs& args) {
  if (args.trajectory.empty() && (args.frames != ":" || !args.csv.empty() || !args.plot.empty() ||
                                  args.fit_selection != "protein and name CA" || args.unwrap || args.smooth != 1))
    throw UsageError("area", std::string(args.frames != ":" ? "--frames"
                                         : !args.csv.empty() ? "--csv"
                                         : !args.plot.empty() ? "--plot"
                                         : args.unwrap       ? "--unwrap"
                                         : args.smooth != 1  ? "--smooth"
                                                             : "--fit-selection") +
                                 " needs a TRAJECTORY after the structure");
  // Surfaces and their options.
  const bool gaussian_opts = args.spacing_A || args.radius_scale || args.isovalue;
  const bool gaussian = args.surface == "gaussian";
  if (args.surface == "ses") return run_ses_area(args);
  if (args.surface != "vdw" && args.surface != "sas" && !gaussian)
    throw InputError("--surface '" + args.surface + "': expected vdw, sas, ses or gaussian");
  if (gaussian_opts && !gaussian)
    throw InputError(std::string(args.spacing_A ? "--spacing" : args.radius_scale ? "--radius-scale" : "--isovalue") +
                     " applies to --surface gaussian only");
  if (!gaussian && (args.mesher != "vdb" || !args.export_mesh.empty() || !args.export_vdb.empty()))
    throw InputError(std::string(!args.export_vdb.empty() ? "--export-vdb"
                                 : args.export_mesh.empty() ? "--mesher"
                                                            : "--export-mesh") +
                     " applies to --surface gaussian only");
  if (args.mesher != "vdb" && args.mesher != "rt" && args.mesher != "both")
    throw InputError("--mesher '" + args.mesher + "': expected vdb, rt or both");
  if (gaussian && args.probe_A) throw InputError("--probe does not apply to --surface gaussian");
  const bool sas = args.surface == "sas";
  if (!sas && args.probe_A) throw InputError("--probe applies to --surface sas only (the vdw surface has no probe)");
  const double probe_A = sas ? args.probe_A.value_or(1.4) : 0.0;
  check_probe_radius_A(probe_A, "--probe");
  const auto limit = limit_threads(args.threads);

  // The Gaussian surface uses the element radii by default, as `ocular render` does.
  if (gaussian) return run_gaussian_area(args, args.radii_given ? args.radii : "bondi");

  const Scene scene = area_scene(args, sas ? ReprType::Sas : ReprType::Spacefill, args.radii, probe_A);
  validate::MeasureOptions mo;
  mo.per_atom = args.per_atom;
  const char* fallback_what = args.radii == "bondi" ? "have no published van der Waals radius (2.0 A used)"
                              : args.radii == "protor"
                                  ? "are not in the ProtOr table (element van der Waals radius used)"
                                  : "are not in the radius table (element van der Waals radius used)";
  auto measure = [&](const Scene& sc, bool warn) {
    validate::SurfaceMeasure m = validate::measure_exact_surface(sc, 0, mo);
    if (warn) warn_if_nothing_selected(m, args);
    require_finite(m, {}, args.path);
    if (warn && m.fallback_radii > 0)
      std::fprintf(stderr, "ocular: warning: %zu of %zu selected atoms %s\n", m.fallback_radii, m.atoms.size(),
                   fallback_what);
    return m;
  };
  auto to_json = [&](const validate::SurfaceMeasure& m, const Structure& st) {
    nlohmann::json j = {{"format_version", kAreaJsonVersion},
                        {"structure", args.path},
                        {"model", args.model},
                        {"surface", args.surface},
                        {"volume_A3", nullptr},
                        {"probe_A", probe_A},
                        {"radii", args.radii},
                        {"selection", args.selection},
                        {"method", "exact"},
                        {"atoms", m.atoms.size()},
                        {"fallback_radii", m.fallback_radii},
                        {"total_area_A2", m.exact_A2},
                        {"time_s", m.exact_s}};
    if (args.per_atom) j["per_atom"] = per_atom_json(st, m);
    return j;
  };
  if (!args.trajectory.empty()) return run_exact_series(args, scene, measure, to_json);
  const Structure& s = *scene.structures[0].data;
  const validate::SurfaceMeasure m = measure(scene, true);
  if (args.json) {
    std::printf("%s\n", to_json(m, s).dump().c_str());
    return 0;
  }

  std::printf("structure: %s (model %d)\n", args.path.c_str(), args.model);
  if (sas)
    std::printf("surface: sas (solvent-accessible: atom radius + probe %.4g A)\n", probe_A);
  else
    std::printf("surface: vdw (van der Waals: atom radius, no probe)\n");
  std::printf("radii: %s; %zu atoms with element fallback radii\n", describe_radii(args.radii).c_str(),
              m.fallback_radii);
  std::printf("selection: %s (%zu of %zu atoms)\n", args.selection.c_str(), m.atoms.size(), m.structure_atoms);
  std::printf("method: exact (arcs of the exposed cap boundaries, Stokes on each sphere, double precision)\n");
  if (args.per_atom) print_per_atom(s, m);
  if (m.atoms.empty()) std::printf("note: the selection matches no atoms\n");
  std::printf("total area: %.6f A^2\n", m.exact_A2);
  std::printf("time: %.4f s\n", m.exact_s);
  return 0;
}

}  // namespace

Runner add_area_command(CLI::App& app) {
  auto args = std::make_shared<AreaArgs>();
  CLI::App* cmd = app.add_subcommand(
      "area", "Surface area of a structure: exact VdW, SAS and SES, or the Gaussian surface's mesh");
  cmd->add_option("structure", args->path,
                  "Structure file (.pdb/.cif/.ent/.gro, optionally .gz), or a topology (also .psf) with TRAJECTORY")
      ->required();
  cmd->add_option("trajectory", args->trajectory,
                  "Trajectory (XTC, TRR, DCD or multi-model PDB): one measure a frame of --frames");
  cmd->add_option("--frames", args->frames, "Frames A:B[:STEP] of the trajectory (0-based, B exclusive) [default: all]");
  cmd->add_option("--csv", args->csv, "With a trajectory: also write the per-frame values as a CSV table");
  cmd->add_option("--plot", args->plot, "With a trajectory: also plot area, volume and RMSD against time (.svg)");
  cmd->add_flag("--unwrap", args->unwrap,
                "With a trajectory: make molecules split across the periodic box whole in each frame");
  cmd->add_option("--smooth", args->smooth,
                  "With a trajectory: average each frame over a window of W frames (odd), superposed on the fit atoms");
  cmd->add_option("--fit-selection", args->fit_selection,
                  "With a trajectory: atoms of the per-frame RMSD after superposition onto frame 0")
      ->capture_default_str();
  cmd->add_option("--surface", args->surface, "vdw | sas | ses | gaussian")->capture_default_str();
  cmd->add_option("--probe", args->probe_A, "Probe radius for --surface sas, A [default: 1.4]");
  cmd->add_option("--radii", args->radii,
                  "protor | bondi | FILE with lines 'RESNAME ATOMNAME RADIUS' ('*' = any residue) or a FreeSASA "
                  "classifier configuration (types:/atoms: sections, e.g. protor.config) [default: protor; "
                  "bondi for gaussian]")
      ->each([args](const std::string&) { args->radii_given = true; });
  cmd->add_option("--selection", args->selection, "Atoms to include (default: FreeSASA's: no HETATM, no hydrogens)")
      ->capture_default_str();
  cmd->add_option("--model", args->model, "Model number (1-based)")->capture_default_str();
  cmd->add_option("--threads", args->threads, "Worker threads (0 = all cores)")->capture_default_str();
  cmd->add_flag("--per-atom", args->per_atom, "Also print each atom's area");
  cmd->add_flag("--json", args->json, "Print one JSON line");
  cmd->add_option("--spacing", args->spacing_A, "Grid spacing, A (--surface gaussian only) [default: 1.0]");
  cmd->add_option("--radius-scale", args->radius_scale,
                  "Gaussian width / atom radius (--surface gaussian only) [default: 1.0]");
  cmd->add_option("--isovalue", args->isovalue, "Density isovalue (--surface gaussian only) [default: 0.5]");
  cmd->add_option("--mesher", args->mesher, "gaussian: vdb (OpenVDB volumeToMesh, CPU), rt (OpenCL marching "
                                            "cubes) or both")
      ->capture_default_str();
  cmd->add_option("--export-mesh", args->export_mesh, "gaussian: write the (first) mesh as .ply or .obj");
  cmd->add_option("--export-vdb", args->export_vdb,
                  "gaussian: write the density as an OpenVDB FloatGrid (.vdb, sparse: voxels within the cutoff)");
  return [args] { return run_area(*args); };
}

}  // namespace ocular::cli
