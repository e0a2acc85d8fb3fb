// The DCD reader: real files against MDAnalysis and mdtraj (every frame, every atom, to
// float32 precision), byte-swapped and 8-byte-marker copies, a unit cell written by
// MDAnalysis' DCDWriter, synthetic files (X-PLOR, 4D, fixed atoms, cells as cosines,
// degrees and box matrix), and damaged or hostile files (one-line InputErrors).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/base/error.h"
#include "common/traj/dcd_reader.h"
#include "tests/support/test_paths.h"
#include "tests/traj/python_oracle.h"

using namespace ocular;

namespace {

const double kTolA = 1e-4;
constexpr double kPi = 3.14159265358979323846;

std::string sample_dcd() { return test::scenes_dir() + "/trajectories/sampletrajectory.dcd"; }

// ---- byte-level helpers ----

uint32_t get32(const std::string& b, size_t at) {
  uint32_t v;
  std::memcpy(&v, b.data() + at, 4);
  return v;  // little-endian host
}
void put32(std::string& b, size_t at, uint32_t v) { std::memcpy(&b[at], &v, 4); }

// The Fortran records of a little-endian, 4-byte-marker file: (payload offset, length).
std::vector<std::pair<size_t, size_t>> records(const std::string& b) {
  std::vector<std::pair<size_t, size_t>> out;
  size_t pos = 0;
  while (pos + 4 <= b.size()) {
    const size_t len = get32(b, pos);
    if (pos + 8 + len > b.size()) break;
    out.push_back({pos + 4, len});
    pos += 8 + len;
  }
  return out;
}

void swap_bytes(std::string& b, size_t at, size_t width) {
  for (size_t i = 0; i < width / 2; ++i) std::swap(b[at + i], b[at + width - 1 - i]);
}

// The same DCD in big-endian byte order (record 0: ICNTRL after "CORD"; record 1: NTITLE
// only; 48-byte records of cells: doubles; all others: 4-byte words).
std::string to_big_endian(std::string b) {
  const auto recs = records(b);
  for (size_t r = 0; r < recs.size(); ++r) {
    const auto [at, len] = recs[r];
    swap_bytes(b, at - 4, 4);
    swap_bytes(b, at + len, 4);
    if (r == 0) {
      for (size_t i = 4; i < len; i += 4) swap_bytes(b, at + i, 4);
    } else if (r == 1) {
      swap_bytes(b, at, 4);
    } else if (len == 48 && r > 2) {
      for (size_t i = 0; i < len; i += 8) swap_bytes(b, at + i, 8);
    } else {
      for (size_t i = 0; i < len; i += 4) swap_bytes(b, at + i, 4);
    }
  }
  return b;
}

// The same DCD with 8-byte record markers (little-endian).
std::string with_8_byte_markers(const std::string& b) {
  std::string out;
  for (const auto& [at, len] : records(b)) {
    std::string m(8, '\0');
    put32(m, 0, uint32_t(len));
    out += m;
    out.append(b, at, len);
    out += m;
  }
  return out;
}

// ---- a synthetic DCD writer ----

struct DcdSpec {
  bool big = false;
  size_t marker = 4;
  int32_t version = 24;  // 0: X-PLOR
  bool cell = false;
  bool four_d = false;
  int32_t nset = -1;     // -1: the number of frames
  int32_t istart = 0, nsavc = 1;
  double delta = 0.5;
  int32_t natoms = 0;
  std::vector<int32_t> free_atoms;                 // 1-based; empty: no fixed atoms
  std::vector<std::vector<std::array<float, 3>>> frames;  // stored atoms of each frame
  std::vector<std::array<double, 6>> cells;        // per frame, as stored
};

class Bytes {
 public:
  explicit Bytes(bool big) : big_(big) {}
  void raw(const void* p, size_t n) { s_.append(static_cast<const char*>(p), n); }
  void u32(uint32_t v) { put(&v, 4); }
  void u64(uint64_t v) { put(&v, 8); }
  void f32(float v) { put(&v, 4); }
  void f64(double v) { put(&v, 8); }
  std::string s_;

