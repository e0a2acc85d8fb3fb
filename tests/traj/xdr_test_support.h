// Shared by the XTC and TRR reader tests: scratch folders, byte files, a minimal XDR
// writer, Debian's python3 for the MDAnalysis/mdtraj oracles, and the mutation check (the
// fuzzer's, in small: each damaged copy reads or fails with a one-line InputError).
#pragma once
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "common/base/error.h"
#include "common/traj/trajectory.h"
#include "tests/support/test_paths.h"

namespace ocular::xdr_test {

// A fresh temporary folder, removed when the test program ends.
inline std::string scratch_dir(const std::string& tag) {
  struct Folders {
    std::vector<std::string> paths;
    ~Folders() {
      for (const std::string& p : paths) {
        std::error_code ec;
        std::filesystem::remove_all(p, ec);
      }
    }
  };
  static Folders folders;
  folders.paths.push_back(test::make_temp_dir(tag));
  return folders.paths.back();
}

inline std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline void write_bytes(const std::string& path, const std::string& bytes) {
  // A new file each time: rewriting one in place makes ext4 flush it to disk on close.
  std::filesystem::remove(path);
  std::ofstream out(path, std::ios::binary);
  out.write(bytes.data(), std::streamsize(bytes.size()));
}

inline std::string sample_xtc() { return test::scenes_dir() + "/trajectories/sampletrajectory.xtc"; }

// A minimal XDR (big-endian) writer for the hand-made files.
struct XdrOut {
  std::string bytes;
  void i32(int32_t v) {
    const uint32_t u = uint32_t(v);
    for (int s = 24; s >= 0; s -= 8) bytes.push_back(char((u >> s) & 0xff));
  }
  void f32(float f) {
    uint32_t u;
    std::memcpy(&u, &f, 4);
    i32(int32_t(u));
  }
  void f64(double d) {
    uint64_t u;
    std::memcpy(&u, &d, 8);
    i32(int32_t(uint32_t(u >> 32)));
    i32(int32_t(uint32_t(u)));
  }
  void real(double v, bool dbl) {  // TRR: the file's precision
    if (dbl) f64(v);
    else f32(float(v));
  }
};

inline std::string python() {
  if (const char* p = std::getenv("OCULAR_PYTHON")) return p;
  // Debian's python3 has python3-mdanalysis and python3-mdtraj; a python3 earlier on PATH
  // (pyenv, a venv) may not.
  if (std::filesystem::exists("/usr/bin/python3")) return "/usr/bin/python3";
  return "python3";
}

// Whether `module` imports in python(); remembered.
inline bool have_module(const std::string& module) {
  static std::map<std::string, bool> known;
  auto it = known.find(module);
  if (it != known.end()) return it->second;
  const std::string cmd = "'" + python() + "' -c 'import " + module + "' >/dev/null 2>&1";
  return known[module] = std::system(cmd.c_str()) == 0;
}

// Runs `script` (written once to a scratch folder) with `args`; "" on success, else its output.
inline std::string run_python_script(const std::string& tag, const char* script, const std::string& args) {
  static std::map<std::string, std::string> written;
  std::string& path = written[tag];
  if (path.empty()) {
    path = scratch_dir(tag) + "/oracle.py";
    write_bytes(path, script);
  }
  const std::string log = scratch_dir(tag + "_log") + "/log";
  const std::string cmd = "'" + python() + "' '" + path + "' " + args + " >'" + log + "' 2>&1";
  if (std::system(cmd.c_str()) == 0) return "";
  const std::string out = read_bytes(log);
  return out.empty() ? "failed" : out;
}

#define SKIP_WITHOUT(module)                                                                                     \
  do {                                                                                                           \
    if (!::ocular::xdr_test::have_module(module))                                                                \
      GTEST_SKIP() << ::ocular::xdr_test::python() << " cannot import " module " (not installed?)";             \
  } while (0)

// The one-line InputError (starting with the path) that opening `path` with `open` and
// reading every frame throws; a test failure if none is thrown.
inline std::string expect_input_error(const std::function<std::unique_ptr<TrajectoryReader>(const std::string&)>& open,
                                      const std::string& path, bool read_frames) {
  try {
    auto r = open(path);
    TrajectoryFrame f;
    if (read_frames)
      for (size_t k = 0; k < r->frame_count(); ++k) r->read_frame(k, &f);
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_EQ(m.find('\n'), std::string::npos) << m;
    EXPECT_EQ(m.rfind(path + ": ", 0), 0u) << m;
    return m;
  }
  ADD_FAILURE() << path << ": no InputError";
  return "";
}

// `trials` damaged copies of `bytes` (1 to `max_edits` random byte changes, bit flips,
// cuts and insertions each), written to `path` and read through `open`: every frame reads
// with finite coordinates within 1e7 A, or fails with a one-line InputError.
inline void check_mutations(const std::string& bytes, const std::string& path,
                            const std::function<std::unique_ptr<TrajectoryReader>(const std::string&)>& open,
                            unsigned seed, int trials, int max_edits) {
  std::mt19937 rng(seed);
  int opened = 0, failed = 0;
  for (int t = 0; t < trials; ++t) {
    std::string b = bytes;
    const int edits = 1 + int(rng() % unsigned(max_edits));
    for (int e = 0; e < edits; ++e) {
      const size_t at = rng() % b.size();
      switch (rng() % 4) {
        case 0: b[at] = char(rng()); break;
        case 1: b[at] = char(b[at] ^ (1 << (rng() % 8))); break;
        case 2: b.resize(at); break;
        default: b.insert(at, 1 + rng() % 8, char(rng())); break;
      }
      if (b.empty()) b = "x";
    }
    write_bytes(path, b);
    try {
      auto r = open(path);
      TrajectoryFrame f;
      for (size_t k = 0; k < r->frame_count(); ++k) {
        try {
          r->read_frame(k, &f);
          for (const Vec3d& p : f.position_A)
            ASSERT_TRUE(is_finite(p) && std::fabs(p.x) <= 1e7 && std::fabs(p.y) <= 1e7 && std::fabs(p.z) <= 1e7);
        } catch (const InputError& e) {
          ASSERT_EQ(std::string(e.what()).find('\n'), std::string::npos);
          ++failed;
        }
      }
      ++opened;
    } catch (const InputError& e) {
      ASSERT_EQ(std::string(e.what()).find('\n'), std::string::npos);
      ++failed;
    }
  }
  std::printf("[ mutated  ] %d opened, %d InputErrors\n", opened, failed);
}

}  // namespace ocular::xdr_test
