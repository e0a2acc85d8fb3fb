// FreeSASA (Debian `freesasa`) as an external peer: on the same atoms (its defaults: no
// HETATM, no hydrogens) with the same radii (ProtOr) and probe (1.4 A), its Lee-Richards
// area must converge toward our exact SAS as the slices get finer. Also checks our ProtOr
// table entry by entry against FreeSASA's shipped protor.config. Skips with a message
// where freesasa is not installed.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "common/chem/protor_radii.h"
#include "cpu_ref/exact/sphere_union_area.h"
#include "common/chem/structure_io.h"
#include "tests/support/test_paths.h"

using namespace ocular;

namespace {

bool have_freesasa() { return std::system("command -v freesasa >/dev/null 2>&1") == 0; }

// Runs freesasa with `options` on `pdb`; returns its total area and atom count.
bool run_freesasa(const std::string& pdb, const std::string& options, double* total, int* atoms) {
  std::string dir = test::make_temp_dir("freesasa");
  std::string cmd = "freesasa " + options + " --format=json --depth=structure '" + pdb + "' >'" + dir +
                    "/out.json' 2>/dev/null && freesasa " + options + " '" + pdb + "' >'" + dir + "/out.log' 2>/dev/null";
  if (std::system(cmd.c_str()) != 0) return false;
  std::ifstream js(dir + "/out.json");
  nlohmann::json j = nlohmann::json::parse(js);
  *total = j["results"][0]["structure"][0]["area"]["total"];
  std::ifstream log(dir + "/out.log");
  std::string line;
  *atoms = -1;
  while (std::getline(log, line))
    if (line.rfind("atoms", 0) == 0) *atoms = std::stoi(line.substr(line.find(':') + 1));
  return true;
}

struct Exact {
  double total = 0;
  int atoms = 0;
};

Exact exact_sas(const std::string& pdb) {
  Structure s = load_structure(pdb);
  const ProtorAtoms a = protor_atoms(s);
  std::vector<double> rr = a.radii_A;
  for (double& x : rr) x += 1.4;
  return {sphere_union_area(a.centers, rr).total_A2, int(a.centers.size())};
}

}  // namespace

TEST(FreeSasaPeer, LeeRichardsConvergesToExactSas) {
  if (!have_freesasa()) GTEST_SKIP() << "freesasa is not on PATH (Debian package `freesasa`)";
  for (const char* f : {"1crn.pdb", "1ubq.pdb"}) {
    std::string pdb = test::scenes_dir() + "/structures/" + f;
    Exact ours = exact_sas(pdb);
    double lr20 = 0, lr_fine = 0;
    int n20 = 0, n_fine = 0;
    ASSERT_TRUE(run_freesasa(pdb, "--lee-richards --probe-radius=1.4 --radii=protor", &lr20, &n20)) << f;
    ASSERT_TRUE(run_freesasa(pdb, "--lee-richards --probe-radius=1.4 --radii=protor --resolution=400", &lr_fine, &n_fine))
        << f;
    EXPECT_EQ(n20, ours.atoms) << f << ": same atoms";
    EXPECT_EQ(n_fine, ours.atoms) << f;
    double e20 = std::fabs(lr20 - ours.total) / ours.total, efine = std::fabs(lr_fine - ours.total) / ours.total;
    std::printf("%s: exact %.4f, L&R 20 slices %.4f (rel %.2e), 400 slices %.4f (rel %.2e)\n", f, ours.total, lr20,
                e20, lr_fine, efine);
    EXPECT_LT(e20, 1e-3) << f;    // default resolution: within 0.1 %
    EXPECT_LT(efine, 1e-4) << f;  // fine slices: much closer
    EXPECT_LT(efine, e20) << f;   // and converging
  }
}

TEST(FreeSasaPeer, ProtOrTableMatchesFreeSasaConfig) {
  const std::string path = "/usr/share/freesasa/protor.config";
  std::ifstream in(path);
  if (!in) GTEST_SKIP() << path << " not found (Debian package `freesasa`)";
  std::map<std::string, double> class_radius;
  std::string line, section;
  int entries = 0;
  while (std::getline(in, line)) {
    size_t h = line.find('#');
    if (h != std::string::npos) line.erase(h);
    std::istringstream f(line);
    std::vector<std::string> w;
    std::string x;
    while (f >> x) w.push_back(x);
    if (w.empty()) continue;
    if (w[0] == "types:" || w[0] == "atoms:" || w[0] == "name:") {
      section = w[0];
      continue;
    }
    if (section == "types:" && w.size() >= 2) class_radius[w[0]] = std::stod(w[1]);
    if (section == "atoms:" && w.size() >= 3) {
      ++entries;
      EXPECT_EQ(protor_class(w[0], w[1]), w[2]) << w[0] << " " << w[1];
      std::optional<double> r = protor_radius(w[0], w[1]);
      ASSERT_TRUE(r.has_value()) << w[0] << " " << w[1];
      EXPECT_EQ(*r, class_radius.at(w[2])) << w[0] << " " << w[1];
    }
  }
  EXPECT_GT(entries, 400);
}
