// The TRR reader (common/traj/trr_reader.h): single-precision files MDAnalysis writes from
// the sample XTC, read back against MDAnalysis and mdtraj (python3 subprocesses, skipped
// where absent); double-precision and mixed files written here by a minimal writer, whose
// values are known; frames without positions; and damaged files (truncated, natoms
// changing, bad block sizes, random and mutated bytes).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "common/base/error.h"
#include "common/traj/trr_reader.h"
#include "common/traj/xdr_reader.h"
#include "common/traj/xtc_reader.h"
#include "tests/support/test_paths.h"
#include "tests/traj/xdr_oracle_script.h"
#include "tests/traj/xdr_test_support.h"

namespace ocular {
namespace {

using xdr_test::python;
using xdr_test::read_bytes;
using xdr_test::sample_xtc;
using xdr_test::scratch_dir;
using xdr_test::write_bytes;
using xdr_test::XdrOut;



// ---- a minimal TRR writer ----


struct TrrFrame {
  int natoms = 0;
  int step = 0;
  double time_ps = 0;
  bool dbl = false;
  bool box = true, x = true, v = false, f = false;
  std::vector<double> box_nm = std::vector<double>(9, 0.0);
  std::vector<double> x_nm;  // 3 per atom (velocities and forces: made up)
};

std::string trr_frame(const TrrFrame& t) {
  XdrOut o;
  const int rb = t.dbl ? 8 : 4;
  const int block = t.natoms * 3 * rb;
  o.i32(1993);
  o.i32(13);
  o.i32(12);
  o.bytes += "GMX_trn_file";
  for (int s : {0, 0, t.box ? 9 * rb : 0, 0, 0, 0, 0, t.x ? block : 0, t.v ? block : 0, t.f ? block : 0}) o.i32(s);
  o.i32(t.natoms);
  o.i32(t.step);
  o.i32(0);  // nre
  o.real(t.time_ps, t.dbl);
  o.real(0.25, t.dbl);  // lambda
  if (t.box)
    for (double b : t.box_nm) o.real(b, t.dbl);
  if (t.x)
    for (double x : t.x_nm) o.real(x, t.dbl);
  if (t.v)
    for (int i = 0; i < 3 * t.natoms; ++i) o.real(0.5 * i, t.dbl);
  if (t.f)
    for (int i = 0; i < 3 * t.natoms; ++i) o.real(-1.5 * i, t.dbl);
  return o.bytes;
}

// natoms atoms at made-up positions (nm) that differ by frame.
TrrFrame make_frame(int natoms, int k, bool dbl) {
  TrrFrame t;
  t.natoms = natoms;
  t.step = 1000 * k;
  t.time_ps = 0.1 + 2.0 * k;
  t.dbl = dbl;
  t.box_nm = {3.1, 0, 0, 0.1, 3.2, 0, -0.2, 0.3, 3.3};
  for (int a = 0; a < natoms; ++a)
    for (int d = 0; d < 3; ++d) t.x_nm.push_back(0.123456789012 * a + 1.1 * d + 0.01 * k + (dbl ? 1e-12 : 0));
  return t;
}

// ---- the Python oracles (as in xtc_reader_test.cpp) ----

// The script: tests/traj/xdr_oracle_script.h (shared with the XTC tests).
const char* const kOracle = xdr_test::kXdrOracle;


std::string run_oracle(const std::string& args) { return xdr_test::run_python_script("trr_oracle", kOracle, args); }

// The sample XTC rewritten as TRR by MDAnalysis (box_A 0: no box), cached per box.
std::string mda_trr(double box_A) {
  static std::map<double, std::string> made;
  auto it = made.find(box_A);
  if (it != made.end()) return it->second;
  const std::string dir = scratch_dir("trr_mda");
  std::filesystem::copy_file(sample_xtc(), dir + "/sample.xtc");
  const std::string path = dir + "/sample.trr";
  const std::string err = run_oracle("xtc_to_trr '" + dir + "/sample.xtc' '" + path + "' " + std::to_string(box_A));
  EXPECT_EQ(err, "") << "MDAnalysis could not write " << path;
  return made[box_A] = err.empty() ? path : "";
}

// Every frame, atom, time, step and box of `path` against what `module` left in OUT.json
// and OUT.bin.
void compare(const std::string& module, const std::string& out, const std::string& path, double box_tolerance_A) {
  std::ifstream js(out + ".json");
  ASSERT_TRUE(bool(js)) << "no " << out << ".json";
  const nlohmann::json j = nlohmann::json::parse(js);
  const std::string bin = read_bytes(out + ".bin");
  auto r = open_trr(path);
  const size_t atoms = j["atoms"].get<size_t>();
  ASSERT_EQ(r->atom_count(), atoms);
  ASSERT_EQ(r->frame_count(), j["frames"].size());
  ASSERT_EQ(bin.size(), r->frame_count() * atoms * 3 * 8);
  const double* ref = reinterpret_cast<const double*>(bin.data());
  TrajectoryFrame f;
  double worst = 0;
  for (size_t k = 0; k < r->frame_count(); ++k) {
    r->read_frame(k, &f);
    const auto& jf = j["frames"][k];
    for (size_t a = 0; a < atoms; ++a)
      for (int d = 0; d < 3; ++d) {
        double want;
        std::memcpy(&want, ref + (k * atoms + a) * 3 + d, 8);
        const double diff = std::fabs(f.position_A[a][d] - want);
        worst = std::max(worst, diff);
        if (!(diff <= 1e-4)) FAIL() << "frame " << k << " atom " << a << ": " << f.position_A[a][d] << " vs " << want;
      }
    EXPECT_NEAR(*f.time_ps, jf["time"].get<double>(), 1e-6) << "frame " << k;
    EXPECT_EQ(*f.step, jf["step"].get<int64_t>()) << "frame " << k;
    ASSERT_EQ(f.box.has_value(), !jf["box"].is_null()) << "frame " << k;
    if (f.box) {
      const Vec3d v[3] = {f.box->a, f.box->b, f.box->c};
      for (int i = 0; i < 9; ++i)
        EXPECT_NEAR(v[i / 3][i % 3], jf["box"][i].get<double>(), box_tolerance_A) << "frame " << k << " box " << i;
    }
  }
  std::printf("[ oracle   ] %s vs %s: %zu frames x %zu atoms, worst |d| = %.3g A\n", path.c_str(), module.c_str(),
              r->frame_count(), atoms, worst);
}

// `path` against each of `modules` ("mda", "mdtraj") that imports (xdr_test::read_with_oracles).
// The box tolerance: MDAnalysis' box goes through lengths and angles (1e-3 A), mdtraj's does not.
void compare_with_oracles(const std::string& path, const std::vector<std::string>& modules) {
  std::string dir;
  for (const std::string& m : xdr_test::read_with_oracles(path, modules, "trr_oracle_read", &dir)) compare(m, dir + "/" + m, path, m == "mda" ? 1e-3 : 1e-4);
}

std::string expect_input_error(const std::string& path, bool read_frames = true) {
  return xdr_test::expect_input_error(open_trr, path, read_frames);
}

// ---- MDAnalysis' files ----

TEST(TrrReader, MDAnalysisWrittenMatchesMDAnalysisAndMdtraj) {
  SKIP_WITHOUT("MDAnalysis");
  const std::string path = mda_trr(30.0);
  ASSERT_FALSE(path.empty());
  compare_with_oracles(path, {"mda", "mdtraj"});
  auto r = open_trr(path);
  EXPECT_STREQ(r->format(), "trr");
  EXPECT_EQ(r->atom_count(), 115u);
  EXPECT_EQ(r->frame_count(), 10u);
  EXPECT_EQ(r->warning(), "");
  // The positions are the XTC's.
  auto x = open_xtc(sample_xtc());
  TrajectoryFrame a, b;
  for (size_t k = 0; k < 10; ++k) {
    r->read_frame(k, &a);
    x->read_frame(k, &b);
    for (size_t i = 0; i < 115; ++i) ASSERT_LE(length(a.position_A[i] - b.position_A[i]), 1e-4) << k << " " << i;
    EXPECT_EQ(*a.time_ps, *b.time_ps);
  }
}

TEST(TrrReader, MDAnalysisWrittenWithoutBox) {
  SKIP_WITHOUT("MDAnalysis");
  const std::string path = mda_trr(0.0);
  ASSERT_FALSE(path.empty());
  compare_with_oracles(path, {"mda"});
  TrajectoryFrame f;
  open_trr(path)->read_frame(3, &f);
  EXPECT_FALSE(f.box.has_value());
}

// ---- files written here ----

TEST(TrrReader, DoublePrecisionValuesReadBack) {
  const std::string path = scratch_dir("trr_double") + "/double.trr";
  std::string bytes;
  std::vector<TrrFrame> frames;
  for (int k = 0; k < 4; ++k) {
    frames.push_back(make_frame(6, k, true));
    frames.back().v = k % 2 == 0;
    frames.back().f = k == 3;
    bytes += trr_frame(frames.back());
  }
  write_bytes(path, bytes);
  auto r = open_trr(path);
  ASSERT_EQ(r->atom_count(), 6u);
  ASSERT_EQ(r->frame_count(), 4u);
  EXPECT_EQ(r->warning(), "");
  TrajectoryFrame f;
  for (size_t k = 0; k < 4; ++k) {
    r->read_frame(k, &f);
    for (int a = 0; a < 6; ++a)
      for (int d = 0; d < 3; ++d) EXPECT_EQ(f.position_A[a][d], frames[k].x_nm[3 * a + d] * 10.0);  // exact: doubles
    EXPECT_EQ(*f.time_ps, frames[k].time_ps);
    EXPECT_EQ(*f.step, frames[k].step);
    ASSERT_TRUE(f.box.has_value());
    EXPECT_EQ(f.box->a.x, 31.0);
    EXPECT_EQ(f.box->b.x, 0.1 * 10.0);
    EXPECT_EQ(f.box->c.z, 3.3 * 10.0);
  }
  compare_with_oracles(path, {"mda", "mdtraj"});
}

TEST(TrrReader, SingleAndDoubleFramesMixed) {
  const std::string path = scratch_dir("trr_mixed") + "/mixed.trr";
  const TrrFrame a = make_frame(3, 0, false), b = make_frame(3, 1, true);
  write_bytes(path, trr_frame(a) + trr_frame(b) + trr_frame(a));
  auto r = open_trr(path);
  ASSERT_EQ(r->frame_count(), 3u);
  TrajectoryFrame f;
  r->read_frame(1, &f);
  EXPECT_EQ(f.position_A[2].z, b.x_nm[8] * 10.0);
  r->read_frame(2, &f);
  EXPECT_EQ(f.position_A[2].z, double(float(a.x_nm[8])) * 10.0);
}

TEST(TrrReader, FramesWithoutPositionsAreSkippedWithAWarning) {
  const std::string path = scratch_dir("trr_nox") + "/nox.trr";
  TrrFrame f0 = make_frame(5, 0, false), f1 = make_frame(5, 1, false), f2 = make_frame(5, 2, false),
           f3 = make_frame(5, 3, false);
  f1.x = false;
  f1.v = true;
  f3.x = false;
  f3.f = true;
  f3.box = false;
  write_bytes(path, trr_frame(f0) + trr_frame(f1) + trr_frame(f2) + trr_frame(f3));
  auto r = open_trr(path);
  ASSERT_EQ(r->frame_count(), 2u);
  EXPECT_NE(r->warning().find("2 of 4 frames have no positions"), std::string::npos) << r->warning();
  TrajectoryFrame f;
  r->read_frame(1, &f);
  EXPECT_EQ(*f.step, 2000);
  EXPECT_EQ(f.position_A[4].x, double(float(f2.x_nm[12])) * 10.0);
  // None with positions: an error.
  write_bytes(path, trr_frame(f1) + trr_frame(f3));
  EXPECT_NE(expect_input_error(path).find("no frame has positions"), std::string::npos);
}

TEST(TrrReader, NonFinitePositionIsAnErrorOnRead) {
  const std::string path = scratch_dir("trr_nan") + "/nan.trr";
  TrrFrame bad = make_frame(4, 1, false);
  bad.x_nm[7] = NAN;
  const std::string first = trr_frame(make_frame(4, 0, false));
  write_bytes(path, first + trr_frame(bad));
  auto r = open_trr(path);
  ASSERT_EQ(r->frame_count(), 2u);
  TrajectoryFrame f;
  r->read_frame(0, &f);
  try {
    r->read_frame(1, &f);
    FAIL() << "no error";
  } catch (const InputError& e) {
    // frame 1's x block starts after its 84-byte header and 36-byte box; atom 2 is 24 bytes on
    const size_t at = first.size() + 84 + 36 + 24;
    EXPECT_NE(std::string(e.what()).find(path + ": frame 1 at byte " + std::to_string(at) + ": atom 2"),
              std::string::npos)
        << e.what();
  }
}

// ---- damaged files ----

TEST(TrrReader, Truncated) {
  std::string bytes;
  std::vector<size_t> off;
  for (int k = 0; k < 8; ++k) {
    off.push_back(bytes.size());
    TrrFrame t = make_frame(20, k, false);
    t.v = true;
    bytes += trr_frame(t);
  }
  off.push_back(bytes.size());
  const std::string path = scratch_dir("trr_trunc") + "/cut.trr";
  const size_t cut = (off[5] + off[6]) / 2;
  write_bytes(path, bytes.substr(0, cut));
  auto r = open_trr(path);
  EXPECT_EQ(r->frame_count(), 5u);
  EXPECT_NE(r->warning().find("truncated at byte " + std::to_string(cut) + " after 5 complete frames"),
            std::string::npos)
      << r->warning();
  // Cut inside the velocities of frame 5: its positions are there, but the frame is incomplete.
  write_bytes(path, bytes.substr(0, off[6] - 10));
  EXPECT_EQ(open_trr(path)->frame_count(), 5u);
  for (size_t c : {size_t(3), size_t(50), off[1] - 1}) {
    write_bytes(path, bytes.substr(0, c));
    EXPECT_NE(expect_input_error(path).find("frame 0"), std::string::npos);
  }
}

TEST(TrrReader, NatomsMustNotChange) {
  const std::string path = scratch_dir("trr_natoms") + "/mixed.trr";
  const std::string a = trr_frame(make_frame(4, 0, false)), b = trr_frame(make_frame(5, 1, false));
  write_bytes(path, a + a + b);
  const std::string m = expect_input_error(path, false);
  EXPECT_NE(m.find("frame 2 at byte " + std::to_string(2 * a.size() + 64)), std::string::npos) << m;
  EXPECT_NE(m.find("natoms 5 differs from frame 0's 4"), std::string::npos) << m;
}

TEST(TrrReader, BadBlockSizes) {
  const std::string dir = scratch_dir("trr_sizes");
  const std::string good = trr_frame(make_frame(4, 0, false));
  auto with_int = [&](size_t at, int32_t v) {
    std::string b = good;
    for (int i = 0; i < 4; ++i) b[at + i] = char((uint32_t(v) >> (24 - 8 * i)) & 0xff);
    return b;
  };
  // x_size (byte 52) not natoms * 3 * 4; box_size (byte 32) giving 6-byte reals; negative
  // v_size (56); natoms (64) 0; a huge natoms; the version string's length (4).
  const std::vector<std::pair<size_t, int32_t>> edits = {{52, 40},         {32, 54},  {56, -48}, {64, 0},
                                                         {64, 0x7fffffff}, {4, 1000}, {0, 1994}};
  for (const auto& [at, v] : edits) {
    const std::string path = dir + "/bad" + std::to_string(at) + "_" + std::to_string(v) + ".trr";
    write_bytes(path, with_int(at, v) + good);
    const std::string m = expect_input_error(path);
    EXPECT_NE(m.find("frame 0"), std::string::npos) << m;
    // After a good frame: the file opens with it and says where it was damaged, except for a
    // natoms that differs, which is an error wherever it is.
    write_bytes(path, good + with_int(at, v));
    if (at == 64) {
      EXPECT_NE(expect_input_error(path, false).find("frame 1 at byte " + std::to_string(good.size() + 64)),
                std::string::npos);
      continue;
    }
    auto r = open_trr(path);
    EXPECT_EQ(r->frame_count(), 1u) << at;
    EXPECT_NE(r->warning().find("after 1 complete frames"), std::string::npos) << r->warning();
  }
}

TEST(TrrReader, RandomBytesAreAnError) {
  std::mt19937 rng(5);
  const std::string dir = scratch_dir("trr_random");
  for (int t = 0; t < 50; ++t) {
    std::string b(size_t(1 + rng() % 3000), '\0');
    for (char& c : b) c = char(rng());
    if (t % 2 == 0 && b.size() >= 12) b.replace(0, 12, std::string("\0\0\x07\xc9\0\0\0\x0d\0\0\0\x0c", 12));
    const std::string path = dir + "/r" + std::to_string(t) + ".trr";
    write_bytes(path, b);
    expect_input_error(path);
  }
}

TEST(TrrReader, MutatedFilesNeverCrash) {
  std::string bytes;
  for (int k = 0; k < 6; ++k) {
    TrrFrame t = make_frame(7, k, k % 3 == 2);
    t.v = k % 2 == 1;
    t.x = k != 4;
    bytes += trr_frame(t);
  }
  xdr_test::check_mutations(bytes, scratch_dir("trr_mutate") + "/m.trr", open_trr, 13, 3000, 3);
}

TEST(TrrReader, EmptyMissingAndDirectory) {
  const std::string dir = scratch_dir("trr_empty");
  write_bytes(dir + "/empty.trr", "");
  EXPECT_NE(expect_input_error(dir + "/empty.trr").find("empty"), std::string::npos);
  EXPECT_NE(expect_input_error(dir + "/missing.trr").find("No such file"), std::string::npos);
  EXPECT_NE(expect_input_error(dir).find("directory"), std::string::npos);
}

// ---- access ----

TEST(TrrReader, FrameOutOfRangeAndRandomOrder) {
  const std::string path = scratch_dir("trr_order") + "/order.trr";
  std::string bytes;
  for (int k = 0; k < 12; ++k) bytes += trr_frame(make_frame(9, k, k % 2 == 0));
  write_bytes(path, bytes);
  auto r = open_trr(path);
  ASSERT_EQ(r->frame_count(), 12u);
  std::vector<TrajectoryFrame> seq(12);
  for (size_t k = 0; k < 12; ++k) r->read_frame(k, &seq[k]);
  std::vector<size_t> order = {7, 3, 11, 0, 0, 5, 10, 1, 2, 9, 4, 6, 8, 11};
  TrajectoryFrame f;
  for (size_t k : order) {
    r->read_frame(k, &f);
    ASSERT_EQ(f.position_A, seq[k].position_A) << k;
    ASSERT_EQ(*f.step, *seq[k].step);
  }
  try {
    r->read_frame(12, &f);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("frame 12"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace ocular
