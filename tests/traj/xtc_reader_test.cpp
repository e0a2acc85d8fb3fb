// The XTC reader (common/traj/xtc_reader.h) against MDAnalysis and mdtraj (run as python3
// subprocesses, skipped where absent) on the repository's sample, the shared AdK and alanine
// dipeptide trajectories and random files MDAnalysis writes at several precisions (which
// exercise every path of the decoder); and on files damaged in the ways the reader promises
// to survive: truncated, a corrupted byte count, natoms changing, random and mutated bytes.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "common/base/error.h"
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


std::string shared_trajectory(const std::string& rel) {
  return std::string(OCULAR_SOURCE_DIR) + "/../shared/data/trajectories/" + rel;
}


// An uncompressed XTC (natoms <= 9): frames of the given positions (nm), box (nm) and time.
std::string tiny_xtc(const std::vector<std::vector<float>>& frames_nm, const float box_nm[9]) {
  XdrOut o;
  for (size_t k = 0; k < frames_nm.size(); ++k) {
    const int natoms = int(frames_nm[k].size() / 3);
    o.i32(1995);
    o.i32(natoms);
    o.i32(int32_t(100 * k));
    o.f32(0.5f * float(k));
    for (int i = 0; i < 9; ++i) o.f32(box_nm[i]);
    o.i32(natoms);
    for (float v : frames_nm[k]) o.f32(v);
  }
  return o.bytes;
}

// The byte offsets of an XTC's frames, walked here independently of the reader.
std::vector<size_t> xtc_offsets(const std::string& b) {
  std::vector<size_t> off;
  size_t p = 0;
  auto u32 = [&](size_t at) { return xdr_load_u32(reinterpret_cast<const unsigned char*>(b.data()) + at); };
  while (p + 56 <= b.size()) {
    off.push_back(p);
    const uint32_t natoms = u32(p + 4);
    if (natoms <= 9)
      p += 56 + 12 * natoms;
    else
      p += 92 + ((u32(p + 88) + 3) & ~3u);
  }
  off.push_back(p);
  return off;
}

std::vector<TrajectoryFrame> read_all(TrajectoryReader& r) {
  std::vector<TrajectoryFrame> frames(r.frame_count());
  for (size_t k = 0; k < r.frame_count(); ++k) r.read_frame(k, &frames[k]);
  return frames;
}

// ---- the Python oracles ----

// The script: tests/traj/xdr_oracle_script.h.
const char* const kOracle = xdr_test::kXdrOracle;



// Runs the oracle script with `args`; "" on success, else its output.
std::string run_oracle(const std::string& args) { return xdr_test::run_python_script("xtc_oracle", kOracle, args); }

struct OracleFrame {
  double time = 0;
  int64_t step = 0;
  bool has_box = false;
  double box[9] = {};
  std::vector<double> pos_A;  // 3 per atom
};
struct Oracle {
  size_t atoms = 0;
  std::vector<OracleFrame> frames;
};

// What a module's read left in OUT.json and OUT.bin.
Oracle load_oracle(const std::string& out) {
  Oracle o;
  std::ifstream js(out + ".json");
  if (!js) {
    ADD_FAILURE() << "no " << out << ".json";
    return o;
  }
  const nlohmann::json j = nlohmann::json::parse(js);
  o.atoms = j["atoms"].get<size_t>();
  const std::string bin = read_bytes(out + ".bin");
  const size_t per_frame = o.atoms * 3;
  size_t k = 0;
  for (const auto& f : j["frames"]) {
    OracleFrame of;
    of.time = f["time"].get<double>();
    of.step = f["step"].get<int64_t>();
    if (!f["box"].is_null()) {
      of.has_box = true;
      for (int i = 0; i < 9; ++i) of.box[i] = f["box"][i].get<double>();
    }
    of.pos_A.resize(per_frame);
    if (bin.size() >= (k + 1) * per_frame * 8)
      std::memcpy(of.pos_A.data(), bin.data() + k * per_frame * 8, per_frame * 8);
    o.frames.push_back(std::move(of));
    ++k;
  }
  EXPECT_EQ(bin.size(), k * per_frame * 8);
  return o;
}