 private:
  void put(const void* p, size_t n) {
    std::string t(static_cast<const char*>(p), n);
    if (big_) std::reverse(t.begin(), t.end());
    s_ += t;
  }
  bool big_;
};

std::string make_dcd(const DcdSpec& d) {
  Bytes out(d.big);
  auto record = [&](const std::string& payload) {
    auto marker = [&] { d.marker == 4 ? out.u32(uint32_t(payload.size())) : out.u64(payload.size()); };
    marker();
    out.raw(payload.data(), payload.size());
    marker();
  };
  const int32_t nfixed = d.free_atoms.empty() ? 0 : d.natoms - int32_t(d.free_atoms.size());
  Bytes h(d.big);
  h.raw("CORD", 4);
  int32_t ic[20] = {};
  ic[0] = d.nset >= 0 ? d.nset : int32_t(d.frames.size());
  ic[1] = d.istart;
  ic[2] = d.nsavc;
  ic[8] = nfixed;
  ic[19] = d.version;
  for (int i = 0; i < 9; ++i) h.u32(uint32_t(ic[i]));
  if (d.version != 0) {
    h.f32(float(d.delta));
    h.u32(d.cell ? 1 : 0);
    h.u32(d.four_d ? 1 : 0);
  } else {
    h.f64(d.delta);
    h.u32(0);
  }
  for (int i = 12; i < 20; ++i) h.u32(uint32_t(ic[i]));
  record(h.s_);
  Bytes t(d.big);
  t.u32(2);
  std::string title(160, ' ');
  const char* text = "* SYNTHETIC DCD";
  title.replace(0, std::strlen(text), text);
  t.raw(title.data(), title.size());
  record(t.s_);
  Bytes n(d.big);
  n.u32(uint32_t(d.natoms));
  record(n.s_);
  if (nfixed > 0) {
    Bytes f(d.big);
    for (int32_t i : d.free_atoms) f.u32(uint32_t(i));
    record(f.s_);
  }
  for (size_t k = 0; k < d.frames.size(); ++k) {
    if (d.cell) {
      Bytes c(d.big);
      for (double v : d.cells[k]) c.f64(v);
      record(c.s_);
    }
    for (int axis = 0; axis < (d.four_d ? 4 : 3); ++axis) {
      Bytes r(d.big);
      for (const auto& p : d.frames[k]) r.f32(axis < 3 ? p[size_t(axis)] : 7.0f);
      record(r.s_);
    }
  }
  return out.s_;
}

std::vector<std::array<float, 3>> atoms_of_frame(int natoms, int k) {
  std::vector<std::array<float, 3>> f;
  for (int i = 0; i < natoms; ++i) f.push_back({float(i) + 0.25f * k, -float(i) * 0.5f, 100.0f + float(k)});
  return f;
}

std::string write_temp(const std::string& tag, const std::string& bytes) {
  const std::string path = test::make_temp_dir(tag) + "/" + tag + ".dcd";
  test::write_file(path, bytes);
  return path;
}

std::string error_of(const std::string& path, int read_frame = -1) {
  try {
    auto r = open_dcd(path);
    if (read_frame >= 0) {
      TrajectoryFrame f;
      r->read_frame(size_t(read_frame), &f);
    }
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// ---- the MDAnalysis / mdtraj oracle ----

const char* kMdaScript = R"PY(
import sys, json, warnings
warnings.filterwarnings("ignore")
import numpy as np
from MDAnalysis.coordinates.DCD import DCDReader
from MDAnalysis.lib.mdamath import triclinic_vectors
r = DCDReader(sys.argv[1])
frames = []
with open("pos.bin", "wb") as f:
    for ts in r:
        f.write(np.ascontiguousarray(ts.positions, dtype=np.float32).tobytes())
        box = None if ts.dimensions is None else triclinic_vectors(ts.dimensions).astype(float).tolist()
        dims = None if ts.dimensions is None else [float(x) for x in ts.dimensions]
        frames.append({"time": float(ts.time), "box": box, "dims": dims})
json.dump({"n_atoms": int(r.n_atoms), "n_frames": int(r.n_frames), "frames": frames}, open("meta.json", "w"))
)PY";

const char* kMdtrajScript = R"PY(
import sys, json, warnings
warnings.filterwarnings("ignore")
import numpy as np
from mdtraj.formats import DCDTrajectoryFile
with DCDTrajectoryFile(sys.argv[1]) as f:
    xyz, lengths, angles = f.read()
open("pos.bin", "wb").write(np.ascontiguousarray(xyz, dtype=np.float32).tobytes())
json.dump({"n_atoms": int(xyz.shape[1]), "n_frames": int(xyz.shape[0])}, open("meta.json", "w"))
)PY";

struct Oracle {
  bool ok = false;
  std::string why;
  nlohmann::json meta;
  std::vector<float> xyz;  // frames * atoms * 3
};

Oracle run_oracle(const std::string& module, const char* script, const std::string& dcd) {
  Oracle o;
  const std::string py = test::python_with(module);
  if (py.empty()) return o.why = "no python3 with " + module, o;
  const std::string dir = test::make_temp_dir("dcd_oracle");
  const test::PythonRun run = test::run_python(py, script, "'" + dcd + "'", dir);
  if (run.exit_code != 0) return o.why = module + " failed: " + run.err, o;
  o.meta = nlohmann::json::parse(test::read_whole_file(dir + "/meta.json"));
  const std::string bin = test::read_whole_file(dir + "/pos.bin");
  o.xyz.resize(bin.size() / 4);
  std::memcpy(o.xyz.data(), bin.data(), o.xyz.size() * 4);
  o.ok = true;
  return o;
}

// Compares every frame and atom of `path` with the oracle; returns the largest difference.
double compare_with(const Oracle& o, const std::string& path, bool boxes) {
  auto r = open_dcd(path);
  const size_t n = r->atom_count();
  EXPECT_EQ(n, o.meta["n_atoms"].get<size_t>());
  EXPECT_EQ(r->frame_count(), o.meta["n_frames"].get<size_t>());
  EXPECT_EQ(o.xyz.size(), r->frame_count() * n * 3);
  double worst = 0;
  TrajectoryFrame f;
  for (size_t k = 0; k < r->frame_count() && (k + 1) * n * 3 <= o.xyz.size(); ++k) {
    r->read_frame(k, &f);
    EXPECT_EQ(f.position_A.size(), n);
    for (size_t i = 0; i < n; ++i)
      for (int c = 0; c < 3; ++c) worst = std::max(worst, std::fabs(f.position_A[i][c] - o.xyz[(k * n + i) * 3 + size_t(c)]));
    if (!boxes) continue;
    const nlohmann::json& jf = o.meta["frames"][k];
    EXPECT_NEAR(*f.time_ps, jf["time"].get<double>(), 1e-6 * std::max(1.0, std::fabs(jf["time"].get<double>())))
        << "frame " << k;
    if (jf["box"].is_null()) {
      EXPECT_FALSE(f.box.has_value()) << "frame " << k;
    } else {
      EXPECT_TRUE(f.box.has_value()) << "frame " << k;
      if (!f.box) continue;
      const Vec3d v[3] = {f.box->a, f.box->b, f.box->c};
      for (int e = 0; e < 3; ++e)
        for (int c = 0; c < 3; ++c)
          EXPECT_NEAR(v[e][c], jf["box"][size_t(e)][size_t(c)].get<double>(), 1e-4) << "frame " << k << " edge " << e;
    }
  }
  return worst;
}

}  // namespace

