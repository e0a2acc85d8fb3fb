// Whole-process cost of `ocular` commands, next to FreeSASA in the same run: what a shell
// loop or a per-frame script pays (issue 14: start-up). Each command runs `--runs` times
// (fork + exec, output to /dev/null); the median CPU time (user + system of the child,
// getrusage RUSAGE_CHILDREN deltas via wait4) and the median peak RSS are printed as one
// JSON line per command:
//   {"bench":"startup","command":"help","cpu_s_median":...,"wall_s_median":...,"max_rss_mib_median":...,"runs":N}
// then one line per target with "pass": `ocular --help` <= 20 ms CPU and <= 20 MiB;
// `ocular area FILE` (exact SAS, FreeSASA's defaults) at most FreeSASA's CPU on the same
// FILE (default 1TII, 5.5k atoms; --structure to change). Exit 0 even when a target is
// missed (a benchmark reports; it does not gate).
//   ocular_startup_bench [--runs N] [--structure FILE] [--ocular PATH]
#include <sys/resource.h>
#include <sys/time.h>
#include <sys/wait.h>
#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

namespace {

struct Run {
  double cpu_s = 0, wall_s = 0, rss_mib = 0;
  int status = -1;
};

Run run_once(const std::vector<std::string>& argv) {
  Run r;
  const auto t0 = std::chrono::steady_clock::now();
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int null = ::open("/dev/null", O_WRONLY);
    ::dup2(null, 1);
    ::dup2(null, 2);
    std::vector<char*> args;
    for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    ::execvp(args[0], args.data());
    ::_exit(127);
  }
  int status = 0;
  struct rusage ru {};
  ::wait4(pid, &status, 0, &ru);
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.cpu_s = double(ru.ru_utime.tv_sec + ru.ru_stime.tv_sec) + 1e-6 * double(ru.ru_utime.tv_usec + ru.ru_stime.tv_usec);
  r.rss_mib = double(ru.ru_maxrss) / 1024.0;  // KiB on Linux
  r.status = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return r;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0 : v[v.size() / 2];
}

struct Result {
  double cpu = 0, wall = 0, rss = 0;
  bool ok = false;
};

Result measure(const char* name, const std::vector<std::string>& argv, int runs) {
  std::vector<double> cpu, wall, rss;
  bool ok = true;
  run_once(argv);  // warm the page cache
  for (int i = 0; i < runs; ++i) {
    const Run r = run_once(argv);
    ok = ok && r.status == 0;
    cpu.push_back(r.cpu_s), wall.push_back(r.wall_s), rss.push_back(r.rss_mib);
  }
  Result res{median(cpu), median(wall), median(rss), ok};
  std::string cmd;
  for (const std::string& a : argv) cmd += (cmd.empty() ? "" : " ") + a;
  std::printf("{\"bench\":\"startup\",\"command\":\"%s\",\"argv\":\"%s\",\"cpu_s_median\":%.4f,\"wall_s_median\":%.4f,"
              "\"max_rss_mib_median\":%.1f,\"runs\":%d,\"exit_ok\":%s}\n",
              name, cmd.c_str(), res.cpu, res.wall, res.rss, runs, ok ? "true" : "false");
  return res;
}

void target(const char* what, double value, double limit, const char* unit) {
  std::printf("{\"bench\":\"startup\",\"target\":\"%s\",\"value\":%.4f,\"limit\":%.4f,\"unit\":\"%s\",\"pass\":%s}\n", what,
              value, limit, unit, value <= limit ? "true" : "false");
}

bool on_path(const char* exe) {
  const std::string cmd = std::string("command -v ") + exe + " > /dev/null 2>&1";
  return std::system(cmd.c_str()) == 0;
}

}  // namespace

int main(int argc, char** argv) {
  int runs = 9;
  std::string structure = std::string(OCULAR_SOURCE_DIR) + "/scenes/structures/1tii.pdb";
  std::string ocular = OCULAR_BINARY;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--runs" && i + 1 < argc) runs = std::max(1, std::atoi(argv[++i]));
    else if (a == "--structure" && i + 1 < argc) structure = argv[++i];
    else if (a == "--ocular" && i + 1 < argc) ocular = argv[++i];
    else {
      std::fprintf(stderr, "usage: %s [--runs N] [--structure FILE] [--ocular PATH]\n", argv[0]);
      return 2;
    }
  }
  const Result help = measure("help", {ocular, "--help"}, runs);
  measure("version", {ocular, "--version"}, runs);
  measure("render --help", {ocular, "render", "--help"}, runs);
  measure("info", {ocular, "info", structure}, runs);
  const Result area = measure("area", {ocular, "area", structure}, runs);
  measure("area --threads 1", {ocular, "area", structure, "--threads", "1"}, runs);
  target("ocular --help cpu", help.cpu, 0.020, "s");
  target("ocular --help max rss", help.rss, 20.0, "MiB");
  if (on_path("freesasa")) {
    const Result fs = measure("freesasa", {"freesasa", structure}, runs);
    target("ocular area cpu vs freesasa cpu", area.cpu, fs.cpu, "s");
  } else {
    std::printf("{\"bench\":\"startup\",\"command\":\"freesasa\",\"skipped\":\"freesasa is not installed\"}\n");
  }
  return 0;
}
