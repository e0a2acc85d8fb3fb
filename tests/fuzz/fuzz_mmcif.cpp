// mmCIF text through the structure reader (gemmi's CIF parser, our _atom_site checks,
// gemmi::make_structure, the conversion). The format is picked from the content: text
// starting with "data_" is mmCIF, so the input is prefixed with "data_" when it lacks
// it (else every mutation of the block header would be fuzzed as PDB).
#include <cctype>
#include <cstddef>
#include <cstdint>

#include "common/base/error.h"
#include "common/chem/structure_io.h"
#include "tests/fuzz/fuzz_support.h"

namespace {

bool starts_with_data_block(const std::string& t) {
  size_t i = 0;
  while (i < t.size()) {  // the reader skips blanks and '#' comment lines
    if (std::isspace(static_cast<unsigned char>(t[i]))) {
      ++i;
    } else if (t[i] == '#') {
      while (i < t.size() && t[i] != '\n') ++i;
    } else {
      break;
    }
  }
  static const char kData[] = "data_";
  for (size_t k = 0; k < 5; ++k)
    if (i + k >= t.size() || std::tolower(static_cast<unsigned char>(t[i + k])) != kData[k]) return false;
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::string text = ocular_fuzz::as_string(data, size);
  if (!starts_with_data_block(text)) text = "data_fuzz\n" + text;
  ocular::LoadOptions options;
  try {
    ocular::Structure s = ocular::load_structure_from_memory(text, "fuzz.cif", options);
    (void)s;
    options.model = 2;
    s = ocular::load_structure_from_memory(text, "fuzz.cif", options);
  } catch (const ocular::InputError&) {
  }
  return 0;
}
