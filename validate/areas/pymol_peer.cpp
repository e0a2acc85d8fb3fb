#include "common/base/interrupt_cleanup.h"
#include "common/base/temporary_folder.h"
#include "validate/areas/pymol_peer.h"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>

#include <nlohmann/json.hpp>

#include "validate/areas/embedded_scripts.h"

namespace ocular::validate {

namespace {

bool runs(const std::string& cmd) { return run_shell_command(cmd + " >/dev/null 2>&1") == 0; }

}  // namespace

std::string pymol_python() {
  static const std::string found = [] {
    for (const char* py : {"/usr/bin/python3", "python3"})
      if (runs(std::string(py) + " -c 'import pymol.cmd'")) return std::string(py);
    return std::string();
  }();
  return found;
}

PymolSesResult pymol_ses_area(const std::vector<Vec3d>& c, const std::vector<double>& r,
                              const std::vector<std::string>& el, double probe, int quality) {
  PymolSesResult res;
  res.quality = quality;
  const std::string py = pymol_python();
  if (py.empty()) {
    res.note = "PyMOL is not installed (Debian package pymol)";
    return res;
  }
  const std::string* script = script_source("pymol_ses.py");
  if (!script) {
    res.note = "pymol_ses.py is not embedded";
    return res;
  }
  namespace fs = std::filesystem;
  const TemporaryFolder scratch("ocular-pymol");
  const fs::path dir = scratch.path();
  const std::string pdb = (dir / "atoms.pdb").string(), radii = (dir / "radii.txt").string(),
                    spy = (dir / "pymol_ses.py").string(), out = (dir / "out.json").string();
  {
    std::ofstream p(pdb), q(radii), s(spy);
    for (size_t i = 0; i < c.size(); ++i) {
      char line[96];
      const std::string e = i < el.size() ? el[i] : "C";
      std::snprintf(line, sizeof line, "ATOM  %5d %-4s UNK A%4d    %8.3f%8.3f%8.3f  1.00  0.00          %2s\n",
                    int(i % 100000), e.c_str(), int(i / 10 % 10000), c[i].x, c[i].y, c[i].z, e.c_str());
      p << line;
      q << r[i] << "\n";
    }
    p << "END\n";
    s << *script;
    if (!p || !q || !s) {
      res.note = "cannot write PyMOL's input in " + dir.string();
      return res;
    }
  }
  char cmd[2048];
  std::snprintf(cmd, sizeof cmd, "%s '%s' '%s' '%s' %.9g %d > '%s' 2>/dev/null", py.c_str(), spy.c_str(), pdb.c_str(),
                radii.c_str(), probe, quality, out.c_str());
  const int rc = run_shell_command(cmd);
  try {
    std::ifstream in(out);
    const std::string text(std::istreambuf_iterator<char>(in), {});
    const size_t brace = text.rfind("\n{");
    const nlohmann::json j = nlohmann::json::parse(brace == std::string::npos ? text : text.substr(brace + 1));
    if (j.contains("error")) {
      res.note = "PyMOL: " + j["error"].get<std::string>();
    } else if (rc != 0) {
      res.note = "PyMOL failed (exit " + std::to_string(rc) + ")";
    } else {
      res.mesh_area_A2 = j.at("mesh_area_A2").get<double>();
      res.mesh_triangles = j.at("mesh_triangles").get<size_t>();
      res.mesh_time_s = j.at("mesh_time_s").get<double>();
      res.dots_area_A2 = j.at("dots_area_A2").get<double>();
      res.dots_time_s = j.at("dots_time_s").get<double>();
      res.version = j.at("pymol_version").get<std::string>();
      res.ok = true;
    }
  } catch (const std::exception& e) {
    res.note = std::string("cannot read PyMOL's output (exit ") + std::to_string(rc) + "): " + e.what();
  }
  return res;
}

}  // namespace ocular::validate