// Every frame, atom, time, step and box of `path` as the reader and the oracle `o` (from
// `module`) see them.
void compare(const Oracle& o, const std::string& module, const std::string& path, double box_tolerance_A) {
  auto r = open_xtc(path);
  ASSERT_EQ(r->atom_count(), o.atoms);
  ASSERT_EQ(r->frame_count(), o.frames.size());
  EXPECT_EQ(r->warning(), "");
  TrajectoryFrame f;
  double worst = 0;
  for (size_t k = 0; k < o.frames.size(); ++k) {
    r->read_frame(k, &f);
    const OracleFrame& of = o.frames[k];
    ASSERT_EQ(f.position_A.size(), o.atoms);
    for (size_t a = 0; a < o.atoms; ++a)
      for (int d = 0; d < 3; ++d) {
        const double diff = std::fabs(f.position_A[a][d] - of.pos_A[3 * a + d]);
        worst = std::max(worst, diff);
        // float32 precision: 1e-4 A up to 100 A, relative beyond (the random files' 1500 A)
        if (!(diff <= 1e-4 * std::max(1.0, std::fabs(of.pos_A[3 * a + d]) / 100)))
          FAIL() << path << " frame " << k << " atom " << a << " axis " << d << ": " << f.position_A[a][d] << " vs "
                 << module << " " << of.pos_A[3 * a + d];
      }
    ASSERT_TRUE(f.time_ps.has_value());
    EXPECT_NEAR(*f.time_ps, of.time, 1e-6 * std::max(1.0, std::fabs(of.time))) << "frame " << k;
    ASSERT_TRUE(f.step.has_value());
    EXPECT_EQ(*f.step, of.step) << "frame " << k;
    ASSERT_EQ(f.box.has_value(), of.has_box) << "frame " << k;
    if (of.has_box) {
      const Vec3d v[3] = {f.box->a, f.box->b, f.box->c};
      for (int i = 0; i < 9; ++i)
        EXPECT_NEAR(v[i / 3][i % 3], of.box[i], box_tolerance_A) << "frame " << k << " box " << i;
    }
  }
  std::printf("[ oracle   ] %s vs %s: %zu frames x %zu atoms, worst |d| = %.3g A\n", path.c_str(), module.c_str(),
              o.frames.size(), o.atoms, worst);
}

// `path` against each of `modules` ("mda", "mdtraj") that imports (xdr_test::read_with_oracles).
// The box tolerance: MDAnalysis' box goes through lengths and angles (1e-3 A), mdtraj's does not.
void compare_with_oracles(const std::string& path, const std::vector<std::string>& modules) {
  std::string dir;
  for (const std::string& m : xdr_test::read_with_oracles(path, modules, "xtc_oracle_read", &dir)) compare(load_oracle(dir + "/" + m), m, path, m == "mda" ? 1e-3 : 1e-4);
}

#define SKIP_WITHOUT_FILE(path)                                                 \
  do {                                                                          \
    if (!std::filesystem::exists(path)) GTEST_SKIP() << (path) << " is absent"; \
  } while (0)

// ---- against the oracles ----

TEST(XtcReader, SampleOpens) {
  auto r = open_xtc(sample_xtc());
  EXPECT_STREQ(r->format(), "xtc");
  EXPECT_EQ(r->path(), sample_xtc());
  EXPECT_EQ(r->atom_count(), 115u);
  EXPECT_EQ(r->frame_count(), 10u);
  EXPECT_EQ(r->warning(), "");
  TrajectoryFrame f;
  r->read_frame(0, &f);
  ASSERT_EQ(f.position_A.size(), 115u);
  EXPECT_NEAR(f.position_A[0].x, 42.87, 1e-3);  // sampletrajectory.pdb's first atom
  EXPECT_NEAR(f.position_A[0].y, 51.84, 1e-3);
  EXPECT_NEAR(f.position_A[0].z, 25.96, 1e-3);
  EXPECT_FALSE(f.box.has_value());  // the sample's box is nine zeros
}

