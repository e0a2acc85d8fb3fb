// SIGINT/SIGTERM while outputs are unfinished: the temporaries (created before the work
// starts) and a report folder the run made are removed, and the exit code is 128 + the
// signal, as a shell reports it.
#include <gtest/gtest.h>
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "tests/support/test_paths.h"

extern "C" char** environ;

namespace ocular::test {
namespace {

namespace fs = std::filesystem;

pid_t spawn_ocular(const std::vector<std::string>& args) {
  std::vector<std::string> all = {ocular_binary()};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&fa, 2, "/dev/null", O_WRONLY, 0);
  pid_t pid = -1;
  EXPECT_EQ(posix_spawn(&pid, argv[0], &fa, nullptr, argv.data(), environ), 0);
  posix_spawn_file_actions_destroy(&fa);
  return pid;
}

// Waits until `ready()` holds (at most 60 s).
template <typename Ready>
bool wait_for(Ready ready) {
  const auto t0 = std::chrono::steady_clock::now();
  while (!ready()) {
    if (std::chrono::steady_clock::now() - t0 > std::chrono::seconds(60)) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return true;
}

int exit_code(pid_t pid) {
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

size_t entries(const std::string& dir) {
  size_t n = 0;
  for (const auto& e : fs::directory_iterator(dir)) n += e.path().empty() ? 0 : 1;
  return n;
}

TEST(CliSignals, InterruptedRenderLeavesNothingAndExits128PlusTheSignal) {
  for (const auto& [sig, code] : {std::pair{SIGINT, 130}, std::pair{SIGTERM, 143}}) {
    const std::string dir = make_temp_dir("signals");
    const pid_t pid = spawn_ocular({"render", "--size", "2000x2000", "--spp", "64", "-q", "-o", dir + "/a.exr"});
    // The temporaries exist from the start of the render (before: they appeared only
    // while writing, and a signal then left them behind).
    ASSERT_TRUE(wait_for([&] { return entries(dir) == 2; })) << "no temporaries appeared";
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    kill(pid, sig);
    EXPECT_EQ(exit_code(pid), code);
    EXPECT_EQ(entries(dir), 0u) << "left behind in " << dir;
    fs::remove_all(dir);
  }
}

TEST(CliSignals, InterruptedValidateRemovesTheReportFolderItMade) {
  const std::string dir = make_temp_dir("signals_validate");
  const std::string report = dir + "/report";
  const pid_t pid = spawn_ocular({"validate", scenes_dir() + "/crambin_spacefill.json", "--report", report,
                                  "--scale", "2", "--max-spp", "4096", "--target-error", "0.0001", "--quiet"});
  ASSERT_TRUE(wait_for([&] { return fs::exists(report); }));
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  kill(pid, SIGINT);
  EXPECT_EQ(exit_code(pid), 130);
  EXPECT_FALSE(fs::exists(report));
  EXPECT_EQ(entries(dir), 0u);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace ocular::test
