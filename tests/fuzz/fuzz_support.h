// Shared by the fuzz targets: a small fixed structure to evaluate selections and radius
// tables on, and the input written to a file for the readers that take a path.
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

// A file in a per-process folder under /tmp (removed at exit) that each input is written
// to: `prefix` names the folder ("ocular-fuzz-exr-PID"), `name` the file (its extension is
// what a reader that picks a format by name sees).
class InputFile {
 public:
  InputFile(const std::string& prefix, const std::string& name);
  ~InputFile();
  // Writes the input over the file (aborts if it cannot: a broken fuzzing setup).
  const std::string& write(const uint8_t* data, size_t size);

 private:
  std::string dir_, path_;
};

}  // namespace ocular_fuzz
