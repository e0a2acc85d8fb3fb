// XTC reader (xtc_reader.h): the frame index built from the headers on open, and the
// decoder of the compressed coordinates, written for this project from the format's
// description (GROMACS's libxdrf / the xdrfile library were read to understand it):
//
//   the frame's integer coordinates (nm * precision) are written atom by atom, each either
//   "large" (an offset from minint[], the three packed into one big number of
//   sizeofints(maxint - minint + 1) bits, or three fields of sizeofint bits each when a
//   range exceeds 2^24) or "small" (a delta from the previous atom, three values in
//   [0, magicints[smallidx]) packed into smallidx bits). After each large atom a flag bit
//   says whether a 5-bit field follows: run (a multiple of 3: the number of small atoms
//   times 3) plus a change of smallidx by -1, 0 or +1; without it the previous run length
//   holds. The encoder swapped the first two atoms of a run (water's O and H), so the first
//   small atom is written before the large one.
//
// Every read of the bit stream is checked against the frame's byte count, smallidx against
// the magicints table, each decoded integer against [minint, maxint]; nothing a frame says
// can make the decoder read or write outside its buffers.
#include "common/traj/xtc_reader.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "common/base/error.h"
#include "common/base/resource_limits.h"
#include "common/traj/xdr_reader.h"

