// Bounded big-endian (XDR, RFC 4506) reading for the GROMACS trajectory readers (XTC, TRR):
// XdrFile reads a file with pread at known byte offsets, checked against the file's size;
// XdrCursor walks bytes read from it (int32, uint32, float, double, opaque data padded to
// 4 bytes), checking every item against the bytes it holds. Every failure is an InputError
// of one line, "PATH: frame K at byte OFFSET: what", OFFSET being the byte of the file where
// the item that failed begins (the frame is left out where there is none).
#pragma once
#include <cstdint>
#include <cstring>
#include <string>
#include <utility>
#include <vector>

namespace ocular {

// "PATH: what", on one line (a line break in the path or the text becomes a space).
std::string xdr_message(const std::string& path, const std::string& what);
// "PATH: frame K at byte OFFSET: what"; "PATH: at byte OFFSET: what" when frame < 0.
std::string xdr_error_message(const std::string& path, int64_t frame, uint64_t offset, const std::string& what);
[[noreturn]] void throw_xdr_error(const std::string& path, int64_t frame, uint64_t offset, const std::string& what);

// Big-endian loads from memory the caller has checked holds the bytes.
inline uint32_t xdr_load_u32(const unsigned char* p) {
  return uint32_t(p[0]) << 24 | uint32_t(p[1]) << 16 | uint32_t(p[2]) << 8 | uint32_t(p[3]);
}
inline int32_t xdr_load_i32(const unsigned char* p) { return int32_t(xdr_load_u32(p)); }
inline uint64_t xdr_load_u64(const unsigned char* p) { return uint64_t(xdr_load_u32(p)) << 32 | xdr_load_u32(p + 4); }
inline float xdr_load_f32(const unsigned char* p) {
  const uint32_t u = xdr_load_u32(p);
  float f;
  std::memcpy(&f, &u, sizeof f);
  return f;
}
inline double xdr_load_f64(const unsigned char* p) {
  const uint64_t u = xdr_load_u64(p);
  double d;
  std::memcpy(&d, &u, sizeof d);
  return d;
}
// n rounded up to a multiple of 4 (XDR's padding of opaque data).
constexpr uint64_t xdr_padded(uint64_t n) { return (n + 3) & ~uint64_t(3); }

// A file opened for reading, its size taken at open. Reads are pread calls (no shared file
// position), so const reads may run concurrently.
class XdrFile {
 public:
  // InputError (one line naming the path) for a missing or unreadable file or a directory.
  // An empty file opens (size_bytes() == 0): what that means is the format reader's to say.
  explicit XdrFile(const std::string& path);
  ~XdrFile();
  XdrFile(const XdrFile&) = delete;
  XdrFile& operator=(const XdrFile&) = delete;

  const std::string& path() const { return path_; }
  uint64_t size_bytes() const { return size_bytes_; }

  // Reads up to n bytes at `offset` into dst; returns how many were read: n, or fewer only
  // where the file ends before offset + n. InputError (naming `frame` and the offset) on an
  // I/O error.
  size_t read_at(uint64_t offset, void* dst, size_t n, int64_t frame) const;
  // Exactly n bytes at `offset`, or an InputError saying the file ends first.
  void read_exact(uint64_t offset, void* dst, size_t n, int64_t frame) const;

 private:
  std::string path_;
  int fd_ = -1;
  uint64_t size_bytes_ = 0;
};

// Reads XDR items from `size` bytes at `data`, which were read from the file at byte
// `file_offset`; an item that does not fit is an InputError naming the item.
class XdrCursor {
 public:
  XdrCursor(const unsigned char* data, size_t size, uint64_t file_offset, const std::string& path, int64_t frame)
      : data_(data), size_(size), file_offset_(file_offset), path_(&path), frame_(frame) {}

  int32_t i32(const char* what) { return xdr_load_i32(take(4, what)); }
  uint32_t u32(const char* what) { return xdr_load_u32(take(4, what)); }
  float f32(const char* what) { return xdr_load_f32(take(4, what)); }
  double f64(const char* what) { return xdr_load_f64(take(8, what)); }
  // n bytes of opaque data and their padding to a multiple of 4; returns the n bytes.
  const unsigned char* opaque(uint64_t n, const char* what) {
    if (n > remaining()) fail_short(n, what);
    return take(xdr_padded(n), what);
  }
  // n bytes without looking at them.
  void skip(uint64_t n, const char* what) { take(n, what); }

  size_t position() const { return pos_; }  // bytes consumed
  size_t remaining() const { return size_ - pos_; }
  uint64_t offset() const { return file_offset_ + pos_; }  // file byte of the next item
  const unsigned char* here() const { return data_ + pos_; }

  // InputError at the next item's byte, or at a given file byte.
  [[noreturn]] void fail(const std::string& what) const { fail_at(offset(), what); }
  [[noreturn]] void fail_at(uint64_t file_byte, const std::string& what) const {
    throw_xdr_error(*path_, frame_, file_byte, what);
  }

 private:
  const unsigned char* take(uint64_t n, const char* what) {
    if (n > size_ - pos_) fail_short(n, what);
    const unsigned char* p = data_ + pos_;
    pos_ += size_t(n);
    return p;
  }
  [[noreturn]] void fail_short(uint64_t n, const char* what) const;

  const unsigned char* data_;
  size_t size_;
  size_t pos_ = 0;
  uint64_t file_offset_;
  const std::string* path_;
  int64_t frame_;
};

// Appends to a frame index, checking the memory limit each time the index would grow.
void append_to_frame_index(std::vector<uint64_t>* index, uint64_t value, const std::string& path);

// What a reader's header parser says of the frame at some file byte (XTC and TRR).
enum class XdrHeaderStatus { Ok, Truncated, Damaged, OtherNatoms };
struct XdrHeaderResult {
  XdrHeaderStatus status = XdrHeaderStatus::Ok;
  uint64_t at = 0;      // file byte of the problem
  std::string what;     // damaged: what is wrong
  uint64_t needed = 0;  // truncated: the bytes the frame needs from its start
  static XdrHeaderResult truncated(uint64_t at, uint64_t needed) {
    return {XdrHeaderStatus::Truncated, at, {}, needed};
  }
  static XdrHeaderResult damaged(uint64_t at, std::string what) {
    return {XdrHeaderStatus::Damaged, at, std::move(what), 0};
  }
};

// The end of an index walk at frame `complete_frames` (at `frame_offset`), whose header is
// truncated or damaged: at frame 0 it throws (no complete frame: an error naming the file,
// frame 0 and the byte), later it returns the warning that the rest is ignored.
std::string xdr_index_stop(const std::string& path, const XdrHeaderResult& r, size_t complete_frames,
                           uint64_t frame_offset, uint64_t file_size);

// The warning of a reader that stopped indexing before the file's end (without the path:
// TrajectoryReader::warning() is said by the caller, who names the file):
// "truncated at byte SIZE after K complete frames (frame K at byte OFF needs N bytes); the
// rest is ignored", or "damaged at byte OFF after K complete frames (WHAT); the rest is
// ignored".
std::string xdr_truncated_warning(uint64_t file_size, size_t complete_frames, uint64_t frame_offset,
                                  uint64_t frame_bytes_needed);
std::string xdr_damaged_warning(uint64_t at_byte, size_t complete_frames, const std::string& what);

}  // namespace ocular