// ---- real files against the oracles ----

TEST(DcdReader, SampleHeaderAndTimes) {
  auto r = open_dcd(sample_dcd());
  EXPECT_STREQ(r->format(), "dcd");
  EXPECT_EQ(r->path(), sample_dcd());
  EXPECT_EQ(r->atom_count(), 115u);
  EXPECT_EQ(r->frame_count(), 10u);
  EXPECT_EQ(r->warning(), "");
  TrajectoryFrame f;
  r->read_frame(9, &f);
  // ISTART 1, NSAVC 1, DELTA 1 AKMA.
  ASSERT_TRUE(f.step && f.time_ps);
  EXPECT_EQ(*f.step, 10);
  EXPECT_NEAR(*f.time_ps, 10 * kAkmaTimePs, 1e-12);
  EXPECT_FALSE(f.box.has_value());
  // The first atom of frame 0 as stored (floats 0x422b7ae1, 0x424f5c29, 0x41cfae14).
  r->read_frame(0, &f);
  EXPECT_NEAR(f.position_A[0].x, 42.87, 1e-5);
  EXPECT_NEAR(f.position_A[0].y, 51.84, 1e-5);
  EXPECT_NEAR(f.position_A[0].z, 25.96, 1e-5);
}

TEST(DcdReader, SampleMatchesMDAnalysis) {
  const Oracle o = run_oracle("MDAnalysis", kMdaScript, sample_dcd());
  if (!o.ok) GTEST_SKIP() << o.why;
  EXPECT_LE(compare_with(o, sample_dcd(), true), kTolA);
}

TEST(DcdReader, SampleMatchesMdtraj) {
  const Oracle o = run_oracle("mdtraj", kMdtrajScript, sample_dcd());
  if (!o.ok) GTEST_SKIP() << o.why;
  EXPECT_LE(compare_with(o, sample_dcd(), false), kTolA);
}

TEST(DcdReader, AdkDimsMatchesMDAnalysisAndTrustsTheFileSize) {
  const std::string path = test::shared_trajectory_file("mdanalysis_adk_dims/adk_dims.dcd");
  if (path.empty()) GTEST_SKIP() << "../shared/data/trajectories/mdanalysis_adk_dims/adk_dims.dcd is absent";
  auto r = open_dcd(path);
  EXPECT_EQ(r->atom_count(), 3341u);
  EXPECT_EQ(r->frame_count(), 98u);  // NSET says 500
  EXPECT_NE(r->warning().find("NSET says 500"), std::string::npos) << r->warning();
  EXPECT_NE(r->warning().find("98 complete frames"), std::string::npos) << r->warning();
  EXPECT_EQ(r->warning().find('\n'), std::string::npos);
  TrajectoryFrame f;
  r->read_frame(5, &f);
  EXPECT_EQ(*f.step, 1000 + 5 * 1000);
  const Oracle o = run_oracle("MDAnalysis", kMdaScript, path);
  if (!o.ok) GTEST_SKIP() << o.why;
  EXPECT_LE(compare_with(o, path, true), kTolA);
  const Oracle t = run_oracle("mdtraj", kMdtrajScript, path);
  if (!t.ok) GTEST_SKIP() << t.why;
  EXPECT_LE(compare_with(t, path, false), kTolA);
}

