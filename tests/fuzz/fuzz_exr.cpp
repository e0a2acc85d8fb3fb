// EXR files through read_exr (OpenImageIO's OpenEXR reader, then our channel mapping).
// The bytes go to a file with an .exr name in a per-process folder under /tmp (OIIO
// picks its reader by the extension first, as it does for a user's file).
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "common/base/error.h"
#include "common/render/image_io.h"

namespace {

struct TempFile {
  std::filesystem::path dir, file;
  TempFile() {
    dir = std::filesystem::temp_directory_path() / ("ocular-fuzz-exr-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    file = dir / "input.exr";
  }
  ~TempFile() {
    std::error_code ec;
    std::filesystem::remove_all(dir, ec);
  }
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static TempFile tmp;
  FILE* f = std::fopen(tmp.file.c_str(), "wb");
  if (!f) {
    std::perror("fuzz_exr: cannot write the input file");
    std::abort();
  }
  if (size && std::fwrite(data, 1, size, f) != size) std::abort();
  std::fclose(f);
  try {
    ocular::Frame frame = ocular::read_exr(tmp.file.string());
    (void)frame;
  } catch (const ocular::InputError&) {
  }
  return 0;
}
