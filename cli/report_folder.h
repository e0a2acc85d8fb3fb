// The folder a subcommand's --report writes into (`ocular validate`, `ocular compare`):
// created when missing, and removed again if the run fails or is interrupted before
// keep() (a folder that existed is left as it was). The constructor also creates and
// drops a temporary report file in it, so that a folder that cannot be written fails
// before the work.
#pragma once
#include <cstdint>
#include <string>

namespace ocular::cli {

class ReportFolder {
 public:
  // `flag` names the option in messages ("--report"); `file` the report's file name.
  ReportFolder(const std::string& path, const std::string& flag, const std::string& file);
  ~ReportFolder();
  ReportFolder(const ReportFolder&) = delete;
  ReportFolder& operator=(const ReportFolder&) = delete;
  void keep() { keep_ = true; }

 private:
  std::string path_;
  uint64_t token_ = 0;  // registered for removal on a signal while the folder is new
  bool keep_ = false;
};

}  // namespace ocular::cli