TEST(DcdReader, UnitCellWrittenByMDAnalysis) {
  const std::string py = test::python_with("MDAnalysis");
  if (py.empty()) GTEST_SKIP() << "no python3 with MDAnalysis";
  const std::string dir = test::make_temp_dir("dcd_cell");
  const std::string out = dir + "/cell.dcd";
  // Ten frames of the sample with a cell each: orthogonal, then triclinic ones.
  const char* script = R"PY(
import sys, warnings
warnings.filterwarnings("ignore")
import MDAnalysis as mda
from MDAnalysis.coordinates.DCD import DCDWriter
u = mda.Universe(sys.argv[1], sys.argv[2])
with DCDWriter(sys.argv[3], n_atoms=u.atoms.n_atoms, dt=2.0, nsavc=10, istart=100) as w:
    for ts in u.trajectory:
        k = ts.frame
        u.dimensions = [40.0 + k, 45.0, 50.0, 90.0, 90.0, 90.0] if k < 3 else [40.0 + k, 45.0, 50.0, 80.0 + k, 95.0, 70.0 - k]
        w.write(u.atoms)
)PY";
  const std::string pdb = test::scenes_dir() + "/trajectories/sampletrajectory.pdb";
  const test::PythonRun run = test::run_python(py, script, "'" + pdb + "' '" + sample_dcd() + "' '" + out + "'", dir);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  auto r = open_dcd(out);
  EXPECT_EQ(r->frame_count(), 10u);
  EXPECT_EQ(r->warning(), "");
  TrajectoryFrame f;
  for (size_t k = 0; k < 10; ++k) {
    r->read_frame(k, &f);
    ASSERT_TRUE(f.box.has_value());
    const Vec3d a = f.box->a, b = f.box->b, c = f.box->c;
    const double alpha = k < 3 ? 90 : 80.0 + double(k), beta = k < 3 ? 90 : 95, gamma = k < 3 ? 90 : 70.0 - double(k);
    auto angle = [](const Vec3d& u, const Vec3d& v) {
      return std::acos(dot(u, v) / (length(u) * length(v))) * 180 / kPi;
    };
    EXPECT_NEAR(length(a), 40.0 + double(k), 1e-9);
    EXPECT_NEAR(length(b), 45.0, 1e-9);
    EXPECT_NEAR(length(c), 50.0, 1e-9);
    EXPECT_NEAR(angle(b, c), alpha, 1e-6);
    EXPECT_NEAR(angle(a, c), beta, 1e-6);
    EXPECT_NEAR(angle(a, b), gamma, 1e-6);
    EXPECT_EQ(a.y, 0.0);
    EXPECT_EQ(a.z, 0.0);
    EXPECT_EQ(b.z, 0.0);
    if (k < 3) {
      EXPECT_TRUE(b.x == 0.0 && c.x == 0.0 && c.y == 0.0) << "right angles are exact";
    }
    // MDAnalysis' DCDWriter: delta = dt / nsavc in AKMA, time = (istart + k nsavc) delta.
    EXPECT_EQ(*f.step, 100 + 10 * int64_t(k));
    EXPECT_NEAR(*f.time_ps, (100.0 + 10.0 * double(k)) * 0.2, 1e-5);
  }
  const Oracle o = run_oracle("MDAnalysis", kMdaScript, out);
  ASSERT_TRUE(o.ok) << o.why;
  EXPECT_LE(compare_with(o, out, true), kTolA);
}

// ---- byte order and marker width ----

TEST(DcdReader, BigEndianCopyReadsIdentically) {
  const std::string little = test::read_whole_file(sample_dcd());
  const std::string big = to_big_endian(little);
  ASSERT_EQ(big.size(), little.size());
  ASSERT_NE(big, little);
  const std::string path = write_temp("big", big);
  auto a = open_dcd(sample_dcd());
  auto b = open_dcd(path);
  ASSERT_EQ(b->frame_count(), a->frame_count());
  ASSERT_EQ(b->atom_count(), a->atom_count());
  TrajectoryFrame fa, fb;
  for (size_t k = 0; k < a->frame_count(); ++k) {
    a->read_frame(k, &fa);
    b->read_frame(k, &fb);
    EXPECT_EQ(fa.step, fb.step);
    EXPECT_EQ(fa.time_ps, fb.time_ps);
    for (size_t i = 0; i < fa.position_A.size(); ++i) {
      EXPECT_EQ(fa.position_A[i].x, fb.position_A[i].x);
      EXPECT_EQ(fa.position_A[i].y, fb.position_A[i].y);
      EXPECT_EQ(fa.position_A[i].z, fb.position_A[i].z);
    }
  }
}