namespace ocular {

namespace {

constexpr int32_t kXtcMagic = 1995;
constexpr int32_t kXtcMagic2023 = 2023;          // GROMACS 2023's XTC with a 64-bit byte count
constexpr uint64_t kHeaderBytes = 56;            // magic, natoms, step, time, box[9], natoms again
constexpr uint64_t kCompressedHeaderBytes = 36;  // precision, minint[3], maxint[3], smallidx, byte count
constexpr int32_t kMaxUncompressedAtoms = 9;     // up to 9 atoms: raw floats
constexpr double kNmToA = 10.0;
constexpr double kMaxAbsCoordinate_A = 1e7;
constexpr uint64_t kMaxRange = uint64_t(1) << 31;  // the encoder's own limit on maxint - minint

// magicints[i]^3 ~ 2^i: three integers in [0, magicints[i]) fit in i bits.
constexpr int kFirstIdx = 9;
constexpr int kLastIdx = 73;  // one past the table's last entry
constexpr uint32_t kMagicInts[kLastIdx + 1] = {
    0,       0,       0,       0,       0,        0,        0,        0,       0,       8,       10,
    12,      16,      20,      25,      32,       40,       50,       64,      80,      101,     128,
    161,     203,     256,     322,     406,      512,      645,      812,     1024,    1290,    1625,
    2048,    2580,    3250,    4096,    5060,     6501,     8192,     10321,   13003,   16384,   20642,
    26007,   32768,   41285,   52015,   65536,    82570,    104031,   131072,  165140,  208063,  262144,
    330280,  416127,  524287,  660561,  832255,   1048576,  1321122,  1664510, 2097152, 2642245, 3329021,
    4194304, 5284491, 6658042, 8388607, 10568983, 13316085, 16777216, 0};  // [kLastIdx]: padding, never used as a size

static_assert(kMagicInts[kFirstIdx] == 8 && kMagicInts[kLastIdx - 1] == 16777216, "the magicints table");

// The frame header: what the index needs (the framing) and what read_frame checks later.
struct XtcHeader {
  int32_t natoms = 0;
  int32_t step = 0;
  float time_ps = 0;
  float box_nm[9] = {};
  bool compressed = false;
  // compressed frames only:
  float precision = 0;
  int32_t minint[3] = {}, maxint[3] = {};
  int32_t smallidx = 0;
  uint32_t nbytes = 0;       // compressed bytes (padded to 4 in the file)
  uint64_t frame_bytes = 0;  // the whole frame
};

using HeaderStatus = XdrHeaderStatus;
using HeaderResult = XdrHeaderResult;

// The framing of the frame at file byte `offset`, from its first n bytes (92 are enough);
// `left` = bytes from `offset` to the end of the file.
HeaderResult parse_framing(const unsigned char* p, size_t n, uint64_t offset, uint64_t left, XtcHeader* h) {
  HeaderResult r;
  auto truncated = [&](uint64_t needed) { return HeaderResult::truncated(offset, needed); };
  auto damaged = [&](uint64_t at, std::string what) { return HeaderResult::damaged(at, std::move(what)); };
  if (n < 4) return truncated(kHeaderBytes);
  const int32_t magic = xdr_load_i32(p);
  if (magic == kXtcMagic2023)
    return damaged(offset,
                   "magic number 2023: GROMACS 2023's XTC for very large systems (a 64-bit byte count) is not "
                   "supported");
  if (magic != kXtcMagic)
    return damaged(offset, "magic number " + std::to_string(magic) + " where an XTC frame starts with 1995");
  if (n < 8) return truncated(kHeaderBytes);
  h->natoms = xdr_load_i32(p + 4);
  if (h->natoms <= 0) return damaged(offset + 4, "natoms " + std::to_string(h->natoms) + " is not positive");
  if (n < kHeaderBytes) return truncated(kHeaderBytes);
  h->step = xdr_load_i32(p + 8);
  h->time_ps = xdr_load_f32(p + 12);
  for (int i = 0; i < 9; ++i) h->box_nm[i] = xdr_load_f32(p + 16 + 4 * i);
  const int32_t natoms_again = xdr_load_i32(p + 52);
  if (natoms_again != h->natoms)
    return damaged(offset + 52, "the coordinates' atom count " + std::to_string(natoms_again) +
                                    " differs from the header's natoms " + std::to_string(h->natoms));
  if (h->natoms <= kMaxUncompressedAtoms) {
    h->compressed = false;
    h->frame_bytes = kHeaderBytes + 12 * uint64_t(h->natoms);
    if (h->frame_bytes > left) return truncated(h->frame_bytes);
    return r;
  }
  h->compressed = true;
  if (n < kHeaderBytes + kCompressedHeaderBytes) return truncated(kHeaderBytes + kCompressedHeaderBytes);
  const unsigned char* q = p + kHeaderBytes;
  h->precision = xdr_load_f32(q);
  for (int i = 0; i < 3; ++i) {
    h->minint[i] = xdr_load_i32(q + 4 + 4 * i);
    h->maxint[i] = xdr_load_i32(q + 16 + 4 * i);
  }
  h->smallidx = xdr_load_i32(q + 28);
  const int32_t nbytes = xdr_load_i32(q + 32);
  if (nbytes < 0)
    return damaged(offset + kHeaderBytes + 32, "compressed byte count " + std::to_string(nbytes) + " is negative");
  h->nbytes = uint32_t(nbytes);
  // Every atom costs at least 2 bits (a large atom: >= 1 bit and the run flag; a small
  // one: >= 9 bits), so a byte count this small cannot hold natoms atoms.
  if (uint64_t(h->natoms) > 4 * uint64_t(h->nbytes))
    return damaged(offset + kHeaderBytes + 32, "compressed byte count " + std::to_string(nbytes) + " cannot hold " +
                                                   std::to_string(h->natoms) + " atoms");
  h->frame_bytes = kHeaderBytes + kCompressedHeaderBytes + xdr_padded(h->nbytes);
  if (h->frame_bytes > left) return truncated(h->frame_bytes);
  return r;
}

// ---- the decoder ----

// A decoding failure at a byte of the compressed data (relative to its start).
struct DecodeFailure {
  uint64_t byte;
  std::string what;
};

inline uint64_t bswap_if_little(uint64_t v) {
#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__
  return __builtin_bswap64(v);
#else
  return v;
#endif
}

// The compressed bytes as a stream of bits, most significant first. The buffer must hold 8
// readable bytes past nbytes (the reader loads 8 bytes at a time); reads past nbytes * 8
// bits are refused.
class BitReader {
 public:
  BitReader(const unsigned char* data, uint64_t nbytes) : data_(data), end_bits_(nbytes * 8) {}

  // The next n bits (1 <= n <= 57) as an unsigned number.
  uint64_t take(unsigned n) {
    if (n > end_bits_ - pos_bits_) overrun(n);
    uint64_t w;
    std::memcpy(&w, data_ + (pos_bits_ >> 3), 8);
    w = bswap_if_little(w) << (pos_bits_ & 7);
    pos_bits_ += n;
    return w >> (64 - n);
  }

