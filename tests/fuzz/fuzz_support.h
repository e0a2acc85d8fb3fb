// Shared by the fuzz targets: a small fixed structure to evaluate selections and radius
// tables on.
#pragma once
#include <cstddef>
#include <cstdint>
#include <string>

#include "common/chem/structure.h"

namespace ocular_fuzz {

// Two protein chains (A: THR, CYS with an altloc and a hydrogen; B: GLY), a ligand
// (SO4), a water and a nucleotide (DA): every selection keyword matches something.
// Loaded once, through the real reader.
const ocular::Structure& small_structure();

inline std::string as_string(const uint8_t* data, size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

}  // namespace ocular_fuzz
