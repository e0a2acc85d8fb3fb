// Atomic output: write to a temporary name beside the target, then rename it over the
// target, so an interrupted or failed write never leaves a partial file (the old file,
// if any, stays as it was).
#pragma once
#include <string>

namespace ocular {

class AtomicFile {
 public:
  // A temporary name in `path`'s folder that keeps `path`'s extension (tools that pick a
  // format from the name still see it). Nothing is created yet.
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
};

// `text` into `path`, atomically.
void write_text_file_atomically(const std::string& path, const std::string& text);

}  // namespace ocular