TEST(XtcReader, SampleMatchesMDAnalysis) {
  SKIP_WITHOUT("MDAnalysis");
  compare_with_oracles(sample_xtc(), {"mda"});
}

TEST(XtcReader, SampleMatchesMdtraj) {
  SKIP_WITHOUT("mdtraj");
  compare_with_oracles(sample_xtc(), {"mdtraj"});
}

TEST(XtcReader, AdkMatchesMDAnalysisAndMdtraj) {
  const std::string path = shared_trajectory("mdanalysis_adk_oplsaa/adk_oplsaa.xtc");
  SKIP_WITHOUT_FILE(path);
  SKIP_WITHOUT("MDAnalysis");
  compare_with_oracles(path, {"mda", "mdtraj"});
  auto r = open_xtc(path);
  EXPECT_EQ(r->atom_count(), 47681u);
  EXPECT_EQ(r->frame_count(), 10u);
}

TEST(XtcReader, Ala2MatchesMdtrajAndMDAnalysis) {
  const std::string path = shared_trajectory("mdtraj_ala2/frame0.xtc");
  SKIP_WITHOUT_FILE(path);
  SKIP_WITHOUT("mdtraj");
  compare_with_oracles(path, {"mdtraj", "mda"});
  auto r = open_xtc(path);
  EXPECT_EQ(r->atom_count(), 22u);
  EXPECT_EQ(r->frame_count(), 501u);
}

// The compressed header of frame 0: precision, minint, maxint, smallidx.
struct CompressedHeader {
  float precision;
  int32_t minint[3], maxint[3], smallidx;
};
CompressedHeader compressed_header(const std::string& b) {
  const auto* p = reinterpret_cast<const unsigned char*>(b.data()) + 56;
  CompressedHeader h;
  h.precision = xdr_load_f32(p);
  for (int i = 0; i < 3; ++i) {
    h.minint[i] = xdr_load_i32(p + 4 + 4 * i);
    h.maxint[i] = xdr_load_i32(p + 16 + 4 * i);
  }
  h.smallidx = xdr_load_i32(p + 28);
  return h;
}

// Random files from MDAnalysis' writer, chosen to reach each path of the decoder: the
// packed large atoms in 64 bits and in wider numbers, the three separate fields when a
// range passes 2^24, small deltas of up to 32, 56 and more bits.
struct RandomCase {
  const char* name;
  int natoms, frames, digits;
  double box_nm, step_nm;
  int seed;
};

class XtcRandom : public ::testing::TestWithParam<RandomCase> {};

TEST_P(XtcRandom, MatchesMDAnalysis) {
  SKIP_WITHOUT("MDAnalysis");
  const RandomCase& c = GetParam();
  const std::string path = scratch_dir("xtc_random") + "/" + c.name + ".xtc";
  char args[512];
  const std::string out = path + ".mda";
  std::snprintf(args, sizeof args, "write_random '%s' %d %d %d %g %g %d '%s'", path.c_str(), c.natoms, c.frames,
                c.digits, c.box_nm, c.step_nm, c.seed, out.c_str());
  const std::string err = run_oracle(args);
  ASSERT_EQ(err, "") << "MDAnalysis could not write " << path;
  const CompressedHeader h = compressed_header(read_bytes(path));
  uint64_t max_range = 0;
  double product = 1;
  for (int i = 0; i < 3; ++i) {
    const uint64_t s = uint64_t(int64_t(h.maxint[i]) - h.minint[i]) + 1;
    max_range = std::max(max_range, s);
    product *= double(s);
  }
  std::printf("[ random   ] %s: precision %g, sizes up to %llu (product 2^%.1f), smallidx %d\n", c.name, h.precision,
              static_cast<unsigned long long>(max_range), std::log2(product), h.smallidx);
  compare(load_oracle(out), "mda", path, 1e-2);
}

