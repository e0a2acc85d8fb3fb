// Small helpers shared by ocular_render_bench's files: clocks, CPU time, load average,
// peak RSS, JSON-line output.
#pragma once
#include "common/base/error.h"
#include "common/base/timer.h"
#include <sys/resource.h>
#include <sys/stat.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <iostream>
#include <limits>
#include <string>
#include <thread>
#include <nlohmann/json.hpp>

namespace ocular::bench {

// Reads a command line one flag at a time: `for (ArgReader args(argc, argv); args.next();)`
// then args.flag() and, for a flag that takes one, args.value() (InputError when missing).
class ArgReader {
 public:
  ArgReader(int argc, char** argv) : argc_(argc), argv_(argv) {}
  bool next() {
    if (++i_ >= argc_) return false;
    flag_ = argv_[i_];
    return true;
  }
  const std::string& flag() const { return flag_; }
  std::string value() {
    if (i_ + 1 >= argc_) throw InputError("missing value after " + flag_);
    return argv_[++i_];
  }

 private:
  int argc_;
  char** argv_;
  int i_ = 0;
  std::string flag_;
};

using json = nlohmann::ordered_json;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();


// Process-wide peak resident set so far, MB.
inline double peak_rss_MB() {
  struct rusage ru {};
  getrusage(RUSAGE_SELF, &ru);
  return double(ru.ru_maxrss) / 1024.0;  // kilobytes on Linux
}

// CPU time of this process (all threads), seconds: robust to other processes' load on
// a shared machine, unlike wall time (TBB's idle spinning counts, against Ocular).
inline double process_cpu_s() {
  struct rusage ru {};
  getrusage(RUSAGE_SELF, &ru);
  return double(ru.ru_utime.tv_sec + ru.ru_stime.tv_sec) + 1e-6 * double(ru.ru_utime.tv_usec + ru.ru_stime.tv_usec);
}

inline double loadavg_1m() {
  double l = kNaN;
  if (std::FILE* f = std::fopen("/proc/loadavg", "r")) {
    if (std::fscanf(f, "%lf", &l) != 1) l = kNaN;
    std::fclose(f);
  }
  return l;
}

inline void emit(const json& j) {
  std::cout << j.dump() << "\n";
  std::cout.flush();
}

inline bool file_exists(const std::string& p) {
  struct stat st {};
  return stat(p.c_str(), &st) == 0;
}

// A structure path as given, when it exists (or is absolute), else relative to the
// source tree `source_dir` (benchmarks run from the build folder find scenes/ there).
inline std::string resolve_source_path(const std::string& p, const std::string& source_dir) {
  if (file_exists(p) || (!p.empty() && p[0] == '/')) return p;
  const std::string alt = source_dir + "/" + p;
  return file_exists(alt) ? alt : p;
}

// The machine part of every benchmark's "meta" line: date (UTC), CPU model, hardware threads.
inline json machine_meta() {
  json m;
  m["bench"] = "meta";
  char date[32];
  std::time_t now = std::time(nullptr);
  std::strftime(date, sizeof date, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  m["date_utc"] = date;
  std::string cpu;
  std::ifstream ci("/proc/cpuinfo");
  for (std::string line; std::getline(ci, line);)
    if (line.rfind("model name", 0) == 0) {
      cpu = line.substr(line.find(':') + 2);
      break;
    }
  m["cpu"] = cpu;
  m["hardware_threads"] = std::thread::hardware_concurrency();
  return m;
}

// Rounded for readability in the JSON (NaN stays NaN -> null).
inline double r6(double x) { return std::isfinite(x) ? std::round(x * 1e6) / 1e6 : x; }

}  // namespace ocular::bench
