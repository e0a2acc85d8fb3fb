// `ocular_area_bench [--quick] [--structure PATH]...`: the exact solvent-accessible surface
// area (cpu_ref/exact/sphere_union_area.h) against FreeSASA's Lee–Richards in the same run, on
// the same atoms (FreeSASA's defaults: no HETATM, no hydrogens) with the same radii
// (ProtOr) and probe (1.4 A): time and area. JSON lines on stdout, one per structure,
// plus a "meta" line. Target: for a ~10k-atom protein the exact SAS takes no
// more time than FreeSASA's default Lee–Richards (20 slices): time_ratio <= 1.
// Times are wall clock, best of 3 (FreeSASA's includes reading its PDB file; ours
// excludes reading the structure, which is done once).
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "bench/bench_util.h"
#include "common/chem/protor_radii.h"
#include "cpu_ref/exact/sphere_union_area.h"
#include "common/chem/structure_io.h"

using namespace ocular;
using namespace ocular::bench;

namespace {

std::string resolve(const std::string& p) { return resolve_source_path(p, OCULAR_SOURCE_DIR); }

// FreeSASA on `pdb` (decompressed copy for .gz) with `slices`: {area, best-of-3 seconds}.
bool freesasa(const std::string& pdb, int slices, double* area, double* seconds) {
  const std::string out = (std::filesystem::temp_directory_path() / "ocular_area_bench.json").string();
  char cmd[2048];
  std::snprintf(cmd, sizeof cmd,
                "freesasa --lee-richards --resolution=%d --format=json --depth=structure '%s' > '%s' 2>/dev/null",
                slices, pdb.c_str(), out.c_str());
  *seconds = kInf;
  for (int k = 0; k < 3; ++k) {
    const auto t0 = Clock::now();
    if (std::system(cmd) != 0) return false;
    *seconds = std::min(*seconds, seconds_since(t0));
  }
  std::ifstream in(out);
  const json j = json::parse(std::string(std::istreambuf_iterator<char>(in), {}));
  *area = j["results"][0]["structure"][0]["area"]["total"].get<double>();
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> structures;
  bool quick = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--quick") {
      quick = true;
    } else if (a == "--structure" && i + 1 < argc) {
      structures.push_back(argv[++i]);
    } else {
      std::fprintf(stderr, "usage: ocular_area_bench [--quick] [--structure PATH]...\n");
      return 2;
    }
  }
  if (structures.empty()) {
    structures = {"scenes/structures/1crn.pdb", "scenes/structures/1ubq.pdb", "scenes/structures/1af6.pdb"};
    if (!quick) structures.push_back("scenes/structures/1aon.pdb.gz");
  }
  const bool have_peer = std::system("command -v freesasa >/dev/null 2>&1") == 0;
  emit(json{{"bench", "area_meta"}, {"freesasa", have_peer}, {"loadavg_1m", loadavg_1m()},
            {"note", "exact SAS (ProtOr, probe 1.4, FreeSASA's default atoms) vs FreeSASA Lee-Richards"}});
  for (const std::string& path_in : structures) {
    const std::string path = resolve(path_in);
    Structure s = load_structure(path);
    const ProtorAtoms atoms = protor_atoms(s);
    const std::vector<Vec3d>& c = atoms.centers;
    std::vector<double> rr = atoms.radii_A;
    for (double& x : rr) x += 1.4;
    double t_exact = kInf, area = 0;
    for (int k = 0; k < 3; ++k) {
      const auto t0 = Clock::now();
      area = sphere_union_area(c, rr).total_A2;
      t_exact = std::min(t_exact, seconds_since(t0));
    }
    json j{{"bench", "area"}, {"structure", std::filesystem::path(path).filename().string()}, {"atoms", c.size()},
           {"exact_A2", area}, {"exact_s", r6(t_exact)}};
    if (have_peer) {
      // FreeSASA reads plain PDB/mmCIF: give it a decompressed copy of a .gz file.
      std::string peer_input = path;
      if (path.size() > 3 && path.compare(path.size() - 3, 3, ".gz") == 0) {
        peer_input = (std::filesystem::temp_directory_path() / "ocular_area_bench.pdb").string();
        std::system(("gzip -dc '" + path + "' > '" + peer_input + "'").c_str());
      }
      double a20 = 0, t20 = 0, ahi = 0, thi = 0;
      if (freesasa(peer_input, 20, &a20, &t20)) {
        j["freesasa_lr20_A2"] = a20;
        j["freesasa_lr20_s"] = r6(t20);
        j["rel_diff_lr20"] = (a20 - area) / area;
        j["time_ratio"] = r6(t_exact / t20);  // target: <= 1 for ~10k atoms
      }
      const int hi = quick || c.size() > 20000 ? 200 : 1000;
      if (freesasa(peer_input, hi, &ahi, &thi)) {
        j["freesasa_lr_hi_slices"] = hi;
        j["freesasa_lr_hi_A2"] = ahi;
        j["freesasa_lr_hi_s"] = r6(thi);
        j["rel_diff_lr_hi"] = (ahi - area) / area;
      }
    }
    emit(j);
  }
  return 0;
}
