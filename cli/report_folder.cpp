#include "cli/report_folder.h"

#include <filesystem>

#include "common/base/atomic_file.h"
#include "common/base/error.h"
#include "common/base/interrupt_cleanup.h"

namespace ocular::cli {

ReportFolder::ReportFolder(const std::string& path, const std::string& flag, const std::string& file) : path_(path) {
  std::error_code ec;
  const bool existed = std::filesystem::exists(path, ec);
  std::filesystem::create_directories(path, ec);
  if (ec || !std::filesystem::is_directory(path))
    throw InputError(flag + " " + path + ": cannot create the folder" + (ec ? ": " + ec.message() : ""));
  if (!existed) token_ = register_temporary(path);
  AtomicFile probe(path + "/" + file);  // dropped unwritten: only checks that the folder takes files
}

ReportFolder::~ReportFolder() {
  if (!token_) return;
  std::error_code ec;
  if (!keep_) std::filesystem::remove_all(path_, ec);
  unregister_temporary(token_);
}

}  // namespace ocular::cli
