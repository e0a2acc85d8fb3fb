// A private scratch folder (mkdtemp under $TMPDIR or /tmp), removed with its contents when
// the object goes away or when the process is interrupted (common/base/interrupt_cleanup.h).
#pragma once
#include <cstdint>
#include <string>

namespace ocular {

class TemporaryFolder {
 public:
  explicit TemporaryFolder(const std::string& prefix);  // DeviceError if it cannot be made
  ~TemporaryFolder();
  TemporaryFolder(const TemporaryFolder&) = delete;
  TemporaryFolder& operator=(const TemporaryFolder&) = delete;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  uint64_t token_ = 0;
};

}  // namespace ocular