INSTANTIATE_TEST_SUITE_P(Xtc, XtcRandom,
                         ::testing::Values(RandomCase{"water_like", 3000, 3, 3, 6.0, 0.1, 1},  // 1000: the usual
                                           RandomCase{"packed_wide", 400, 2, 5, 100.0, 0.02,
                                                      2},  // sizes ~1e7: > 64 bits packed
                                           RandomCase{"separate_fields", 400, 2, 6, 150.0, 0.003, 3},   // a size > 2^24
                                           RandomCase{"small_over_32_bits", 400, 2, 5, 20.0, 0.05, 4},  // smallidx > 32
                                           RandomCase{"small_over_56_bits", 300, 2, 6, 8.0, 0.6, 5},    // smallidx > 56
                                           RandomCase{"sparse", 12, 4, 3, 3.0, 1.0, 6}),  // 12 atoms, few runs
                         [](const ::testing::TestParamInfo<RandomCase>& i) { return std::string(i.param.name); });

// ---- natoms <= 9: raw floats ----

TEST(XtcReader, TinyUncompressedFrames) {
  const float box[9] = {3, 0, 0, 0, 4, 0, 0.5f, 0.25f, 5};
  std::vector<std::vector<float>> frames;
  for (int k = 0; k < 3; ++k) {
    std::vector<float> x;
    for (int a = 0; a < 7; ++a)
      for (int d = 0; d < 3; ++d) x.push_back(0.125f * float(a) + 1.5f * float(d) - 0.25f * float(k));
    frames.push_back(x);
  }
  const std::string path = scratch_dir("xtc_tiny") + "/tiny.xtc";
  write_bytes(path, tiny_xtc(frames, box));
  auto r = open_xtc(path);
  ASSERT_EQ(r->atom_count(), 7u);
  ASSERT_EQ(r->frame_count(), 3u);
  TrajectoryFrame f;
  for (size_t k = 0; k < 3; ++k) {
    r->read_frame(k, &f);
    for (int a = 0; a < 7; ++a)
      for (int d = 0; d < 3; ++d) EXPECT_EQ(f.position_A[a][d], double(frames[k][3 * a + d]) * 10.0);
    EXPECT_EQ(*f.time_ps, 0.5 * double(k));
    EXPECT_EQ(*f.step, int64_t(100 * k));
    ASSERT_TRUE(f.box.has_value());
    EXPECT_EQ(f.box->b.y, 40.0);
    EXPECT_EQ(f.box->c.x, 5.0);
    EXPECT_EQ(f.box->c.y, 2.5);
  }
  compare_with_oracles(path, {"mda", "mdtraj"});
}

TEST(XtcReader, UncompressedNonFiniteCoordinateIsAnError) {
  const float box[9] = {};
  std::vector<std::vector<float>> frames = {{1, 2, 3, 4, 5, 6}, {1, 2, 3, NAN, 5, 6}};
  const std::string path = scratch_dir("xtc_nan") + "/nan.xtc";
  write_bytes(path, tiny_xtc(frames, box));
  auto r = open_xtc(path);
  ASSERT_EQ(r->frame_count(), 2u);
  TrajectoryFrame f;
  r->read_frame(0, &f);
  try {
    r->read_frame(1, &f);
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(path + ": frame 1 at byte " + std::to_string(80 + 56 + 12)), std::string::npos) << m;
    EXPECT_NE(m.find("not finite"), std::string::npos) << m;
  }
}

// ---- damaged files ----

std::string expect_input_error(const std::string& path, bool read_frames = true) {
  return xdr_test::expect_input_error(open_xtc, path, read_frames);
}