TEST(DcdReader, EightByteMarkersBothOrders) {
  const std::string little = test::read_whole_file(sample_dcd());
  for (bool big : {false, true}) {
    std::string wide = with_8_byte_markers(little);
    if (big) {
      // Synthetic: the same content big-endian with 8-byte markers.
      DcdSpec d;
      d.big = true, d.marker = 8, d.natoms = 3, d.istart = 5, d.nsavc = 2;
      for (int k = 0; k < 4; ++k) d.frames.push_back(atoms_of_frame(3, k));
      wide = make_dcd(d);
    }
    const std::string path = write_temp("wide", wide);
    auto r = open_dcd(path);
    TrajectoryFrame f;
    if (!big) {
      auto ref = open_dcd(sample_dcd());
      ASSERT_EQ(r->frame_count(), 10u);
      TrajectoryFrame g;
      for (size_t k = 0; k < 10; ++k) {
        r->read_frame(k, &f);
        ref->read_frame(k, &g);
        for (size_t i = 0; i < 115; ++i) EXPECT_EQ(f.position_A[i].z, g.position_A[i].z);
      }
    } else {
      ASSERT_EQ(r->frame_count(), 4u);
      r->read_frame(3, &f);
      EXPECT_EQ(f.position_A[2].x, 2.75);
      EXPECT_EQ(*f.step, 5 + 3 * 2);
    }
  }
}

// ---- synthetic layouts ----

TEST(DcdReader, XplorDeltaIsADouble) {
  DcdSpec d;
  d.version = 0, d.natoms = 4, d.istart = 10, d.nsavc = 5, d.delta = 0.123456789012;
  for (int k = 0; k < 3; ++k) d.frames.push_back(atoms_of_frame(4, k));
  auto r = open_dcd(write_temp("xplor", make_dcd(d)));
  TrajectoryFrame f;
  r->read_frame(2, &f);
  EXPECT_EQ(*f.step, 20);
  EXPECT_DOUBLE_EQ(*f.time_ps, 20 * 0.123456789012 * kAkmaTimePs);
  EXPECT_EQ(f.position_A[3].y, -1.5);
}

TEST(DcdReader, ZeroDeltaGivesNoTime) {
  DcdSpec d;
  d.natoms = 2, d.delta = 0;
  d.frames.push_back(atoms_of_frame(2, 0));
  auto r = open_dcd(write_temp("nodelta", make_dcd(d)));
  TrajectoryFrame f;
  r->read_frame(0, &f);
  EXPECT_FALSE(f.time_ps.has_value());
  EXPECT_EQ(*f.step, 0);
}

TEST(DcdReader, FourthDimensionIsSkipped) {
  DcdSpec d;
  d.four_d = true, d.natoms = 5;
  for (int k = 0; k < 3; ++k) d.frames.push_back(atoms_of_frame(5, k));
  auto r = open_dcd(write_temp("fourd", make_dcd(d)));
  ASSERT_EQ(r->frame_count(), 3u);
  TrajectoryFrame f;
  r->read_frame(2, &f);
  EXPECT_EQ(f.position_A[4].x, 4.5);
  EXPECT_EQ(f.position_A[4].z, 102.0);
}

TEST(DcdReader, FixedAtomsKeepTheFirstFramesPositions) {
  for (bool big : {false, true}) {
    DcdSpec d;
    d.big = big, d.natoms = 5, d.free_atoms = {2, 5};
    d.frames.push_back(atoms_of_frame(5, 0));
    for (int k = 1; k < 4; ++k) d.frames.push_back({{9.0f * k, 1.0f, 2.0f}, {-9.0f * k, 3.0f, 4.0f}});
    auto r = open_dcd(write_temp("fixed", make_dcd(d)));
    ASSERT_EQ(r->atom_count(), 5u);
    ASSERT_EQ(r->frame_count(), 4u);
    EXPECT_EQ(r->warning(), "");
    TrajectoryFrame f;
    r->read_frame(3, &f);
    const auto first = atoms_of_frame(5, 0);
    for (size_t i : {size_t(0), size_t(2), size_t(3)}) EXPECT_EQ(f.position_A[i].x, first[i][0]) << i;
    EXPECT_EQ(f.position_A[1].x, 27.0);
    EXPECT_EQ(f.position_A[4].x, -27.0);
    EXPECT_EQ(f.position_A[4].z, 4.0);
    r->read_frame(0, &f);
    EXPECT_EQ(f.position_A[4].x, 4.0);
  }
}

