#include "common/base/input_file.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>

#include "common/base/error.h"
#include "common/base/resource_limits.h"

namespace ocular {

void check_text(const char* data, size_t size, const std::string& name, const std::string& what, size_t offset) {
  const void* nul = std::memchr(data, '\0', size);
  if (!nul) return;
  const size_t at = offset + size_t(static_cast<const char*>(nul) - data);
  throw InputError(name + ": binary data (a NUL byte at offset " + std::to_string(at) + "), not a " + what);
}

std::string read_input_file(const std::string& path, const std::string& what, InputKind kind) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (ec || !fs::exists(st)) throw InputError(path + ": no such file");
  if (fs::is_directory(st)) throw InputError(path + ": is a folder, not a " + what);
  const uint64_t limit = resource_limits().max_input_bytes;
  if (fs::is_regular_file(st)) {
    const uintmax_t size = fs::file_size(path, ec);
    if (!ec && size > limit) fail_input_too_large(path, double(size));
  }
  std::unique_ptr<FILE, int (*)(FILE*)> f(std::fopen(path.c_str(), "rb"), &std::fclose);
  if (!f) throw InputError(path + ": cannot read " + what + ": " + std::strerror(errno));
  std::string bytes;
  char buf[1 << 16];
  bool text = kind != InputKind::Binary;  // decided by the first block for TextOrGzip
  for (;;) {
    const size_t got = std::fread(buf, 1, sizeof buf, f.get());
    if (got > 0) {
      if (bytes.size() + got > limit) fail_input_too_large(path, double(bytes.size() + got));
      if (bytes.empty() && kind == InputKind::TextOrGzip && got >= 2 && static_cast<unsigned char>(buf[0]) == 0x1f &&
          static_cast<unsigned char>(buf[1]) == 0x8b)
        text = false;
      // Checked as it arrives: /dev/zero or a binary file stops at its first block.
      if (text) check_text(buf, got, path, what, bytes.size());
      bytes.append(buf, got);
    }
    if (got < sizeof buf) {
      if (std::ferror(f.get())) throw InputError(path + ": cannot read " + what + ": " + std::strerror(errno));
      break;
    }
  }
  return bytes;
}

}  // namespace ocular
