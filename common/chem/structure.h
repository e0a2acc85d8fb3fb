// A molecular structure as packed per-atom arrays (one model of one file).
// Filled by load_structure() (structure_io.h); read by selections, representations and
// both backends. Coordinates are in Angstrom, double precision.
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "common/base/vec3.h"

namespace ocular {

enum AtomFlag : uint8_t {
  ATOM_HETERO = 1u << 0,   // HETATM record / non-polymer entity
  ATOM_WATER = 1u << 1,    // water molecule (HOH, WAT, DOD, ...)
  ATOM_PROTEIN = 1u << 2,  // residue is a standard or modified amino acid
  ATOM_NUCLEIC = 1u << 3,  // residue is a nucleotide
  ATOM_HYDROGEN = 1u << 4, // element H or D
};

struct Residue {
  std::string name;     // "ALA", "HOH", ...
  int seq_num = 0;      // author sequence number
  char icode = ' ';     // insertion code
  int chain = 0;        // index into Structure::chains
  uint32_t first_atom = 0;
  uint32_t atom_count = 0;
};

struct Chain {
  std::string name;     // author chain id
  uint32_t first_residue = 0;
  uint32_t residue_count = 0;
};

using Bond = std::array<uint32_t, 2>;  // atom indices, first < second

struct Structure {
  std::string source;   // path it was read from (for messages)
  std::string model;    // model name that was read ("1" by default)
  bool has_coordinates = true;  // false for a topology without them (PSF): positions are 0

  // Per-atom arrays, all of size atom_count().
  std::vector<Vec3d> position;       // Angstrom
  std::vector<uint8_t> element;      // atomic number (0 = unknown)
  std::vector<float> vdw_radius_A;   // van der Waals radius (element_data.h table)
  std::vector<float> b_factor;       // isotropic B, A^2
  std::vector<float> occupancy;
  std::vector<uint32_t> residue;     // index into residues
  std::vector<uint8_t> flags;        // AtomFlag bits
  std::vector<std::string> atom_name;// "CA", "OG1", ...
  std::vector<char> altloc;          // kept altloc (' ' when none)
  std::vector<int> serial;           // file serial number

  std::vector<Residue> residues;     // in file order; atoms of a residue are contiguous
  std::vector<Chain> chains;         // in file order; residues of a chain are contiguous

  size_t atom_count() const { return position.size(); }
  Bounds3d bounds() const {
    Bounds3d b;
    for (const auto& p : position) b.add(p);
    return b;
  }
};

}  // namespace ocular
