// Scene JSON through the strict scene parser (nlohmann::json with our callbacks, then
// every key's checks). Bad input must end in ocular::InputError, nothing else.
#include <cstddef>
#include <cstdint>

#include "common/base/error.h"
#include "common/scene/scene_json.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text = ocular_fuzz::as_string(data, size);
  try {
    ocular::Scene scene = ocular::parse_scene_json(text, "fuzz.json", "/tmp");
    // What parses must also print (scene_to_json is the inverse used for reports).
    std::string back = ocular::scene_to_json(scene);
    (void)back;
  } catch (const ocular::InputError&) {
  }
  return 0;
}