TEST(XtcReader, TruncatedAfterFiveFramesOpensWithThem) {
  const std::string bytes = read_bytes(sample_xtc());
  const std::vector<size_t> off = xtc_offsets(bytes);
  ASSERT_EQ(off.size(), 11u);
  ASSERT_EQ(off.back(), bytes.size());
  const size_t cut = (off[5] + off[6]) / 2;
  const std::string path = scratch_dir("xtc_trunc") + "/cut.xtc";
  write_bytes(path, bytes.substr(0, cut));
  auto r = open_xtc(path);
  EXPECT_EQ(r->frame_count(), 5u);
  EXPECT_NE(r->warning().find("truncated at byte " + std::to_string(cut) + " after 5 complete frames"),
            std::string::npos)
      << r->warning();
  EXPECT_NE(r->warning().find("the rest is ignored"), std::string::npos) << r->warning();
  EXPECT_EQ(r->warning().find(path), std::string::npos) << "the caller names the file: " << r->warning();
  EXPECT_EQ(r->warning().find('\n'), std::string::npos);
  // The five frames are those of the whole file.
  auto whole = open_xtc(sample_xtc());
  TrajectoryFrame a, b;
  for (size_t k = 0; k < 5; ++k) {
    r->read_frame(k, &a);
    whole->read_frame(k, &b);
    EXPECT_EQ(a.position_A, b.position_A);
  }
  // Cut inside a header too.
  write_bytes(path, bytes.substr(0, off[7] + 30));
  EXPECT_EQ(open_xtc(path)->frame_count(), 7u);
  write_bytes(path, bytes.substr(0, off[7] + 2));
  EXPECT_EQ(open_xtc(path)->frame_count(), 7u);
}

TEST(XtcReader, TruncatedInTheFirstFrameIsAnError) {
  const std::string bytes = read_bytes(sample_xtc());
  const std::vector<size_t> off = xtc_offsets(bytes);
  const std::string path = scratch_dir("xtc_trunc0") + "/cut.xtc";
  for (size_t cut : {size_t(1), size_t(40), size_t(60), off[1] / 2, off[1] - 1}) {
    write_bytes(path, bytes.substr(0, cut));
    const std::string m = expect_input_error(path);
    EXPECT_NE(m.find("frame 0"), std::string::npos) << m;
  }
}

TEST(XtcReader, CorruptedByteCount) {
  const std::string bytes = read_bytes(sample_xtc());
  const std::vector<size_t> off = xtc_offsets(bytes);
  const std::string dir = scratch_dir("xtc_count");
  auto with_count = [&](uint32_t count) {
    std::string b = bytes;
    for (int i = 0; i < 4; ++i) b[off[3] + 88 + i] = char((count >> (24 - 8 * i)) & 0xff);
    const std::string path = dir + "/count_" + std::to_string(count) + ".xtc";
    write_bytes(path, b);
    return path;
  };
  const uint32_t real = xdr_load_u32(reinterpret_cast<const unsigned char*>(bytes.data()) + off[3] + 88);
  {  // past the end of the file: the index stops at frame 3, as for a truncated file
    auto r = open_xtc(with_count(0x7ffffff0u));
    EXPECT_EQ(r->frame_count(), 3u);
    EXPECT_NE(r->warning().find("after 3 complete frames"), std::string::npos) << r->warning();
  }
  {  // too small for 115 atoms: damaged
    auto r = open_xtc(with_count(8));
    EXPECT_EQ(r->frame_count(), 3u);
    EXPECT_NE(r->warning().find("damaged at byte " + std::to_string(off[3] + 88)), std::string::npos) << r->warning();
  }
  {  // negative
    auto r = open_xtc(with_count(0x80000000u));
    EXPECT_EQ(r->frame_count(), 3u);
    EXPECT_NE(r->warning().find("negative"), std::string::npos) << r->warning();
  }
  {  // a little short: frame 3 is indexed, frame 4 is misplaced (damaged), frame 3 fails to decode
    const std::string path = with_count(real - 8);
    auto r = open_xtc(path);
    EXPECT_EQ(r->frame_count(), 4u);
    EXPECT_NE(r->warning().find("magic number"), std::string::npos) << r->warning();
    TrajectoryFrame f;
    r->read_frame(2, &f);
    try {
      r->read_frame(3, &f);
      ADD_FAILURE() << "frame 3 decoded";
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()).rfind(path + ": frame 3 at byte ", 0), 0u) << e.what();
    }
  }
  {  // in the first frame
    std::string b = bytes;
    b[88] = char(0x7f);
    const std::string path = dir + "/first.xtc";
    write_bytes(path, b);
    const std::string m = expect_input_error(path);
    EXPECT_NE(m.find("frame 0"), std::string::npos) << m;
  }
}

