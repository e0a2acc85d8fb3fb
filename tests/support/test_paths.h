// Helpers shared by the tests: where the sources and the ocular binary are, and a way to
// run the CLI capturing its output and exit code.
#pragma once
#include <string>

namespace ocular::test {

std::string source_dir();            // repository root
std::string scenes_dir();            // <root>/scenes
std::string ocular_binary();         // path of the built `ocular`
// A fresh empty folder under the system temp dir, unique per call.
std::string make_temp_dir(const std::string& tag);
// The folder of shared test data (../shared/data next to the repo), or "" when absent.
std::string shared_data_dir();

struct CommandResult {
  int exit_code = -1;
  std::string out;   // stdout
  std::string err;   // stderr
};
// Runs `ocular_binary() + " " + args` through /bin/sh in `cwd` (empty: current folder).
CommandResult run_ocular(const std::string& args, const std::string& cwd = "");
// The same under `timeout`: a run longer than `seconds` is killed (exit code 124).
CommandResult run_ocular_with_timeout(const std::string& args, const std::string& cwd, int seconds = 120);

bool file_exists(const std::string& path);
void write_file(const std::string& path, const std::string& text);

}  // namespace ocular::test
