#include "common/base/interrupt_cleanup.h"

#include <pthread.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <set>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <map>
#include <mutex>
#include <thread>

namespace ocular {

namespace {

std::mutex& registry_mutex() {
  static std::mutex m;
  return m;
}

std::map<uint64_t, std::string>& registry() {
  static std::map<uint64_t, std::string> r;
  return r;
}

uint64_t next_token = 1;

std::set<pid_t>& children() {
  static std::set<pid_t> c;
  return c;
}

void watch(sigset_t set, std::string program) {
  int sig = 0;
  if (sigwait(&set, &sig) != 0) return;
  // Held until _exit: no temporary can be registered (hence created) after this point.
  registry_mutex().lock();
  for (pid_t child : children()) ::kill(child, SIGTERM);
  size_t removed = 0;
  for (const auto& kv : registry()) {
    std::error_code ec;
    if (std::filesystem::remove_all(kv.second, ec) > 0) ++removed;
  }
  std::fprintf(stderr, "%s: interrupted by %s%s\n", program.c_str(), sig == SIGINT ? "SIGINT" : sig == SIGTERM ? "SIGTERM" : "SIGHUP",
               removed ? (", removed " + std::to_string(removed) + " unfinished output" + (removed == 1 ? "" : "s")).c_str()
                       : "");
  std::fflush(stderr);
  ::_exit(128 + sig);
}

}  // namespace

void install_interrupt_cleanup(const char* program_name) {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  sigaddset(&set, SIGHUP);
  // Inherited by every thread started later (TBB, OpenCL, OpenImageIO workers).
  pthread_sigmask(SIG_BLOCK, &set, nullptr);
  std::thread(watch, set, std::string(program_name)).detach();
}

uint64_t register_temporary(const std::string& path) {
  std::lock_guard<std::mutex> lock(registry_mutex());
  const uint64_t token = next_token++;
  registry()[token] = path;
  return token;
}

void unregister_temporary(uint64_t token) {
  std::lock_guard<std::mutex> lock(registry_mutex());
  registry().erase(token);
}

}  // namespace ocular

extern "C" char** environ;

namespace ocular {

int run_shell_command(const std::string& command) {
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  sigset_t none, dflt;
  sigemptyset(&none);
  sigemptyset(&dflt);
  for (int sig : {SIGINT, SIGTERM, SIGHUP}) sigaddset(&dflt, sig);
  posix_spawnattr_setsigmask(&attr, &none);
  posix_spawnattr_setsigdefault(&attr, &dflt);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF);
  const char* argv[] = {"sh", "-c", command.c_str(), nullptr};
  pid_t pid = -1;
  int rc;
  {
    std::lock_guard<std::mutex> lock(registry_mutex());
    rc = posix_spawn(&pid, "/bin/sh", nullptr, &attr, const_cast<char**>(argv), environ);
    if (rc == 0) children().insert(pid);
  }
  posix_spawnattr_destroy(&attr);
  if (rc != 0) return -1;
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  std::lock_guard<std::mutex> lock(registry_mutex());
  children().erase(pid);
  return status;
}

}  // namespace ocular
