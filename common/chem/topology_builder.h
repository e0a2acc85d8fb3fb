// Building a Structure from topology records that carry no flags and maybe no elements
// (GRO, PSF): atoms are grouped into residues and chains by their order in the file,
// residues classed as water, amino acid, nucleotide or other, and elements guessed
// where the file gives none (element_guess.h).
//
// A new residue starts where the chain name, residue number, insertion code or residue
// name changes from the atom before; a new chain where the chain name changes. Classes:
// water by gemmi's table (HOH, WAT, H2O, DOD) and the force fields' names (SOL, TIP3,
// TIP4, TIP5, SPC, SPCE, T3P, T4P, TP3, OPC, SWM4); amino acid by gemmi's table, the
// force fields' protonation states (HSD, HSE, HSP, HID, HIE, HIP, CYX, CYM, ASH, GLH,
// LYN, ...), or, for a name gemmi does not know, atoms N, CA and C; nucleotide by gemmi's
// table or, for an unknown name, atoms C1', C4' and P or O3'. Flags as load_structure
// sets them, with "not an amino acid or nucleotide" standing in for HETATM: ATOM_HETERO
// for water and other residues, ATOM_WATER, ATOM_PROTEIN, ATOM_NUCLEIC, ATOM_HYDROGEN
// (element 1). B-factor 0, occupancy 1, altloc ' ', van der Waals radius of the element.
#pragma once
#include <string>
#include <vector>

#include "common/base/vec3.h"
#include "common/chem/element_guess.h"
#include "common/chem/structure.h"

namespace ocular {

struct TopologyAtom {
  std::string name;         // atom name, trimmed
  std::string residue_name; // trimmed
  int residue_number = 0;
  char icode = ' ';
  std::string chain;        // chain name (GRO: "A"; PSF: the segment id)
  int serial = 0;
  Vec3d position_A;
  int element = -1;         // atomic number, or -1: guess it from the name
};

// The class of residue `name` holding atoms `atom_names`.
ResidueClass classify_residue(const std::string& name, const std::vector<std::string>& atom_names);

class TopologyBuilder {
 public:
  // `expected_atoms`: a capacity hint.
  TopologyBuilder(const std::string& source, const std::string& model, size_t expected_atoms);
  void add(TopologyAtom atom);
  Structure finish();

 private:
  void close_residue();
  Structure s_;
  std::vector<TopologyAtom> residue_;  // the atoms of the residue being read
};

}  // namespace ocular
