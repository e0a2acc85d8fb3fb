#include "common/base/temporary_folder.h"

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <vector>

#include "common/base/error.h"
#include "common/base/interrupt_cleanup.h"

namespace ocular {

TemporaryFolder::TemporaryFolder(const std::string& prefix) {
  std::error_code ec;
  std::filesystem::path base = std::filesystem::temp_directory_path(ec);
  if (ec) base = "/tmp";
  std::string templ = (base / (prefix + "-XXXXXX")).string();
  std::vector<char> buf(templ.begin(), templ.end());
  buf.push_back('\0');
  if (!::mkdtemp(buf.data())) throw DeviceError(templ + ": cannot make a scratch folder: " + std::strerror(errno));
  path_ = buf.data();
  token_ = register_temporary(path_);
}

TemporaryFolder::~TemporaryFolder() {
  std::error_code ec;
  std::filesystem::remove_all(path_, ec);
  unregister_temporary(token_);
}

}  // namespace ocular