  // receiveints' view of n bits (1 <= n <= 56): bytes of 8 bits, least significant first,
  // the last one holding the n % 8 (or 8) remaining bits.
  uint64_t take_packed(unsigned n) {
    const uint64_t v = take(n);
    const unsigned full = (n - 1) / 8, rest = n - 8 * full;
    const uint64_t low = v >> rest;  // the full bytes, first one most significant
    const uint64_t top = v & ((uint64_t(1) << rest) - 1);
    return (reverse_bytes(low) >> ((64 - 8 * full) & 63)) | top << (8 * full);
  }

  // The same for 57 <= n <= 72 bits.
  unsigned __int128 take_packed_wide(unsigned n) {
    unsigned __int128 v = 0;
    unsigned shift = 0;
    while (n > 8) {
      v |= static_cast<unsigned __int128>(take(8)) << shift;
      shift += 8;
      n -= 8;
    }
    v |= static_cast<unsigned __int128>(take(n)) << shift;
    return v;
  }

  uint64_t byte_position() const { return pos_bits_ / 8; }

 private:
  static uint64_t reverse_bytes(uint64_t v) { return __builtin_bswap64(v); }
  [[noreturn]] void overrun(unsigned n) const {
    throw DecodeFailure{pos_bits_ / 8, "the compressed coordinates end (after " + std::to_string(end_bits_ / 8) +
                                           " bytes) where " + std::to_string(n) + " more bits are needed"};
  }

  const unsigned char* data_;
  uint64_t pos_bits_ = 0;
  uint64_t end_bits_;
};

// Bits needed for the values 0 .. size - 1 as receivebits reads them (size's bit length).
unsigned sizeofint(uint64_t size) {
  unsigned bits = 0;
  while (bits < 64 && (uint64_t(1) << bits) <= size) ++bits;
  return bits;
}

// The bit length of s0 * s1 * s2 (each < 2^24): the bits of three packed integers.
unsigned sizeofints3(uint64_t s0, uint64_t s1, uint64_t s2) {
  unsigned __int128 p = static_cast<unsigned __int128>(s0) * s1 * s2;
  unsigned bits = 0;
  while (p != 0) {
    ++bits;
    p >>= 1;
  }
  return bits;
}

// Splits n = (v0 * s1 + v1) * s2 + v2; false when v0 >= s0 (bits no encoder writes).
template <typename U>
inline bool unpack3(U n, U s0, U s1, U s2, int64_t v[3]) {
  const U q = n / s2;
  v[2] = int64_t(n - q * s2);
  const U q2 = q / s1;
  v[1] = int64_t(q - q2 * s1);
  v[0] = int64_t(q2);
  return q2 < s0;
}

struct FrameCoding {
  float inv_precision;
  int64_t minint[3], maxint[3];
  uint64_t range[3];    // maxint - minint
  uint64_t sizeint[3];  // range + 1
  bool large;           // some size > 0xffffff: three fields of bitsizeint bits
  unsigned bitsizeint[3];
  unsigned bitsize;  // the packed large atom's bits (not large)
};

class Decoder {
 public:
  Decoder(const unsigned char* data, uint32_t nbytes, const FrameCoding& c) : bits_(data, nbytes), c_(c) {}