TEST(DcdReader, BadFreeAtomIndexIsRefused) {
  DcdSpec d;
  d.natoms = 3, d.free_atoms = {1, 7};
  d.frames.push_back(atoms_of_frame(3, 0));
  d.frames.push_back({{1, 2, 3}, {4, 5, 6}});
  const std::string e = error_of(write_temp("badfree", make_dcd(d)));
  EXPECT_NE(e.find("free-atom index 7"), std::string::npos) << e;
}

TEST(DcdReader, UnitCellConventions) {
  DcdSpec d;
  d.cell = true, d.natoms = 2;
  const double c60 = std::cos(60 * kPi / 180);
  // As stored: A, gamma, B, beta, alpha, C.
  d.cells = {{10, 0, 20, 0, 0, 30},             // cosines of right angles
             {10, c60, 20, 0, 0, 30},           // cosines, gamma 60
             {10, 60, 20, 90, 90, 30},          // degrees (NAMD 2.5)
             {10, -5, 20, 0, 0, 30},            // box matrix (negative entry)
             {0, 0, 0, 0, 0, 0}};               // no box
  for (size_t k = 0; k < d.cells.size(); ++k) d.frames.push_back(atoms_of_frame(2, int(k)));
  auto r = open_dcd(write_temp("cells", make_dcd(d)));
  TrajectoryFrame f;
  r->read_frame(0, &f);
  ASSERT_TRUE(f.box);
  EXPECT_EQ(f.box->a.x, 10);
  EXPECT_EQ(f.box->b.x, 0);
  EXPECT_EQ(f.box->b.y, 20);
  EXPECT_EQ(f.box->c.z, 30);
  for (size_t k : {size_t(1), size_t(2)}) {
    r->read_frame(k, &f);
    ASSERT_TRUE(f.box);
    EXPECT_NEAR(f.box->b.x, 10, 1e-9) << k;  // 20 cos 60
    EXPECT_NEAR(f.box->b.y, 20 * std::sin(60 * kPi / 180), 1e-9) << k;
    EXPECT_NEAR(f.box->c.z, 30, 1e-9) << k;
  }
  // Box matrix: e1 (10, -5, 0), e2 (-5, 20, 0), e3 (0, 0, 30).
  r->read_frame(3, &f);
  ASSERT_TRUE(f.box);
  EXPECT_NEAR(length(f.box->a), std::sqrt(125.0), 1e-9);
  EXPECT_NEAR(length(f.box->b), std::sqrt(425.0), 1e-9);
  EXPECT_NEAR(dot(f.box->a, f.box->b), -150.0, 1e-9);
  EXPECT_NEAR(length(f.box->c), 30, 1e-9);
  r->read_frame(4, &f);
  EXPECT_FALSE(f.box.has_value());
  // MDAnalysis reads the same cells.
  const Oracle o = run_oracle("MDAnalysis", kMdaScript, r->path());
  if (!o.ok) GTEST_SKIP() << o.why;
  EXPECT_LE(compare_with(o, r->path(), true), kTolA);
}

TEST(DcdReader, InvalidUnitCellIsAnInputError) {
  DcdSpec d;
  d.cell = true, d.natoms = 2;
  d.cells = {{10, 0, 20, 0, 0, 30}, {10, 0.9, 20, 0.9, -0.9, 30}, {10, 0, std::nan(""), 0, 0, 30}};
  for (size_t k = 0; k < d.cells.size(); ++k) d.frames.push_back(atoms_of_frame(2, int(k)));
  const std::string path = write_temp("badcell", make_dcd(d));
  EXPECT_EQ(error_of(path, 0), "");
  std::string e = error_of(path, 1);
  EXPECT_NE(e.find("frame 1 at byte"), std::string::npos) << e;
  EXPECT_NE(e.find("do not make a box"), std::string::npos) << e;
  e = error_of(path, 2);
  EXPECT_NE(e.find("not finite"), std::string::npos) << e;
}

// ---- damaged and hostile files ----

