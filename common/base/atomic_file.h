// Atomic output: write to a temporary name beside the target, then rename it over the
// target, so an interrupted or failed write never leaves a partial file (the old file,
// if any, stays as it was).
#pragma once
#include <cstdint>
#include <string>

namespace ocular {

class AtomicFile {
 public:
  // Creates an empty temporary in `path`'s folder whose name keeps `path`'s extension
  // (tools that pick a format from the name still see it), so that an output that cannot
  // be written fails now, before any work: InputError when the target is a folder or the
  // folder is missing or not writable (the user's to fix), DeviceError otherwise (disk
  // full, I/O). The temporary is removed on a signal (common/base/interrupt_cleanup.h).
  explicit AtomicFile(const std::string& path);
  ~AtomicFile();  // removes the temporary unless commit() succeeded
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  const std::string& temp_path() const { return temp_; }
  // fsyncs the temporary, renames it over the target, fsyncs the folder. DeviceError on failure.
  void commit();

 private:
  std::string path_, temp_;
  bool committed_ = false;
  uint64_t token_ = 0;
};

// Throws for an errno from creating or writing `path`: InputError for what the user can
// fix (permissions, a missing folder, a name that is a folder), DeviceError otherwise.
[[noreturn]] void fail_output(const std::string& path, const std::string& doing, int err);

// `text` into `path`, atomically.
void write_text_file_atomically(const std::string& path, const std::string& text);

}  // namespace ocular
