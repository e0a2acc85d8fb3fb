// Per-element data: symbol, van der Waals radius, covalent radius and CPK color.
//
// Sources (each value in element_data.cpp names its own):
//  - van der Waals radii: A. Bondi, J. Phys. Chem. 68, 441 (1964), hydrogen 1.20 A
//    included, for every element Bondi tabulates; for main-group elements Bondi lacks,
//    the values M. Mantina et al., J. Phys. Chem. A 113, 5806 (2009) derived to be
//    consistent with Bondi's; for the other elements up to lawrencium (most transition
//    metals, lanthanides, actinides) gemmi's table (gemmi::vdw_radius(), gemmi 0.5.7:
//    Wikipedia's data page, gaps from cctbx's van_der_waals_radii.py), e.g. Fe 1.26,
//    Mn 1.19, Mo 1.75. A fallback of 2.0 A remains only where nothing is published:
//    unknown atoms (Z = 0) and Rf-Og (Z > 103). `radius_source` says which applies.
//  - covalent radii: B. Cordero et al., Dalton Trans. 2832 (2008) (carbon: sp3,
//    0.76 A; Mn, Fe, Co: low-spin values), used for bond detection; 1.50 A where
//    Cordero gives none (Z > 96, unknown).
//  - colors: the Jmol CPK palette, sRGB components in 0..1 (not linear).
#pragma once
#include <string>

#include "common/base/color.h"

namespace ocular {

struct ElementInfo {
  const char* symbol;        // "C", "Fe"; "X" for unknown (Z = 0)
  float vdw_radius_A;        // van der Waals radius, Angstrom
  float covalent_radius_A;   // single-bond covalent radius, Angstrom
  Rgb cpk_srgb;              // Jmol CPK color, sRGB 0..1
  const char* radius_source; // "Bondi 1964", "Mantina 2009", "gemmi 0.5.7 ..." or
                             // "fallback 2.0 A ..."
};

// Highest atomic number in the table (oganesson).
constexpr int kMaxAtomicNumber = 118;
// Radius used where no published value applies: unknown atoms (Z = 0) and the
// superheavy elements Rf-Og (Z > 103).
constexpr float kFallbackVdwRadiusA = 2.0f;

// Data of element `atomic_number`; out-of-range numbers give the Z = 0 (unknown) entry.
const ElementInfo& element_info(int atomic_number);

// Atomic number of a symbol, case-insensitive, surrounding blanks ignored ("FE", "fe",
// " Fe" -> 26). "D" (deuterium) gives 1. Unknown or empty: 0.
int element_from_symbol(const std::string& symbol);

}  // namespace ocular