  // Decodes natoms atoms into out[0 .. natoms), nm * 10.
  void run(size_t natoms, int smallidx, Vec3d* out) {
    size_t i = 0;
    unsigned run = 0;
    Vec3d* o = out;
    while (i < natoms) {
      int64_t big[3];
      read_large(big);
      ++i;
      int is_smaller = 0;
      if (bits_.take(1)) {
        run = unsigned(bits_.take(5));
        is_smaller = int(run % 3);
        run -= unsigned(is_smaller);
        --is_smaller;
      }
      if (run > 0) {
        const size_t atoms_in_run = run / 3;
        if (atoms_in_run > natoms - i)
          fail("a run of " + std::to_string(atoms_in_run) + " atoms goes past the frame's " + std::to_string(natoms) +
               " atoms (at atom " + std::to_string(i) + ")");
        if (smallidx >= kLastIdx) fail("smallidx " + std::to_string(smallidx) + " is past the magicints table");
        const uint32_t m = kMagicInts[smallidx];
        const int64_t smallnum = m / 2;
        int64_t prev[3] = {big[0], big[1], big[2]};
        for (size_t k = 0; k < atoms_in_run; ++k) {
          int64_t d[3];
          read_small(unsigned(smallidx), m, d);
          int64_t t[3] = {prev[0] + d[0] - smallnum, prev[1] + d[1] - smallnum, prev[2] + d[2] - smallnum};
          check_range(t, i + k);
          emit(t, o++);
          if (k == 0) emit(big, o++);  // the encoder swapped the run's first atom with the large one
          prev[0] = t[0];
          prev[1] = t[1];
          prev[2] = t[2];
        }
        i += atoms_in_run;
      } else {
        emit(big, o++);
      }
      smallidx += is_smaller;
      if (smallidx < kFirstIdx || smallidx > kLastIdx)
        fail("smallidx becomes " + std::to_string(smallidx) + ", outside the magicints table [" +
             std::to_string(kFirstIdx) + ", " + std::to_string(kLastIdx - 1) + "]");
    }
  }

 private:
  [[noreturn]] void fail(const std::string& what) const { throw DecodeFailure{bits_.byte_position(), what}; }

  void read_large(int64_t v[3]) {
    if (c_.large) {
      for (int d = 0; d < 3; ++d) {
        const uint64_t x = bits_.take(c_.bitsizeint[d]);
        if (x > c_.range[d]) fail_large();
        v[d] = int64_t(x);
      }
    } else if (c_.bitsize <= 56) {
      if (!unpack3<uint64_t>(bits_.take_packed(c_.bitsize), c_.sizeint[0], c_.sizeint[1], c_.sizeint[2], v))
        fail_large();
    } else {
      using U = unsigned __int128;
      if (!unpack3<U>(bits_.take_packed_wide(c_.bitsize), c_.sizeint[0], c_.sizeint[1], c_.sizeint[2], v)) fail_large();
    }
    v[0] += c_.minint[0];
    v[1] += c_.minint[1];
    v[2] += c_.minint[2];
  }
  [[noreturn]] void fail_large() const { fail("an atom's coordinates lie outside the frame's [minint, maxint]"); }

  void read_small(unsigned nbits, uint32_t m, int64_t v[3]) {
    bool ok;
    if (nbits <= 32) {
      ok = unpack3<uint32_t>(uint32_t(bits_.take_packed(nbits)), m, m, m, v);
    } else if (nbits <= 56) {
      ok = unpack3<uint64_t>(bits_.take_packed(nbits), m, m, m, v);
    } else {
      using U = unsigned __int128;
      ok = unpack3<U>(bits_.take_packed_wide(nbits), m, m, m, v);
    }
    if (!ok) fail("a small delta lies outside [0, magicints[" + std::to_string(nbits) + "])");
  }

  void check_range(const int64_t t[3], size_t atom) const {
    if (uint64_t(t[0] - c_.minint[0]) > c_.range[0] || uint64_t(t[1] - c_.minint[1]) > c_.range[1] ||
        uint64_t(t[2] - c_.minint[2]) > c_.range[2])
      fail("atom " + std::to_string(atom) + "'s coordinates lie outside the frame's [minint, maxint]");
  }

  void emit(const int64_t t[3], Vec3d* o) const {
    // As GROMACS does: float(integer) * float(1 / precision), then to Angstrom.
    o->x = double(float(t[0]) * c_.inv_precision) * kNmToA;
    o->y = double(float(t[1]) * c_.inv_precision) * kNmToA;
    o->z = double(float(t[2]) * c_.inv_precision) * kNmToA;
  }

  BitReader bits_;
  const FrameCoding& c_;
};

bool absurd_A(double x_A) { return !(std::fabs(x_A) <= kMaxAbsCoordinate_A); }  // NaN too

class XtcReader final : public TrajectoryReader {
 public:
  explicit XtcReader(const std::string& path) : file_(path) { build_index(); }

