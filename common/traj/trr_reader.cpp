// TRR reader (trr_reader.h): the frame index from the headers on open (frames without
// positions left out), and one pread per frame of its header, box and positions.
#include "common/traj/trr_reader.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "common/base/error.h"
#include "common/base/resource_limits.h"
#include "common/traj/xdr_reader.h"

namespace ocular {

namespace {

constexpr int32_t kTrrMagic = 1993;
constexpr int32_t kMaxVersionBytes = 128;  // "GMX_trn_file" and its terminating zero: 13
constexpr uint64_t kMaxHeaderBytes = 12 + xdr_padded(kMaxVersionBytes) + 13 * 4 + 2 * 8;
constexpr double kNmToA = 10.0;
constexpr double kMaxAbsCoordinate_A = 1e7;

struct TrrHeader {
  int32_t natoms = 0;
  int32_t step = 0;
  double time_ps = 0;
  unsigned real_bytes = 0;    // 4 (single precision) or 8 (double)
  uint64_t header_bytes = 0;  // up to the box
  uint64_t box_bytes = 0, vir_bytes = 0, pres_bytes = 0, x_bytes = 0, v_bytes = 0, f_bytes = 0;
  uint64_t frame_bytes = 0;  // the whole frame
  uint64_t read_bytes = 0;   // the header, box, virial, pressure and x: what read_frame reads
};

using HeaderStatus = XdrHeaderStatus;
using HeaderResult = XdrHeaderResult;

// The frame at file byte `offset` from its first n bytes (kMaxHeaderBytes are enough);
// `left` = bytes from `offset` to the end of the file; natoms_expected < 0: any natoms.
HeaderResult parse_header(const unsigned char* p, size_t n, uint64_t offset, uint64_t left, int64_t natoms_expected,
                          TrrHeader* h) {
  HeaderResult r;
  auto truncated = [&](uint64_t needed) { return HeaderResult::truncated(offset, needed); };
  auto damaged = [&](uint64_t pos, std::string what) {
    return HeaderResult::damaged(offset + pos, std::move(what));
  };
  if (n < 4) return truncated(4);
  const int32_t magic = xdr_load_i32(p);
  if (magic != kTrrMagic)
    return damaged(0, "magic number " + std::to_string(magic) + " where a TRR frame starts with 1993");
  if (n < 12) return truncated(12);
  // The version string: its length with the terminating zero, then as an XDR string.
  const int32_t slen = xdr_load_i32(p + 4);
  const int32_t len = xdr_load_i32(p + 8);
  if (slen < 1 || slen > kMaxVersionBytes || len < 0 || len > slen)
    return damaged(4, "version string lengths " + std::to_string(slen) + " and " + std::to_string(len) +
                          " are not those of a TRR header (13 and 12)");
  const uint64_t at_sizes = 12 + xdr_padded(uint64_t(len));
  if (n < at_sizes + 13 * 4) return truncated(at_sizes + 13 * 4);
  const unsigned char* q = p + at_sizes;
  // ir, e, box, vir, pres, top, sym, x, v, f sizes, natoms, step, nre. GROMACS writes no
  // data for ir, e, top and sym (kept for backward compatibility) and reads none: same here.
  static const char* const kNames[10] = {"ir", "e", "box", "vir", "pres", "top", "sym", "x", "v", "f"};
  int64_t sizes[10];
  for (int i = 0; i < 10; ++i) {
    sizes[i] = xdr_load_i32(q + 4 * i);
    if (sizes[i] < 0)
      return damaged(at_sizes + 4 * i, std::string(kNames[i]) + "_size " + std::to_string(sizes[i]) + " is negative");
  }
  h->natoms = xdr_load_i32(q + 40);
  if (natoms_expected >= 0 && h->natoms != natoms_expected) {
    r.status = HeaderStatus::OtherNatoms;
    r.at = offset + at_sizes + 40;
    return r;
  }
  if (h->natoms <= 0) return damaged(at_sizes + 40, "natoms " + std::to_string(h->natoms) + " is not positive");
  const int64_t box = sizes[2], x = sizes[7], v = sizes[8], f = sizes[9];
  const int64_t per_atom = int64_t(h->natoms) * 3;
  // The precision, as GROMACS finds it: from the box's size, else x's, v's or f's.
  int64_t real = 0;
  if (box)
    real = box / 9;
  else if (x)
    real = x / per_atom;
  else if (v)
    real = v / per_atom;
  else if (f)
    real = f / per_atom;
  else
    return damaged(at_sizes + 8, "the frame holds no box, positions, velocities or forces");
  if (real != 4 && real != 8)
    return damaged(at_sizes + 8, "the block sizes give " + std::to_string(real) +
                                     "-byte reals, neither single (4) nor double (8) precision");
  h->real_bytes = unsigned(real);
  for (int i : {2, 3, 4})
    if (sizes[i] != 0 && sizes[i] != 9 * real)
      return damaged(at_sizes + 4 * i, std::string(kNames[i]) + "_size " + std::to_string(sizes[i]) +
                                           " is not 9 reals of " + std::to_string(real) + " bytes");
  for (int i : {7, 8, 9})
    if (sizes[i] != 0 && sizes[i] != per_atom * real)
      return damaged(at_sizes + 4 * i, std::string(kNames[i]) + "_size " + std::to_string(sizes[i]) +
                                           " is not natoms (" + std::to_string(h->natoms) + ") x 3 reals of " +
                                           std::to_string(real) + " bytes");
  h->step = xdr_load_i32(q + 44);
  h->header_bytes = at_sizes + 13 * 4 + 2 * uint64_t(real);
  if (n < h->header_bytes) return truncated(h->header_bytes);
  h->time_ps = real == 8 ? xdr_load_f64(q + 52) : double(xdr_load_f32(q + 52));
  h->box_bytes = uint64_t(box);
  h->vir_bytes = uint64_t(sizes[3]);
  h->pres_bytes = uint64_t(sizes[4]);
  h->x_bytes = uint64_t(x);
  h->v_bytes = uint64_t(v);
  h->f_bytes = uint64_t(f);
  h->read_bytes = h->header_bytes + h->box_bytes + h->vir_bytes + h->pres_bytes + h->x_bytes;
  h->frame_bytes = h->read_bytes + h->v_bytes + h->f_bytes;
  if (h->frame_bytes > left) return truncated(h->frame_bytes);
  return r;
}

bool absurd_A(double x_A) { return !(std::fabs(x_A) <= kMaxAbsCoordinate_A); }  // NaN too

inline double load_real(const unsigned char* p, unsigned real_bytes) {
  return real_bytes == 8 ? xdr_load_f64(p) : double(xdr_load_f32(p));
}

class TrrReader final : public TrajectoryReader {
 public:
  explicit TrrReader(const std::string& path) : file_(path) { build_index(); }