TEST(XtcReader, NatomsMustNotChange) {
  const std::string bytes = read_bytes(sample_xtc());
  const std::vector<size_t> off = xtc_offsets(bytes);
  const float box[9] = {};
  const std::string path = scratch_dir("xtc_natoms") + "/mixed.xtc";
  write_bytes(path, bytes.substr(0, off[3]) + tiny_xtc({{1, 2, 3, 4, 5, 6}}, box) + bytes.substr(off[3]));
  const std::string m = expect_input_error(path, false);
  EXPECT_NE(m.find("frame 3 at byte " + std::to_string(off[3] + 4)), std::string::npos) << m;
  EXPECT_NE(m.find("natoms 2 differs from frame 0's 115"), std::string::npos) << m;
}

TEST(XtcReader, RandomBytesAreAnError) {
  std::mt19937 rng(7);
  const std::string dir = scratch_dir("xtc_random_bytes");
  for (int t = 0; t < 50; ++t) {
    std::string b(size_t(1 + rng() % 5000), '\0');
    for (char& c : b) c = char(rng());
    if (t % 2 == 0 && b.size() >= 4) b.replace(0, 4, std::string("\0\0\x07\xcb", 4));  // magic 1995
    const std::string path = dir + "/r" + std::to_string(t) + ".xtc";
    write_bytes(path, b);
    expect_input_error(path);
  }
}

TEST(XtcReader, EmptyMissingAndDirectory) {
  const std::string dir = scratch_dir("xtc_empty");
  write_bytes(dir + "/empty.xtc", "");
  EXPECT_NE(expect_input_error(dir + "/empty.xtc").find("empty"), std::string::npos);
  EXPECT_NE(expect_input_error(dir + "/missing.xtc").find("No such file"), std::string::npos);
  EXPECT_NE(expect_input_error(dir).find("directory"), std::string::npos);
}

// Mutated copies of the sample: each either reads or fails with a one-line InputError (the
// fuzzer's check, in small).
TEST(XtcReader, MutatedSampleNeverCrashes) {
  xdr_test::check_mutations(read_bytes(sample_xtc()), scratch_dir("xtc_mutate") + "/m.xtc", open_xtc, 11, 3000, 4);
}

// ---- access ----

TEST(XtcReader, FrameOutOfRange) {
  auto r = open_xtc(sample_xtc());
  TrajectoryFrame f;
  try {
    r->read_frame(10, &f);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("frame 10"), std::string::npos) << e.what();
  }
  EXPECT_THROW(r->read_frame(size_t(-1), &f), InputError);
}

TEST(XtcReader, RandomOrderEqualsSequential) {
  for (const std::string& path : {sample_xtc(), shared_trajectory("mdtraj_ala2/frame0.xtc")}) {
    if (!std::filesystem::exists(path)) continue;
    auto r = open_xtc(path);
    const std::vector<TrajectoryFrame> seq = read_all(*r);
    std::vector<size_t> order(r->frame_count());
    for (size_t k = 0; k < order.size(); ++k) order[k] = k;
    std::shuffle(order.begin(), order.end(), std::mt19937(3));
    auto r2 = open_xtc(path);
    TrajectoryFrame f;
    for (size_t k : order) {
      r2->read_frame(k, &f);
      ASSERT_EQ(f.position_A, seq[k].position_A) << path << " frame " << k;
      ASSERT_EQ(*f.time_ps, *seq[k].time_ps);
      ASSERT_EQ(*f.step, *seq[k].step);
    }
  }
}

}  // namespace
}  // namespace ocular
