#include "tests/fuzz/fuzz_support.h"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>

#include "common/chem/structure_io.h"

namespace ocular_fuzz {
namespace {

// Columns matter (PDB fixed format): keep every line 80 columns wide.
const char kSmallPdb[] =
    "HEADER    FUZZ FIXTURE                            01-JAN-00   FUZZ              \n"
    "CRYST1   20.000   20.000   20.000  90.00  90.00  90.00 P 1           1          \n"
    "ATOM      1  N   THR A   1      17.047  14.099   3.625  1.00 13.79           N  \n"
    "ATOM      2  CA  THR A   1      16.967  12.784   4.338  1.00 10.80           C  \n"
    "ATOM      3  C   THR A   1      15.685  12.755   5.133  1.00  9.19           C  \n"
    "ATOM      4  O   THR A   1      15.268  13.825   5.594  1.00  9.85           O  \n"
    "ATOM      5  CB  THR A   1      18.170  12.703   5.337  1.00 13.02           C  \n"
    "ATOM      6  OG1 THR A   1      19.334  12.829   4.463  1.00 15.06           O  \n"
    "ATOM      7  H   THR A   1      17.800  14.500   3.100  1.00 15.00           H  \n"
    "ATOM      8  N   CYS A   2A     15.115  11.555   5.265  1.00  7.81           N  \n"
    "ATOM      9  CA  CYS A   2A     13.856  11.469   6.066  1.00  8.31           C  \n"
    "ATOM     10  C   CYS A   2A     14.164  10.785   7.379  1.00  5.80           C  \n"
    "ATOM     11  O   CYS A   2A     14.993   9.862   7.443  1.00  6.94           O  \n"
    "ATOM     12  CB ACYS A   2A     12.732  10.711   5.261  0.60 10.32           C  \n"
    "ATOM     13  CB BCYS A   2A     12.800  10.800   5.300  0.40 10.32           C  \n"
    "ATOM     14  SG  CYS A   2A     11.957  11.590   3.881  1.00 11.46           S  \n"
    "TER      15      CYS A   2                                                      \n"
    "ATOM     16  N   GLY B  -3      13.000   8.000   9.000  1.00 10.00           N  \n"
    "ATOM     17  CA  GLY B  -3      12.000   7.500  10.000  1.00 10.00           C  \n"
    "ATOM     18  C   GLY B  -3      11.000   6.500   9.500  1.00 10.00           C  \n"
    "ATOM     19  O   GLY B  -3      10.500   6.600   8.400  1.00 10.00           O  \n"
    "ATOM     20  P    DA C   1       5.000   5.000   5.000  1.00 20.00           P  \n"
    "ATOM     21  C1'  DA C   1       6.000   5.500   5.500  1.00 20.00           C  \n"
    "ATOM     22  C4'  DA C   1       6.500   6.500   5.000  1.00 20.00           C  \n"
    "ATOM     23  O3'  DA C   1       7.000   6.000   4.000  1.00 20.00           O  \n"
    "HETATM   24  S   SO4 A 101       8.000   8.000   8.000  1.00 30.00           S  \n"
    "HETATM   25  O1  SO4 A 101       8.900   8.600   8.300  1.00 30.00           O  \n"
    "HETATM   26  O   HOH A 201       2.000   3.000   4.000  1.00 25.00           O  \n"
    "HETATM   27  D1  HOH A 201       2.500   3.500   4.200  1.00 25.00           D  \n"
    "END                                                                             \n";

}  // namespace

const ocular::Structure& small_structure() {
  static const ocular::Structure s = [] {
    try {
      return ocular::load_structure_from_memory(kSmallPdb, "fuzz-fixture.pdb");
    } catch (const std::exception& e) {
      std::fprintf(stderr, "fuzz fixture does not load: %s\n", e.what());
      std::abort();
    }
  }();
  return s;
}

InputFile::InputFile(const std::string& prefix, const std::string& name) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / (prefix + "-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  dir_ = dir.string();
  path_ = (dir / name).string();
}

InputFile::~InputFile() {
  std::error_code ec;
  std::filesystem::remove_all(dir_, ec);
}

const std::string& InputFile::write(const uint8_t* data, size_t size) {
  FILE* f = std::fopen(path_.c_str(), "wb");
  if (!f) {
    std::perror("fuzz: cannot write the input file");
    std::abort();
  }
  if (size && std::fwrite(data, 1, size, f) != size) std::abort();
  std::fclose(f);
  return path_;
}

}  // namespace ocular_fuzz
