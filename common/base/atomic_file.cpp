#include "common/base/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "common/base/error.h"
#include "common/base/interrupt_cleanup.h"

namespace ocular {

namespace {

namespace fs = std::filesystem;

std::string temp_name(const std::string& path) {
  static std::atomic<unsigned> counter{0};
  fs::path p(path);
  std::string name = p.stem().string() + ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(counter++) +
                     p.extension().string();
  return (p.parent_path() / name).string();
}

void sync_file(const std::string& path, bool directory) {
  int fd = ::open(path.c_str(), O_RDONLY | (directory ? O_DIRECTORY : 0));
  if (fd < 0) {
    if (directory) return;
    throw DeviceError(path + ": cannot reopen to sync: " + std::strerror(errno));
  }
  int rc = ::fsync(fd);
  int err = errno;
  ::close(fd);
  if (rc != 0 && !directory) throw DeviceError(path + ": fsync failed: " + std::strerror(err));
}

}  // namespace

void fail_output(const std::string& path, const std::string& doing, int err) {
  const std::string msg = path + ": " + doing + ": " + std::strerror(err);
  switch (err) {
    case EACCES: case EPERM: case EROFS: case ENOENT: case ENOTDIR: case EISDIR: case ENAMETOOLONG: case ELOOP:
      throw InputError(msg);
    default:
      throw DeviceError(msg);
  }
}

AtomicFile::AtomicFile(const std::string& path) : path_(path), temp_(temp_name(path)) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw InputError(path + ": is a folder, not an output file name");
  token_ = register_temporary(temp_);
  const int fd = ::open(temp_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
  if (fd < 0) {
    const int err = errno;
    unregister_temporary(token_);
    fs::path folder = fs::path(path).parent_path();
    fail_output(path, "cannot create a file in " + (folder.empty() ? std::string(".") : folder.string()), err);
  }
  ::close(fd);
}

AtomicFile::~AtomicFile() {
  if (!committed_) std::remove(temp_.c_str());
  unregister_temporary(token_);
}

void AtomicFile::commit() {
  sync_file(temp_, false);
  if (std::rename(temp_.c_str(), path_.c_str()) != 0)
    throw DeviceError(path_ + ": cannot replace it with " + temp_ + ": " + std::strerror(errno));
  committed_ = true;
  fs::path folder = fs::path(path_).parent_path();
  sync_file(folder.empty() ? "." : folder.string(), true);
}

void write_text_file_atomically(const std::string& path, const std::string& text) {
  AtomicFile file(path);
  FILE* f = std::fopen(file.temp_path().c_str(), "wb");
  if (!f) fail_output(path, "cannot write " + file.temp_path(), errno);
  bool ok = std::fwrite(text.data(), 1, text.size(), f) == text.size();
  const int err = errno;
  ok = (std::fclose(f) == 0) && ok;
  if (!ok) fail_output(path, "writing " + file.temp_path() + " failed", err ? err : EIO);
  file.commit();
}

}  // namespace ocular