TEST(DcdReader, TruncatedFileKeepsTheCompleteFrames) {
  const std::string b = test::read_whole_file(sample_dcd());
  // Frame size: 3 records of 115 floats.
  const size_t frame = 3 * (115 * 4 + 8);
  const std::string path = write_temp("trunc", b.substr(0, b.size() - frame / 2));
  auto r = open_dcd(path);
  EXPECT_EQ(r->frame_count(), 9u);
  EXPECT_NE(r->warning().find("truncated at byte " + std::to_string(b.size() - frame / 2) + " after 9 complete frames"),
            std::string::npos)
      << r->warning();
  EXPECT_NE(r->warning().find("NSET says 10"), std::string::npos) << r->warning();
  TrajectoryFrame f;
  r->read_frame(8, &f);
  const std::string e = error_of(path, 9);
  EXPECT_NE(e.find("frame 9 requested, but the file has 9 frames"), std::string::npos) << e;
  // Inside frame 0 or the header: no complete frame.
  const size_t header = b.size() - 10 * frame;
  for (size_t cut : {header + frame - 1, header - 3, size_t(100), size_t(7)}) {
    const std::string e2 = error_of(write_temp("trunc0", b.substr(0, cut)));
    EXPECT_FALSE(e2.empty()) << cut;
    EXPECT_EQ(e2.find('\n'), std::string::npos) << e2;
  }
  const std::string e3 = error_of(write_temp("trunc0", b.substr(0, header + frame - 1)));
  EXPECT_NE(e3.find("no complete frame"), std::string::npos) << e3;
}

TEST(DcdReader, WrongRecordMarkerNamesFrameAndByte) {
  std::string b = test::read_whole_file(sample_dcd());
  const size_t frame = 3 * (115 * 4 + 8);
  const size_t header = b.size() - 10 * frame;
  const size_t y_marker = header + 3 * frame + (115 * 4 + 8);  // frame 3, the Y record
  put32(b, y_marker, 999);
  const std::string path = write_temp("marker", b);
  auto r = open_dcd(path);
  TrajectoryFrame f;
  r->read_frame(2, &f);
  r->read_frame(4, &f);
  const std::string e = error_of(path, 3);
  EXPECT_EQ(e, path + ": frame 3 at byte " + std::to_string(y_marker) + ": record marker 999, expected 460");
  // A bad trailing marker of the last frame's Z record.
  std::string c = test::read_whole_file(sample_dcd());
  put32(c, c.size() - 4, 0xffffffffu);
  const std::string path2 = write_temp("marker2", c);
  EXPECT_EQ(error_of(path2, 9), path2 + ": frame 9 at byte " + std::to_string(c.size() - 4) + ": record marker -1, expected 460");
  // Frame 0's markers are checked on open.
  std::string d = test::read_whole_file(sample_dcd());
  put32(d, header, 4);
  const std::string e3 = error_of(write_temp("marker3", d));
  EXPECT_NE(e3.find("frame 0 at byte " + std::to_string(header) + ": record marker 4, expected 460"), std::string::npos) << e3;
}

TEST(DcdReader, NsetLargerThanTheFile) {
  std::string b = test::read_whole_file(sample_dcd());
  put32(b, 8, 500);  // ICNTRL[0]
  auto r = open_dcd(write_temp("nset", b));
  EXPECT_EQ(r->frame_count(), 10u);
  EXPECT_EQ(r->warning(), "the header's NSET says 500 frames, the file holds 10 complete frames");
}

TEST(DcdReader, HostileHeaders) {
  const std::string b = test::read_whole_file(sample_dcd());
  auto patched = [&](size_t at, uint32_t v) {
    std::string c = b;
    put32(c, at, v);
    return error_of(write_temp("hostile", c));
  };
  // NATOM: the record after the title (84-byte header: 92 bytes; title: 8 + 164).
  const size_t natom_at = 92 + 8 + 164 + 4;
  ASSERT_EQ(get32(b, natom_at), 115u);
  std::string e = patched(natom_at, 0x7fffffff);
  EXPECT_NE(e.find("no complete frame: NATOM 2147483647"), std::string::npos) << e;
  e = patched(natom_at, 0x80000000u);
  EXPECT_NE(e.find("NATOM -2147483648"), std::string::npos) << e;
  e = patched(natom_at, 116);
  EXPECT_NE(e.find("record marker 460, expected 464"), std::string::npos) << e;
  // NTITLE disagreeing with its record, and an absurd one.
  e = patched(92 + 4, 3);
  EXPECT_NE(e.find("title record marker 164"), std::string::npos) << e;
  e = patched(92, 0x7ffffff4);
  EXPECT_FALSE(e.empty());
  // NAMNF beyond NATOM; the first marker; the CORD tag; the header's closing marker.
  e = patched(4 + 4 + 8 * 4, 1000);
  EXPECT_NE(e.find("NAMNF 1000"), std::string::npos) << e;
  e = patched(0, 85);
  EXPECT_NE(e.find("not a DCD trajectory"), std::string::npos) << e;
  e = patched(4, 0x444c4556);  // "VELD"
  EXPECT_NE(e.find("velocities"), std::string::npos) << e;
  e = patched(88, 80);
  EXPECT_NE(e.find("record marker 80, expected 84"), std::string::npos) << e;
  for (const std::string& msg : {e}) EXPECT_EQ(msg.find('\n'), std::string::npos);
  // Not a file.
  e = error_of(test::scenes_dir());
  EXPECT_NE(e.find("folder"), std::string::npos) << e;
  e = error_of(test::scenes_dir() + "/nonexistent.dcd");
  EXPECT_NE(e.find("cannot open"), std::string::npos) << e;
}

