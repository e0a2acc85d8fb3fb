// EXR files through read_exr (OpenImageIO's OpenEXR reader, then our channel mapping).
// The bytes go to a file with an .exr name in a per-process folder under /tmp (OIIO
// picks its reader by the extension first, as it does for a user's file).
#include <cstddef>
#include <cstdint>
#include <string>

#include "common/base/error.h"
#include "common/render/image_io.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static ocular_fuzz::InputFile input("ocular-fuzz-exr", "input.exr");
  const std::string& path = input.write(data, size);
  try {
    ocular::Frame frame = ocular::read_exr(path);
    (void)frame;
  } catch (const ocular::InputError&) {
  }
  return 0;
}