  const std::string& path() const override { return file_.path(); }
  const char* format() const override { return "trr"; }
  size_t atom_count() const override { return natoms_; }
  size_t frame_count() const override { return index_.size() / 2; }
  const std::string& warning() const override { return warning_; }

  void read_frame(size_t k, TrajectoryFrame* out) override;

 private:
  void build_index();
  template <unsigned kRealBytes>
  void read_positions(const unsigned char* x, uint64_t x_at, size_t k, Vec3d* pos) const;
  [[noreturn]] void fail(size_t k, uint64_t at, const std::string& what) const {
    throw_xdr_error(path(), int64_t(k), at, what);
  }

  XdrFile file_;
  size_t natoms_ = 0;
  std::vector<uint64_t> index_;  // frame k: its byte offset at [2k], the bytes to read at [2k + 1]
  uint64_t max_read_bytes_ = 0;
  std::vector<unsigned char> buffer_;
  std::string warning_;
};

void TrrReader::build_index() {
  const uint64_t size = file_.size_bytes();
  if (size == 0) throw InputError(xdr_message(path(), "empty file, not a TRR trajectory (no frame)"));
  uint64_t offset = 0;
  size_t frames = 0, without_x = 0;
  int64_t natoms = -1;
  unsigned char head[kMaxHeaderBytes];
  std::vector<uint64_t> index;
  std::string stop;
  while (offset < size) {
    const size_t n = file_.read_at(offset, head, sizeof head, int64_t(frames));
    TrrHeader h;
    const HeaderResult r = parse_header(head, n, offset, size - offset, natoms, &h);
    if (r.status == HeaderStatus::OtherNatoms)
      fail(frames, r.at,
           "natoms " + std::to_string(h.natoms) + " differs from frame 0's " + std::to_string(natoms) +
               " (a TRR file holds one system)");
    if (r.status != HeaderStatus::Ok) {
      stop = xdr_index_stop(path(), r, frames, offset, size);
      break;
    }
    natoms = h.natoms;
    if (h.x_bytes == 0) {
      ++without_x;
    } else {
      append_to_frame_index(&index, offset, path());
      append_to_frame_index(&index, h.read_bytes, path());
      max_read_bytes_ = std::max(max_read_bytes_, h.read_bytes);
    }
    ++frames;
    offset += h.frame_bytes;
  }
  if (index.empty())
    throw InputError(xdr_message(path(), "no frame has positions (x): " + std::to_string(frames) +
                                             " frames hold only a box, velocities or forces" +
                                             (stop.empty() ? "" : "; then " + stop)));
  natoms_ = size_t(natoms);
  index_ = std::move(index);
  if (without_x > 0)
    warning_ = std::to_string(without_x) + " of " + std::to_string(frames) +
               " frames have no positions (x) and are skipped (frame numbers count the frames with positions)";
  if (!stop.empty()) warning_ += (warning_.empty() ? "" : "; ") + stop;
}

template <unsigned kRealBytes>
void TrrReader::read_positions(const unsigned char* x, uint64_t x_at, size_t k, Vec3d* pos) const {
  for (size_t a = 0; a < natoms_; ++a) {
    const unsigned char* q = x + 3 * kRealBytes * a;
    const double v[3] = {load_real(q, kRealBytes) * kNmToA, load_real(q + kRealBytes, kRealBytes) * kNmToA,
                         load_real(q + 2 * kRealBytes, kRealBytes) * kNmToA};
    if (absurd_A(v[0]) || absurd_A(v[1]) || absurd_A(v[2]))
      fail(k, x_at + 3 * kRealBytes * a, "atom " + std::to_string(a) + "'s position is not finite or beyond 1e7 A");
    pos[a] = Vec3d{v[0], v[1], v[2]};
  }
}

void TrrReader::read_frame(size_t k, TrajectoryFrame* out) {
  if (k >= frame_count())
    throw InputError(xdr_message(path(), "frame " + std::to_string(k) + ": no such frame (the file has " +
                                             std::to_string(frame_count()) + " complete frames with positions)"));
  const uint64_t offset = index_[2 * k], bytes = index_[2 * k + 1];
  if (buffer_.size() < max_read_bytes_) {
    check_memory(double(max_read_bytes_), xdr_message(path(), "TRR frame buffer"));
    buffer_.assign(size_t(max_read_bytes_), 0);
  }
  unsigned char* p = buffer_.data();
  file_.read_exact(offset, p, size_t(bytes), int64_t(k));
  TrrHeader h;
  const HeaderResult r = parse_header(p, size_t(bytes), offset, file_.size_bytes() - offset, int64_t(natoms_), &h);
  if (r.status != HeaderStatus::Ok || h.read_bytes != bytes || h.x_bytes == 0)
    fail(k, offset, "the frame's header no longer matches the index (did the file change since it was opened?)");
  if (!std::isfinite(h.time_ps)) fail(k, offset + h.header_bytes - 2 * h.real_bytes, "the time is not a finite number");

  const unsigned rb = h.real_bytes;
  std::optional<UnitCell> box;
  if (h.box_bytes) {
    const unsigned char* b = p + h.header_bytes;
    double m[9];
    bool zero = true;
    for (int i = 0; i < 9; ++i) {
      m[i] = load_real(b + rb * i, rb) * kNmToA;
      if (absurd_A(m[i]))
        fail(k, offset + h.header_bytes + rb * i,
             "box component " + std::to_string(i) + " is not finite or beyond 1e7 A");
      zero = zero && m[i] == 0;
    }
    if (!zero) box = UnitCell{Vec3d{m[0], m[1], m[2]}, Vec3d{m[3], m[4], m[5]}, Vec3d{m[6], m[7], m[8]}};
  }

  if (out->position_A.size() != natoms_) {
    if (out->position_A.capacity() < natoms_)
      check_memory(double(natoms_) * sizeof(Vec3d), xdr_message(path(), "frame coordinates"));
    out->position_A.resize(natoms_);
  }
  const uint64_t x_pos = h.header_bytes + h.box_bytes + h.vir_bytes + h.pres_bytes;
  if (rb == 8)
    read_positions<8>(p + x_pos, offset + x_pos, k, out->position_A.data());
  else
    read_positions<4>(p + x_pos, offset + x_pos, k, out->position_A.data());
  out->time_ps = h.time_ps;
  out->step = h.step;
  out->box = box;
}

}  // namespace

std::unique_ptr<TrajectoryReader> open_trr(const std::string& path) { return std::make_unique<TrrReader>(path); }

}  // namespace ocular