  const std::string& path() const override { return file_.path(); }
  const char* format() const override { return "xtc"; }
  size_t atom_count() const override { return natoms_; }
  size_t frame_count() const override { return offsets_.size() - 1; }
  const std::string& warning() const override { return warning_; }

  void read_frame(size_t k, TrajectoryFrame* out) override;

 private:
  void build_index();
  [[noreturn]] void fail(size_t k, uint64_t at, const std::string& what) const {
    throw_xdr_error(path(), int64_t(k), at, what);
  }

  XdrFile file_;
  size_t natoms_ = 0;
  std::vector<uint64_t> offsets_;  // frame k is the bytes [offsets_[k], offsets_[k + 1])
  uint64_t max_frame_bytes_ = 0;
  std::vector<unsigned char> buffer_;  // one frame and 8 zero bytes (the bit reader's overread)
  std::string warning_;
};

void XtcReader::build_index() {
  const uint64_t size = file_.size_bytes();
  if (size == 0) throw InputError(xdr_message(path(), "empty file, not an XTC trajectory (no frame)"));
  uint64_t offset = 0;
  unsigned char head[kHeaderBytes + kCompressedHeaderBytes];
  std::vector<uint64_t> offsets;
  while (offset < size) {
    const size_t k = offsets.size();
    const size_t n = file_.read_at(offset, head, sizeof head, int64_t(k));
    if (k > 0 && n >= 8 && xdr_load_i32(head) == kXtcMagic && xdr_load_i32(head + 4) != int32_t(natoms_))
      fail(k, offset + 4,
           "natoms " + std::to_string(xdr_load_i32(head + 4)) + " differs from frame 0's " + std::to_string(natoms_) +
               " (an XTC file holds one system)");
    XtcHeader h;
    const HeaderResult r = parse_framing(head, n, offset, size - offset, &h);
    if (r.status != HeaderStatus::Ok) {
      warning_ = xdr_index_stop(path(), r, k, offset, size);
      break;
    }
    if (k == 0) natoms_ = size_t(h.natoms);
    append_to_frame_index(&offsets, offset, path());
    max_frame_bytes_ = std::max(max_frame_bytes_, h.frame_bytes);
    offset += h.frame_bytes;
  }
  append_to_frame_index(&offsets, offset, path());
  offsets_ = std::move(offsets);
}

void XtcReader::read_frame(size_t k, TrajectoryFrame* out) {
  if (k >= frame_count())
    throw InputError(xdr_message(path(), "frame " + std::to_string(k) + ": no such frame (the file has " +
                                             std::to_string(frame_count()) + " complete frames)"));
  const uint64_t offset = offsets_[k];
  const uint64_t bytes = offsets_[k + 1] - offset;
  if (buffer_.size() < max_frame_bytes_ + 8) {
    check_memory(double(max_frame_bytes_) + 8, xdr_message(path(), "XTC frame buffer"));
    buffer_.assign(size_t(max_frame_bytes_) + 8, 0);
  }
  unsigned char* p = buffer_.data();
  file_.read_exact(offset, p, size_t(bytes), int64_t(k));
  std::memset(p + bytes, 0, 8);

  XtcHeader h;
  const HeaderResult r = parse_framing(p, size_t(bytes), offset, bytes, &h);
  if (r.status == HeaderStatus::Damaged) fail(k, r.at, r.what + " (did the file change since it was opened?)");
  if (r.status == HeaderStatus::Truncated || h.frame_bytes != bytes || size_t(h.natoms) != natoms_)
    fail(k, offset, "the frame's header no longer matches the index (did the file change since it was opened?)");

  // What the index did not check: time, box, precision, the integer ranges.
  if (!std::isfinite(h.time_ps)) fail(k, offset + 12, "the time is not a finite number");
  bool box_zero = true;
  for (int i = 0; i < 9; ++i) {
    if (absurd_A(double(h.box_nm[i]) * kNmToA))
      fail(k, offset + 16 + 4 * i, "box component " + std::to_string(i) + " is not finite or beyond 1e7 A");
    box_zero = box_zero && h.box_nm[i] == 0.0f;
  }

  if (out->position_A.size() != natoms_) {
    if (out->position_A.capacity() < natoms_)
      check_memory(double(natoms_) * sizeof(Vec3d), xdr_message(path(), "frame coordinates"));
    out->position_A.resize(natoms_);
  }
  Vec3d* pos = out->position_A.data();

  if (!h.compressed) {
    const unsigned char* q = p + kHeaderBytes;
    for (size_t a = 0; a < natoms_; ++a) {
      double v[3];
      for (int d = 0; d < 3; ++d) {
        v[d] = double(xdr_load_f32(q + 12 * a + 4 * d)) * kNmToA;
        if (absurd_A(v[d]))
          fail(k, offset + kHeaderBytes + 12 * a + 4 * d,
               "atom " + std::to_string(a) + "'s coordinate is not finite or beyond 1e7 A");
      }
      pos[a] = Vec3d{v[0], v[1], v[2]};
    }
  } else {
    const uint64_t ch = offset + kHeaderBytes;  // the compressed header's file byte
    if (!(h.precision > 0) || !std::isfinite(h.precision))
      fail(k, ch, "precision " + std::to_string(h.precision) + " is not a positive number");
    FrameCoding c;
    c.inv_precision = 1.0f / h.precision;
    if (!std::isfinite(c.inv_precision)) fail(k, ch, "precision " + std::to_string(h.precision) + " is too small");
    uint64_t max_size = 0;
    for (int d = 0; d < 3; ++d) {
      c.minint[d] = h.minint[d];
      c.maxint[d] = h.maxint[d];
      if (c.maxint[d] < c.minint[d])
        fail(k, ch + 16 + 4 * d,
             "maxint " + std::to_string(c.maxint[d]) + " is below minint " + std::to_string(c.minint[d]));
      c.range[d] = uint64_t(c.maxint[d] - c.minint[d]);
      if (c.range[d] >= kMaxRange) fail(k, ch + 16 + 4 * d, "the coordinate range maxint - minint is 2^31 or more");
      c.sizeint[d] = c.range[d] + 1;
      max_size = std::max(max_size, c.sizeint[d]);
      // Every coordinate lies in [minint, maxint] (checked while decoding) and the scaling is
      // monotonic, so these bounds hold for all of them.
      for (int64_t e : {c.minint[d], c.maxint[d]})
        if (absurd_A(double(float(e) * c.inv_precision) * kNmToA))
          fail(k, ch,
               "coordinates up to " + std::to_string(e) + " / precision " + std::to_string(h.precision) +
                   " nm are beyond 1e7 A");
    }
    c.large = max_size > 0xffffff;
    if (c.large) {
      for (int d = 0; d < 3; ++d) c.bitsizeint[d] = sizeofint(c.sizeint[d]);
      c.bitsize = 0;
    } else {
      c.bitsize = sizeofints3(c.sizeint[0], c.sizeint[1], c.sizeint[2]);
    }
    if (h.smallidx < kFirstIdx || h.smallidx > kLastIdx)
      fail(k, ch + 28,
           "smallidx " + std::to_string(h.smallidx) + " is outside the magicints table [" + std::to_string(kFirstIdx) +
               ", " + std::to_string(kLastIdx - 1) + "]");
    const uint64_t data_at = ch + kCompressedHeaderBytes;
    try {
      Decoder(p + kHeaderBytes + kCompressedHeaderBytes, h.nbytes, c).run(natoms_, h.smallidx, pos);
    } catch (const DecodeFailure& e) {
      fail(k, data_at + e.byte, e.what);
    }
  }
  out->time_ps = double(h.time_ps);
  out->step = h.step;
  if (box_zero) {
    out->box.reset();
  } else {
    const float* b = h.box_nm;
    out->box =
        UnitCell{Vec3d{b[0], b[1], b[2]} * kNmToA, Vec3d{b[3], b[4], b[5]} * kNmToA, Vec3d{b[6], b[7], b[8]} * kNmToA};
  }
}

}  // namespace

std::unique_ptr<TrajectoryReader> open_xtc(const std::string& path) { return std::make_unique<XtcReader>(path); }

}  // namespace ocular
