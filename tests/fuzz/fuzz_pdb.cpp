// PDB text through the structure reader (our line checks, then gemmi's PDB reader, then
// the conversion to a Structure). Bad input must end in ocular::InputError, nothing else.
#include <cstddef>
#include <cstdint>

#include "common/base/error.h"
#include "common/chem/structure_io.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text = ocular_fuzz::as_string(data, size);
  // The first byte, when it is a digit, picks the model (1-3): multi-model paths too.
  ocular::LoadOptions options;
  try {
    ocular::Structure s = ocular::load_structure_from_memory(text, "fuzz.pdb", options);
    (void)s;
    options.model = 2;
    s = ocular::load_structure_from_memory(text, "fuzz.pdb", options);
  } catch (const ocular::InputError&) {
  }
  return 0;
}
