// Bounded XDR reading (xdr_reader.h): pread at known offsets, checked against the file size.
#include "common/traj/xdr_reader.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "common/base/error.h"
#include "common/base/resource_limits.h"

namespace ocular {

std::string xdr_message(const std::string& path, const std::string& what) {
  std::string m = path + ": " + what;
  for (char& c : m)
    if (c == '\n' || c == '\r') c = ' ';  // one line, whatever a path holds
  return m;
}

std::string xdr_error_message(const std::string& path, int64_t frame, uint64_t offset, const std::string& what) {
  std::string where = frame >= 0 ? "frame " + std::to_string(frame) + " " : std::string();
  return xdr_message(path, where + "at byte " + std::to_string(offset) + ": " + what);
}

void throw_xdr_error(const std::string& path, int64_t frame, uint64_t offset, const std::string& what) {
  throw InputError(xdr_error_message(path, frame, offset, what));
}

XdrFile::XdrFile(const std::string& path) : path_(path) {
  // O_NONBLOCK: a FIFO must not block the open (it is refused below); no effect on files.
  fd_ = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
  if (fd_ < 0) throw InputError(xdr_message(path, std::string("cannot open trajectory: ") + std::strerror(errno)));
  struct stat st;
  if (::fstat(fd_, &st) != 0) {
    const int e = errno;
    ::close(fd_);
    throw InputError(xdr_message(path, std::string("cannot read trajectory: ") + std::strerror(e)));
  }
  if (S_ISDIR(st.st_mode)) {
    ::close(fd_);
    throw InputError(xdr_message(path, "is a directory, not a trajectory file"));
  }
  if (!S_ISREG(st.st_mode)) {
    ::close(fd_);
    throw InputError(xdr_message(path, "not a regular file (a trajectory is read at known offsets)"));
  }
  size_bytes_ = uint64_t(st.st_size);
}

XdrFile::~XdrFile() {
  if (fd_ >= 0) ::close(fd_);
}

size_t XdrFile::read_at(uint64_t offset, void* dst, size_t n, int64_t frame) const {
  if (offset >= size_bytes_) return 0;
  if (n > size_bytes_ - offset) n = size_t(size_bytes_ - offset);
  size_t done = 0;
  auto* out = static_cast<unsigned char*>(dst);
  while (done < n) {
    const ssize_t r = ::pread(fd_, out + done, n - done, off_t(offset + done));
    if (r < 0) {
      if (errno == EINTR) continue;
      throw_xdr_error(path_, frame, offset + done, std::string("read error: ") + std::strerror(errno));
    }
    if (r == 0) break;  // the file shrank since it was opened
    done += size_t(r);
  }
  return done;
}

void XdrFile::read_exact(uint64_t offset, void* dst, size_t n, int64_t frame) const {
  const size_t got = read_at(offset, dst, n, frame);
  if (got != n)
    throw_xdr_error(path_, frame, offset + got,
                    "the file ends here, " + std::to_string(n - got) + " bytes short of the frame's " +
                        std::to_string(n) + " (did it change since it was opened?)");
}

void XdrCursor::fail_short(uint64_t n, const char* what) const {
  fail("truncated: " + std::string(what) + " needs " + std::to_string(n) + " bytes, " + std::to_string(remaining()) +
       " are left");
}

void append_to_frame_index(std::vector<uint64_t>* index, uint64_t value, const std::string& path) {
  if (index->size() == index->capacity()) {
    const size_t grown = index->capacity() < 64 ? 64 : index->capacity() * 2;
    check_memory(double(grown) * sizeof(uint64_t), xdr_message(path, "frame index"));
    index->reserve(grown);
  }
  index->push_back(value);
}

std::string xdr_truncated_warning(uint64_t file_size, size_t complete_frames, uint64_t frame_offset,
                                  uint64_t frame_bytes_needed) {
  return "truncated at byte " + std::to_string(file_size) + " after " +
                               std::to_string(complete_frames) + " complete frames (frame " +
                               std::to_string(complete_frames) + " at byte " + std::to_string(frame_offset) +
                               " needs " + std::to_string(frame_bytes_needed) + " bytes, " +
                               std::to_string(file_size - frame_offset) + " are left); the rest is ignored";
}

std::string xdr_damaged_warning(uint64_t at_byte, size_t complete_frames, const std::string& what) {
  return "damaged at byte " + std::to_string(at_byte) + " after " + std::to_string(complete_frames) +
         " complete frames (" + what + "); the rest is ignored";
}

std::string xdr_index_stop(const std::string& path, const XdrHeaderResult& r, size_t complete_frames,
                           uint64_t frame_offset, uint64_t file_size) {
  if (complete_frames == 0) {
    if (r.status == XdrHeaderStatus::Truncated)
      throw_xdr_error(path, 0, frame_offset,
                      "truncated: the first frame needs " + std::to_string(r.needed) + " bytes, the file has " +
                          std::to_string(file_size) + " (no complete frame)");
    throw_xdr_error(path, 0, r.at, r.what);
  }
  return r.status == XdrHeaderStatus::Truncated
             ? xdr_truncated_warning(file_size, complete_frames, frame_offset, r.needed)
             : xdr_damaged_warning(r.at, complete_frames, "frame " + std::to_string(complete_frames) + ": " + r.what);
}

}  // namespace ocular
