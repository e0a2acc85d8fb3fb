// Elements of atoms whose file gives none (GRO, PSF): guessed from the atom name in its
// residue's context, or from the atomic mass.
//
// From the name (leading digits skipped, "1HB" -> "HB"; only the letters up to the first
// non-letter count, "HW1" -> "HW"):
//  - water residues: O... oxygen, H... or D... hydrogen, anything else (TIP4P's MW, lone
//    pairs, EP) 0 = unknown (a virtual site);
//  - one-atom residues that are not amino acids or nucleotides (ions): the residue name
//    without charge and digits ("NA+", "ZN2", "CL-"), CHARMM's ion names (SOD, CLA, POT,
//    CAL, CES, LIT, RUB, BAR, ZN2, CD2), or the atom name as a symbol ("NA" in "ION");
//  - amino acids and nucleotides: the first letter (CA carbon, HG hydrogen), except SE
//    of MSE (selenium);
//  - other residues (ligands, lipids): CL... chlorine, BR... bromine, the whole name FE,
//    ZN, MG, MN or CU (heme iron, chlorophyll magnesium), else the first letter.
// A letter that is no element symbol gives 0.
// From the mass: the element whose standard atomic weight (IUPAC, conventional values;
// hydrogen 1.008) is nearest, if within 0.1 u. Masses under 0.5 u (virtual sites, Drude
// particles) give 0. United-atom masses (CH2 14.027) can fall within 0.1 u of another
// element (N 14.007): such topologies get wrong elements.
#pragma once
#include <string>

namespace ocular {

enum class ResidueClass { Water, Protein, Nucleic, Other };

// Atomic number guessed from `atom_name` in a residue of `residue_name`, of class `cls`,
// that holds `residue_atoms` atoms (1: a lone ion). 0 when no rule applies.
int element_from_atom_name(const std::string& atom_name, const std::string& residue_name, ResidueClass cls,
                           size_t residue_atoms);

// Atomic number of the element whose standard atomic weight is within 0.1 u of
// `mass_u` (the nearest one); 0 if none, or for masses under 0.5 u.
int element_from_mass(double mass_u);

// Standard atomic weight of element `z` (1-92), u; 0 outside that range.
double standard_atomic_weight(int z);

}  // namespace ocular
