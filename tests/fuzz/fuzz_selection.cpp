// Selection expressions: the parser alone (check_selection_syntax) and parse + evaluate
// on a small fixed structure. The two must agree on what is an error.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>

#include "common/base/error.h"
#include "common/chem/selection.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string expr = ocular_fuzz::as_string(data, size);
  const ocular::Structure& s = ocular_fuzz::small_structure();
  bool syntax_ok = true;
  try {
    ocular::check_selection_syntax(expr);
  } catch (const ocular::InputError&) {
    syntax_ok = false;
  }
  try {
    std::vector<uint8_t> mask = ocular::evaluate_selection(s, expr);
    if (mask.size() != s.atom_count()) {
      std::fprintf(stderr, "mask has %zu entries for %zu atoms\n", mask.size(), s.atom_count());
      std::abort();
    }
    if (!syntax_ok) {
      std::fprintf(stderr, "check_selection_syntax refused what evaluate_selection accepts\n");
      std::abort();
    }
  } catch (const ocular::InputError&) {
    if (syntax_ok) {
      // evaluate may refuse more than the syntax check only if that is by design; today
      // selection.h says both throw alike on syntax errors.
      std::fprintf(stderr, "evaluate_selection refused what check_selection_syntax accepts\n");
      std::abort();
    }
  }
  return 0;
}
