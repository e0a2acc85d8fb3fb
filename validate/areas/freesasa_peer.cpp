#include "common/base/interrupt_cleanup.h"
#include "common/base/temporary_folder.h"
#include "validate/areas/freesasa_peer.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "common/base/error.h"

namespace ocular::validate {

namespace {

using Json = nlohmann::json;
using Clock = std::chrono::steady_clock;

bool have_freesasa() { return run_shell_command("command -v freesasa >/dev/null 2>&1") == 0; }

// The atoms as a PDB file FreeSASA reads with --radius-from-occupancy.
void write_peer_pdb(const std::string& path, const std::vector<Vec3d>& c, const std::vector<double>& r,
                    const std::vector<std::string>& element) {
  std::ofstream out(path);
  for (size_t i = 0; i < c.size(); ++i) {
    char line[96];
    std::snprintf(line, sizeof line, "ATOM  %5d  X   UNK A%4d    %8.3f%8.3f%8.3f%6.2f%6.2f          %2s\n",
                  int(i % 100000), int(i % 10000), c[i].x, c[i].y, c[i].z, r[i], 0.0, element[i].c_str());
    out << line;
  }
  out << "END\n";
  if (!out) throw InputError(path + ": cannot write the FreeSASA input");
}

}  // namespace

Json freesasa_area(const std::vector<Vec3d>& c, const std::vector<double>& r_rounded,
                   const std::vector<std::string>& el, double probe, int slices, std::string* note) {
  if (!have_freesasa()) {
    *note = "freesasa is not installed (Debian package freesasa)";
    return nullptr;
  }
  const TemporaryFolder scratch("ocular-freesasa");
  const std::string& dir = scratch.path();
  const std::string pdb = dir + "/atoms.pdb", json = dir + "/out.json";
  write_peer_pdb(pdb, c, r_rounded, el);
  // FreeSASA 2.1.2 refuses --probe-radius=0 ("probe radius must be 0 or larger"): the
  // van der Waals surface gets a probe of 1e-6 A, which changes its area by ~1e-6 relative.
  probe = std::max(probe, 1e-6);
  char cmd[1024];
  std::snprintf(cmd, sizeof cmd,
                "freesasa --lee-richards --resolution=%d --probe-radius=%.6f --radius-from-occupancy --hetatm "
                "--hydrogen --format=json --depth=structure --output='%s' '%s' >/dev/null 2>&1",
                slices, probe, json.c_str(), pdb.c_str());
  const auto t0 = Clock::now();
  const int rc = run_shell_command(cmd);
  const double t = std::chrono::duration<double>(Clock::now() - t0).count();
  Json out = nullptr;
  if (rc == 0) {
    try {
      std::ifstream in(json);
      const Json j = Json::parse(std::string(std::istreambuf_iterator<char>(in), {}));
      out = {{"name", "freesasa"}, {"method", "lee-richards"}, {"slices", slices},
             {"area_A2", j.at("results").at(0).at("structure").at(0).at("area").at("total").get<double>()},
             {"probe_A", probe}, {"time_s", t}};
    } catch (const std::exception& e) {
      *note = std::string("cannot read FreeSASA's output: ") + e.what();
    }
  } else {
    *note = "freesasa failed (exit " + std::to_string(rc) + ")";
  }
  return out;
}

}  // namespace ocular::validate
