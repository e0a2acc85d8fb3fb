#include "tests/support/test_paths.h"

#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace ocular::test {

std::string source_dir() { return OCULAR_SOURCE_DIR; }
std::string scenes_dir() { return source_dir() + "/scenes"; }
std::string ocular_binary() { return OCULAR_BINARY; }

std::string make_temp_dir(const std::string& tag) {
  static std::atomic<int> counter{0};
  auto base = std::filesystem::temp_directory_path() /
              ("ocular_test_" + tag + "_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
  std::filesystem::remove_all(base);
  std::filesystem::create_directories(base);
  return base.string();
}

std::string shared_data_dir() {
  std::filesystem::path p = std::filesystem::path(source_dir()) / ".." / "shared" / "data";
  return std::filesystem::is_directory(p) ? std::filesystem::canonical(p).string() : std::string();
}

static std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

namespace {

CommandResult run_command(const std::string& prefix, const std::string& args, const std::string& cwd) {
  std::string dir = make_temp_dir("cmd");
  std::string out = dir + "/stdout", err = dir + "/stderr";
  std::string cmd;
  if (!cwd.empty()) cmd = "cd '" + cwd + "' && ";
  cmd += prefix + "'" + ocular_binary() + "' " + args + " >'" + out + "' 2>'" + err + "' </dev/null";
  int status = std::system(cmd.c_str());
  CommandResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  r.out = slurp(out);
  r.err = slurp(err);
  std::filesystem::remove_all(dir);
  return r;
}

}  // namespace

CommandResult run_ocular(const std::string& args, const std::string& cwd) { return run_command("", args, cwd); }

CommandResult run_ocular_with_timeout(const std::string& args, const std::string& cwd, int seconds) {
  return run_command("timeout " + std::to_string(seconds) + " ", args, cwd);
}

bool file_exists(const std::string& path) { return std::filesystem::exists(path); }

void write_file(const std::string& path, const std::string& text) {
  std::ofstream o(path, std::ios::binary);
  if (!o) throw std::runtime_error("cannot write " + path);
  o << text;
}

}  // namespace ocular::test
