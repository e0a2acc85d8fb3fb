// The DCD reader (dcd_reader.h): header and frame records read with explicit byte order
// and bounds, every record marker compared with the length the header implies.
#include "common/traj/dcd_reader.h"

#include <sys/stat.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <vector>

#include "common/base/error.h"
#include "common/base/resource_limits.h"

namespace ocular {
namespace {

constexpr double kMaxAbsCoordA = 1e7;  // as structure_io.h's kMaxAbsCoordinateA
constexpr double kPi = 3.14159265358979323846;

uint32_t load_u32(const unsigned char* p, bool big) {
  return big ? uint32_t(p[0]) << 24 | uint32_t(p[1]) << 16 | uint32_t(p[2]) << 8 | uint32_t(p[3])
             : uint32_t(p[3]) << 24 | uint32_t(p[2]) << 16 | uint32_t(p[1]) << 8 | uint32_t(p[0]);
}
uint64_t load_u64(const unsigned char* p, bool big) {
  const uint64_t a = load_u32(p, big), b = load_u32(p + 4, big);
  return big ? a << 32 | b : b << 32 | a;
}
int32_t load_i32(const unsigned char* p, bool big) {
  const uint32_t u = load_u32(p, big);
  int32_t v;
  std::memcpy(&v, &u, 4);
  return v;
}
float load_f32(const unsigned char* p, bool big) {
  const uint32_t u = load_u32(p, big);
  float v;
  std::memcpy(&v, &u, 4);
  return v;
}
double load_f64(const unsigned char* p, bool big) {
  const uint64_t u = load_u64(p, big);
  double v;
  std::memcpy(&v, &u, 8);
  return v;
}

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

class DcdReader final : public TrajectoryReader {
 public:
  explicit DcdReader(const std::string& path);
  const std::string& path() const override { return path_; }
  const char* format() const override { return "dcd"; }
  size_t atom_count() const override { return natoms_; }
  size_t frame_count() const override { return frames_; }
  void read_frame(size_t k, TrajectoryFrame* out) override;
  const std::string& warning() const override { return warning_; }

 private:
  [[noreturn]] void fail(const std::string& msg) const { throw InputError(path_ + ": " + msg); }
  [[noreturn]] void fail_frame(size_t k, uint64_t offset, const std::string& msg) const {
    fail("frame " + std::to_string(k) + " at byte " + std::to_string(offset) + ": " + msg);
  }
  // Reads [offset, offset + n) of the file; InputError "what" if it is not all there.
  void read_at(uint64_t offset, size_t n, unsigned char* buf, const std::string& what);
  // The record marker at p (marker_bytes_ wide), as a signed number for messages.
  int64_t marker(const unsigned char* p) const {
    return marker_bytes_ == 4 ? int64_t(load_i32(p, big_)) : int64_t(load_u64(p, big_));
  }
  void read_header();
  void index_frames();
  uint64_t frame_offset(size_t k) const {
    return k == 0 ? header_bytes_ : header_bytes_ + first_frame_bytes_ + uint64_t(k - 1) * frame_bytes_;
  }
  // Checks the markers of frame k (read into buf_) and, with out, fills it.
  void parse_frame(size_t k, uint64_t offset, TrajectoryFrame* out);
  void convert_cell(size_t k, uint64_t offset, const double u[6], std::optional<UnitCell>* box) const;

