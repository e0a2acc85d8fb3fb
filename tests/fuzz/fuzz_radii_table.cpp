// Radius tables ("RESNAME ATOMNAME RADIUS" lines, or FreeSASA's classifier format) through
// parse_radii_table, then assign_table_radii on a small fixed structure.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>

#include "common/base/error.h"
#include "common/chem/protor_radii.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text = ocular_fuzz::as_string(data, size);
  const ocular::Structure& s = ocular_fuzz::small_structure();
  try {
    ocular::RadiiTable table = ocular::parse_radii_table(text, "fuzz.radii");
    ocular::AtomRadii r = ocular::assign_table_radii(s, table);
    if (r.radius_A.size() != s.atom_count() || r.from_fallback.size() != s.atom_count()) std::abort();
    for (double v : r.radius_A)
      if (!(std::isfinite(v) && v > 0)) {
        std::fprintf(stderr, "radius %g assigned: the table promises finite radii > 0\n", v);
        std::abort();
      }
  } catch (const ocular::InputError&) {
  }
  return 0;
}