TEST(DcdReader, BadCoordinatesAreRefused) {
  const std::string b = test::read_whole_file(sample_dcd());
  const size_t frame = 3 * (115 * 4 + 8);
  const size_t header = b.size() - 10 * frame;
  auto with_float = [&](size_t at, float v) {
    std::string c = b;
    std::memcpy(&c[at], &v, 4);
    return write_temp("coord", c);
  };
  const size_t y5 = header + 2 * frame + (115 * 4 + 8) + 4 + 4 * 5;  // frame 2, atom 6, y
  std::string e = error_of(with_float(y5, std::nanf("")), 2);
  EXPECT_NE(e.find("frame 2 at byte " + std::to_string(header + 2 * frame) + ": atom 6 has a non-finite y coordinate"),
            std::string::npos)
      << e;
  e = error_of(with_float(y5, 2e7f), 2);
  EXPECT_NE(e.find("atom 6 has an absurd y coordinate 2e+07 A"), std::string::npos) << e;
  e = error_of(with_float(y5, -std::numeric_limits<float>::infinity()), 2);
  EXPECT_NE(e.find("non-finite"), std::string::npos) << e;
}

// Random damage to the sample: every outcome is frames read or a one-line InputError.
TEST(DcdReader, RandomDamageGivesInputErrorsOnly) {
  const std::string b = test::read_whole_file(sample_dcd());
  std::mt19937 rng(12345);
  const std::string dir = test::make_temp_dir("dcd_damage");
  int errors = 0;
  for (int iter = 0; iter < 400; ++iter) {
    std::string c = b;
    const int flips = 1 + int(rng() % 4);
    for (int i = 0; i < flips; ++i) {
      // Mostly in the header and record markers, where the structure is.
      const size_t at = rng() % 3 == 0 ? rng() % 400 : rng() % c.size();
      c[at] = char(rng());
    }
    if (rng() % 5 == 0) c.resize(rng() % c.size());
    const std::string path = dir + "/d.dcd";
    test::write_file(path, c);
    try {
      auto r = open_dcd(path);
      TrajectoryFrame f;
      for (size_t k = 0; k < r->frame_count() && k < 20; ++k) {
        try {
          r->read_frame(k, &f);
          ASSERT_EQ(f.position_A.size(), r->atom_count());
        } catch (const InputError& e) {
          ++errors;
          ASSERT_EQ(std::string(e.what()).find('\n'), std::string::npos);
        }
      }
    } catch (const InputError& e) {
      ++errors;
      ASSERT_EQ(std::string(e.what()).rfind(path + ": ", 0), 0u) << e.what();
      ASSERT_EQ(std::string(e.what()).find('\n'), std::string::npos);
    }
  }
  EXPECT_GT(errors, 0);
}

// Frames per second for adk_dims.dcd, Ocular vs MDAnalysis in the same run (printed).
TEST(DcdReader, ReadSpeedAgainstMDAnalysis) {
  const std::string path = test::shared_trajectory_file("mdanalysis_adk_dims/adk_dims.dcd");
  if (path.empty()) GTEST_SKIP() << "adk_dims.dcd is absent";
  auto r = open_dcd(path);
  TrajectoryFrame f;
  const int passes = 20;
  const auto t0 = std::chrono::steady_clock::now();
  for (int p = 0; p < passes; ++p)
    for (size_t k = 0; k < r->frame_count(); ++k) r->read_frame(k, &f);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double ours = double(passes * r->frame_count()) / s;
  std::printf("[ DCD speed ] ocular: %.0f frames/s (%zu atoms)\n", ours, r->atom_count());
  const std::string py = test::python_with("MDAnalysis");
  if (py.empty()) GTEST_SKIP() << "no python3 with MDAnalysis";
  const std::string dir = test::make_temp_dir("dcd_speed");
  const char* script = R"PY(
import sys, time, warnings
warnings.filterwarnings("ignore")
from MDAnalysis.coordinates.DCD import DCDReader
r = DCDReader(sys.argv[1])
t = time.perf_counter()
n = 0
for p in range(20):
    for ts in r:
        n += 1
print(n / (time.perf_counter() - t))
)PY";
  const test::PythonRun run = test::run_python(py, script, "'" + path + "'", dir);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  std::printf("[ DCD speed ] MDAnalysis: %.0f frames/s\n", std::stod(test::read_whole_file(dir + "/oracle.out")));
}