  std::string path_;
  std::string warning_;
  std::unique_ptr<FILE, int (*)(FILE*)> file_{nullptr, &std::fclose};
  uint64_t file_size_ = 0;
  bool big_ = false;          // big-endian file
  size_t marker_bytes_ = 4;   // Fortran record marker width, 4 or 8
  bool charmm_ = false;
  bool has_cell_ = false;
  bool has_4d_ = false;
  int32_t nset_ = 0, istart_ = 0, nsavc_ = 0;
  double delta_akma_ = 0;     // DELTA, AKMA time units
  size_t natoms_ = 0;
  size_t nfree_ = 0;          // atoms stored in frames after the first
  std::vector<uint32_t> free_atoms_;  // 0-based indices of the free atoms (fixed-atom files)
  std::vector<Vec3d> frame0_A_;       // frame 0's positions (fixed-atom files)
  uint64_t header_bytes_ = 0, first_frame_bytes_ = 0, frame_bytes_ = 0;
  size_t frames_ = 0;
  std::vector<unsigned char> buf_;    // one frame's bytes
};

DcdReader::DcdReader(const std::string& path) : path_(path) {
  file_.reset(std::fopen(path.c_str(), "rb"));
  if (!file_) fail(std::string("cannot open trajectory: ") + std::strerror(errno));
  struct stat st {};
  if (fstat(fileno(file_.get()), &st) != 0) fail(std::string("cannot stat trajectory: ") + std::strerror(errno));
  if (S_ISDIR(st.st_mode)) fail("is a folder, not a DCD trajectory");
  if (!S_ISREG(st.st_mode)) fail("not a regular file (a DCD trajectory is read with random access)");
  file_size_ = uint64_t(st.st_size);
  read_header();
  index_frames();
}

void DcdReader::read_at(uint64_t offset, size_t n, unsigned char* buf, const std::string& what) {
  if (offset > file_size_ || n > file_size_ - offset)
    fail(what + ": the file ends at byte " + std::to_string(file_size_) + ", before byte " +
         std::to_string(offset + n));
  if (offset > uint64_t(std::numeric_limits<off_t>::max()) ||
      fseeko(file_.get(), off_t(offset), SEEK_SET) != 0)
    fail(what + ": cannot seek to byte " + std::to_string(offset) + ": " + std::strerror(errno));
  const size_t got = std::fread(buf, 1, n, file_.get());
  if (got != n) {
    if (std::ferror(file_.get())) fail(what + ": read error: " + std::strerror(errno));
    fail(what + ": the file ends at byte " + std::to_string(offset + got) +
         " (shorter than when it was opened)");
  }
}

void DcdReader::read_header() {
  unsigned char head[16] = {};
  if (file_size_ < 16) fail("not a DCD trajectory: only " + std::to_string(file_size_) + " bytes");
  read_at(0, 16, head, "reading the DCD header");
  // The first record holds 84 bytes: its marker tells the byte order and marker width.
  if (load_u32(head, false) == 84 && std::memcmp(head + 4, "CORD", 4) == 0) {
    big_ = false, marker_bytes_ = 4;
  } else if (load_u32(head, true) == 84 && std::memcmp(head + 4, "CORD", 4) == 0) {
    big_ = true, marker_bytes_ = 4;
  } else if (load_u64(head, false) == 84 && std::memcmp(head + 8, "CORD", 4) == 0) {
    big_ = false, marker_bytes_ = 8;
  } else if (load_u64(head, true) == 84 && std::memcmp(head + 8, "CORD", 4) == 0) {
    big_ = true, marker_bytes_ = 8;
  } else if (std::memcmp(head + 4, "VELD", 4) == 0 || std::memcmp(head + 8, "VELD", 4) == 0) {
    fail("a DCD of velocities (VELD), not of coordinates (CORD)");
  } else {
    fail("not a DCD trajectory: no record marker 84 followed by \"CORD\" at its start");
  }
  const size_t m = marker_bytes_;
  const std::string where = "header";

  // Record 1: "CORD" + ICNTRL[20].
  std::vector<unsigned char> rec(84 + 2 * m);
  read_at(0, rec.size(), rec.data(), "truncated DCD header");
  if (marker(rec.data() + m + 84) != 84)
    fail("header at byte " + std::to_string(m + 84) + ": record marker " +
         std::to_string(marker(rec.data() + m + 84)) + ", expected 84");
  const unsigned char* icntrl = rec.data() + m + 4;
  auto ic = [&](int i) { return load_i32(icntrl + 4 * i, big_); };
  nset_ = ic(0);
  istart_ = ic(1);
  nsavc_ = ic(2);
  const int32_t namnf = ic(8);
  const int32_t version = ic(19);
  charmm_ = version != 0;
  if (charmm_) {
    has_cell_ = ic(10) != 0;
    has_4d_ = ic(11) == 1;
    delta_akma_ = double(load_f32(icntrl + 4 * 9, big_));
  } else {
    delta_akma_ = load_f64(icntrl + 4 * 9, big_);  // X-PLOR: a double over ICNTRL[9..10]
  }
  uint64_t pos = rec.size();

  // Record 2: NTITLE + NTITLE lines of 80 bytes.
  unsigned char buf[32];  // the largest piece read: the NATOM record, 2 * 8 + 4 bytes
  read_at(pos, m + 4, buf, "truncated DCD header (title record)");
  const int64_t title_len = marker(buf);
  const int32_t ntitle = load_i32(buf + m, big_);
  if (ntitle < 0 || title_len != 4 + 80 * int64_t(ntitle))
    fail("header at byte " + std::to_string(pos) + ": title record marker " + std::to_string(title_len) +
         ", expected 4 + 80 * NTITLE (NTITLE " + std::to_string(ntitle) + ")");
  if (uint64_t(title_len) + 2 * m > file_size_ - pos)
    fail("truncated DCD header: the title record (" + std::to_string(title_len) + " bytes) runs past the end of the file");
  pos += m + uint64_t(title_len);
  read_at(pos, m, buf, "truncated DCD header (title record)");
  if (marker(buf) != title_len)
    fail("header at byte " + std::to_string(pos) + ": record marker " + std::to_string(marker(buf)) +
         ", expected " + std::to_string(title_len));
  pos += m;

  // Record 3: NATOM.
  read_at(pos, 2 * m + 4, buf, "truncated DCD header (NATOM record)");
  if (marker(buf) != 4)
    fail("header at byte " + std::to_string(pos) + ": record marker " + std::to_string(marker(buf)) +
         ", expected 4 (the NATOM record)");
  if (marker(buf + m + 4) != 4)
    fail("header at byte " + std::to_string(pos + m + 4) + ": record marker " +
         std::to_string(marker(buf + m + 4)) + ", expected 4");
  const int32_t natom = load_i32(buf + m, big_);
  pos += 2 * m + 4;
  if (natom <= 0) fail("header: NATOM " + std::to_string(natom) + " (no atoms)");
  if (namnf < 0 || namnf > natom)
    fail("header: NAMNF " + std::to_string(namnf) + " fixed atoms of NATOM " + std::to_string(natom));
  natoms_ = size_t(natom);
  nfree_ = natoms_ - size_t(namnf);

  // Every frame holds 12 bytes an atom (frame 0 all atoms): NATOM is bounded by the size.
  const uint64_t cell_bytes = has_cell_ ? 48 + 2 * m : 0;
  const uint64_t records = has_4d_ ? 4 : 3;
  first_frame_bytes_ = cell_bytes + records * (4 * uint64_t(natoms_) + 2 * m);
  frame_bytes_ = cell_bytes + records * (4 * uint64_t(nfree_) + 2 * m);
  const uint64_t free_list_bytes = namnf > 0 ? 4 * uint64_t(nfree_) + 2 * m : 0;
  if (first_frame_bytes_ + free_list_bytes > file_size_ - pos)
    fail("no complete frame: NATOM " + std::to_string(natoms_) + " needs " +
         std::to_string(first_frame_bytes_ + free_list_bytes) + " bytes after byte " + std::to_string(pos) +
         ", the file has " + std::to_string(file_size_ - pos));
  // Positions, the float buffer, the fixed atoms' positions and indices.
  check_memory(double(natoms_) * (sizeof(Vec3d) * 2 + 16 + 4) + double(first_frame_bytes_),
               path_ + ": DCD of " + std::to_string(natoms_) + " atoms");

  // Record 4 (fixed atoms): the free atoms' 1-based indices.
  if (namnf > 0) {
    std::vector<unsigned char> list(static_cast<size_t>(free_list_bytes));
    read_at(pos, list.size(), list.data(), "truncated DCD header (free-atom record)");
    const int64_t want = int64_t(4 * nfree_);
    if (marker(list.data()) != want || marker(list.data() + m + 4 * nfree_) != want)
      fail("header at byte " + std::to_string(pos) + ": free-atom record markers " +
           std::to_string(marker(list.data())) + " and " + std::to_string(marker(list.data() + m + 4 * nfree_)) +
           ", expected " + std::to_string(want) + " (NATOM - NAMNF = " + std::to_string(nfree_) + " indices)");
    free_atoms_.resize(nfree_);
    std::vector<bool> seen(natoms_, false);
    for (size_t i = 0; i < nfree_; ++i) {
      const int32_t idx = load_i32(list.data() + m + 4 * i, big_);
      if (idx < 1 || size_t(idx) > natoms_ || seen[size_t(idx - 1)])
        fail("header: free-atom index " + std::to_string(idx) + " (entry " + std::to_string(i + 1) + ") is " +
             (idx < 1 || size_t(idx) > natoms_ ? "outside 1.." + std::to_string(natoms_) : std::string("repeated")));
      seen[size_t(idx - 1)] = true;
      free_atoms_[i] = uint32_t(idx - 1);
    }
    pos += free_list_bytes;
  }
  header_bytes_ = pos;
}

void DcdReader::index_frames() {
  const uint64_t body = file_size_ - header_bytes_;  // >= first_frame_bytes_ (read_header)
  const uint64_t later = (body - first_frame_bytes_) / frame_bytes_;
  if (later >= uint64_t(std::numeric_limits<size_t>::max()))
    fail("too many frames");
  frames_ = size_t(later) + 1;
  const uint64_t end = frame_offset(frames_);
  std::string w;
  if (nset_ < 0 || uint64_t(nset_) != frames_)
    w = "the header's NSET says " + std::to_string(nset_) + " frames, the file holds " +
        std::to_string(frames_) + " complete frames";
  if (end < file_size_) {
    if (!w.empty()) w += "; ";
    w += "truncated at byte " + std::to_string(file_size_) + " after " + std::to_string(frames_) +
         " complete frames (a partial frame of " + std::to_string(file_size_ - end) + " bytes is ignored)";
  }
  warning_ = w;

  // Frame 0 is read now: its record layout is checked once, and in fixed-atom files it
  // holds the fixed atoms' positions for every later frame.
  buf_.resize(size_t(first_frame_bytes_));
  read_at(header_bytes_, buf_.size(), buf_.data(), "frame 0 at byte " + std::to_string(header_bytes_));
  if (nfree_ < natoms_) {
    TrajectoryFrame f;
    parse_frame(0, header_bytes_, &f);
    frame0_A_ = std::move(f.position_A);
  } else {
    parse_frame(0, header_bytes_, nullptr);
  }
}

void DcdReader::convert_cell(size_t k, uint64_t offset, const double u[6], std::optional<UnitCell>* box) const {
  auto bad = [&](const std::string& why) {
    fail_frame(k, offset, "unit cell (" + num(u[0]) + ", " + num(u[1]) + ", " + num(u[2]) + ", " + num(u[3]) +
                              ", " + num(u[4]) + ", " + num(u[5]) + "): " + why);
  };
  for (int i = 0; i < 6; ++i)
    if (!std::isfinite(u[i])) bad("not finite");
  // Stored as A, gamma, B, beta, alpha, C.
  double len[3] = {u[0], u[2], u[5]};
  double ang[3] = {u[4], u[3], u[1]};  // alpha, beta, gamma
  if (len[0] == 0 && len[1] == 0 && len[2] == 0) {
    box->reset();
    return;
  }
  auto in_unit = [](double v) { return v >= -1.0 && v <= 1.0; };
  if (in_unit(ang[0]) && in_unit(ang[1]) && in_unit(ang[2])) {
    // Cosines (CHARMM, NAMD > 2.5); 90 - asin keeps right angles exact.
    for (double& a : ang) a = 90.0 - std::asin(a) * 180.0 / kPi;
  } else if (len[0] < 0 || len[1] < 0 || len[2] < 0 || ang[0] < 0 || ang[1] < 0 || ang[2] < 0 ||
             ang[0] > 180 || ang[1] > 180 || ang[2] > 180) {
    // New CHARMM: the lower triangle of the symmetric box matrix (MDAnalysis' reading).
    const Vec3d e1(u[0], u[1], u[3]), e2(u[1], u[2], u[4]), e3(u[3], u[4], u[5]);
    const Vec3d* e[3] = {&e1, &e2, &e3};
    for (int i = 0; i < 3; ++i) len[i] = std::sqrt(dot(*e[i], *e[i]));
    if (!(len[0] > 0 && len[1] > 0 && len[2] > 0)) bad("a box matrix with a zero edge");
    auto angle = [](const Vec3d& a, const Vec3d& b, double la, double lb) {
      return std::acos(std::max(-1.0, std::min(1.0, dot(a, b) / (la * lb)))) * 180.0 / kPi;
    };
    ang[0] = angle(e2, e3, len[1], len[2]);
    ang[1] = angle(e1, e3, len[0], len[2]);
    ang[2] = angle(e1, e2, len[0], len[1]);
  }  // else: angles in degrees (NAMD 2.5)
  for (int i = 0; i < 3; ++i) {
    if (!(len[i] > 0)) bad("an edge length is not positive");
    if (len[i] > kMaxAbsCoordA) bad("an edge is longer than 1e7 A");
    if (!(ang[i] > 0 && ang[i] < 180)) bad("an angle is outside (0, 180) degrees");
  }
  // Edge vectors: a along x, b in the xy plane (exact values for right angles).
  auto cos_deg = [](double a) { return a == 90.0 ? 0.0 : std::cos(a * kPi / 180.0); };
  const double ca = cos_deg(ang[0]), cb = cos_deg(ang[1]), cg = cos_deg(ang[2]);
  const double sg = ang[2] == 90.0 ? 1.0 : std::sin(ang[2] * kPi / 180.0);
  UnitCell c;
  c.a = Vec3d(len[0], 0, 0);
  c.b = Vec3d(len[1] * cg, len[1] * sg, 0);
  const double cx = len[2] * cb, cy = len[2] * (ca - cb * cg) / sg;
  const double cz2 = len[2] * len[2] - cx * cx - cy * cy;
  if (!(cz2 > 0)) bad("the angles do not make a box");
  c.c = Vec3d(cx, cy, std::sqrt(cz2));
  *box = c;
}

void DcdReader::parse_frame(size_t k, uint64_t offset, TrajectoryFrame* out) {
  const size_t m = marker_bytes_;
  const unsigned char* d = buf_.data();
  size_t pos = 0;
  // Checks the record of `len` bytes at pos; returns its payload and moves past it.
  auto record = [&](uint64_t len) {
    const int64_t got = marker(d + pos);
    if (got != int64_t(len))
      fail_frame(k, offset + pos, "record marker " + std::to_string(got) + ", expected " + std::to_string(len));
    const int64_t tail = marker(d + pos + m + len);
    if (tail != int64_t(len))
      fail_frame(k, offset + pos + m + len,
                 "record marker " + std::to_string(tail) + ", expected " + std::to_string(len));
    const unsigned char* payload = d + pos + m;
    pos += 2 * m + size_t(len);
    return payload;
  };
  const bool all = k == 0 || nfree_ == natoms_;
  const size_t n = all ? natoms_ : nfree_;
  double cell[6] = {};
  if (has_cell_) {
    const unsigned char* p = record(48);
    for (int i = 0; i < 6; ++i) cell[i] = load_f64(p + 8 * i, big_);
  }
  const unsigned char* xyz[3];
  for (int c = 0; c < 3; ++c) xyz[c] = record(4 * uint64_t(n));
  if (has_4d_) record(4 * uint64_t(n));
  if (!out) return;

  out->box.reset();
  if (has_cell_) convert_cell(k, offset, cell, &out->box);
  out->position_A.resize(natoms_);
  if (!all) std::copy(frame0_A_.begin(), frame0_A_.end(), out->position_A.begin());
  for (size_t i = 0; i < n; ++i) {
    const size_t atom = all ? i : free_atoms_[i];
    Vec3d p(load_f32(xyz[0] + 4 * i, big_), load_f32(xyz[1] + 4 * i, big_), load_f32(xyz[2] + 4 * i, big_));
    for (int c = 0; c < 3; ++c) {
      if (!std::isfinite(p[c]) || std::fabs(p[c]) > kMaxAbsCoordA)
        fail_frame(k, offset, "atom " + std::to_string(atom + 1) + " has " +
                                  (std::isfinite(p[c]) ? "an absurd " : "a non-finite ") + "xyz"[c] +
                                  std::string(" coordinate ") + num(p[c]) +
                                  (std::isfinite(p[c]) ? " A (beyond 1e7 A)" : ""));
    }
    out->position_A[atom] = p;
  }
  const int64_t step = int64_t(istart_) + int64_t(k) * int64_t(nsavc_);
  out->step = step;
  if (std::isfinite(delta_akma_) && delta_akma_ != 0)
    out->time_ps = double(step) * delta_akma_ * kAkmaTimePs;
  else
    out->time_ps.reset();
}

void DcdReader::read_frame(size_t k, TrajectoryFrame* out) {
  if (k >= frames_)
    fail("frame " + std::to_string(k) + " requested, but the file has " + std::to_string(frames_) +
         (frames_ == 1 ? " frame" : " frames"));
  const uint64_t offset = frame_offset(k);
  const uint64_t size = (k == 0 || nfree_ == natoms_) ? first_frame_bytes_ : frame_bytes_;
  buf_.resize(size_t(size));
  read_at(offset, buf_.size(), buf_.data(), "frame " + std::to_string(k) + " at byte " + std::to_string(offset));
  parse_frame(k, offset, out);
}

}  // namespace

std::unique_ptr<TrajectoryReader> open_dcd(const std::string& path) {
  return std::make_unique<DcdReader>(path);
}

}  // namespace ocular
