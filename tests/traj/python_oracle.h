// Running Python oracles (MDAnalysis, mdtraj) from the trajectory tests: a script is
// written to a temporary folder and run with the first python3 that imports the module;
// tests skip (GTEST_SKIP) where none does.
#pragma once
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "tests/support/test_paths.h"

namespace ocular::test {

// A python3 that imports `module` (the one on PATH, else Debian's), or "".
inline std::string python_with(const std::string& module) {
  static std::map<std::string, std::string> cache;
  auto it = cache.find(module);
  if (it != cache.end()) return it->second;
  std::string found;
  for (const char* py : {"python3", "/usr/bin/python3"}) {
    const std::string cmd = std::string(py) + " -c 'import " + module + "' >/dev/null 2>&1";
    const int status = std::system(cmd.c_str());
    if (status != -1 && WIFEXITED(status) && WEXITSTATUS(status) == 0) {
      found = py;
      break;
    }
  }
  return cache[module] = found;
}

inline std::string read_whole_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

struct PythonRun {
  int exit_code = -1;
  std::string err;  // stderr, for failure messages
};

// Runs `script` with `python` and arguments `args` (already quoted), in `dir`.
inline PythonRun run_python(const std::string& python, const std::string& script, const std::string& args,
                            const std::string& dir) {
  const std::string script_path = dir + "/oracle.py";
  write_file(script_path, script);
  const std::string err = dir + "/oracle.err";
  const std::string cmd = "cd '" + dir + "' && " + python + " '" + script_path + "' " + args + " >'" + dir +
                          "/oracle.out' 2>'" + err + "' </dev/null";
  const int status = std::system(cmd.c_str());
  PythonRun r;
  r.exit_code = status != -1 && WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.err = read_whole_file(err);
  if (r.err.size() > 2000) r.err = r.err.substr(r.err.size() - 2000);
  return r;
}

// The shared data file `relative` (under ../shared/data/trajectories), or "" if absent.
inline std::string shared_trajectory_file(const std::string& relative) {
  const std::string path = std::string(OCULAR_SOURCE_DIR) + "/../shared/data/trajectories/" + relative;
  return std::filesystem::is_regular_file(path) ? path : std::string();
}

}  // namespace ocular::test
