// X-PLOR/CHARMM PSF topology files (standard, EXT and NAMD/VMD variants; flags CMAP,
// CHEQ, XPLOR, DRUDE accepted) read into a Structure.
//
// A PSF HAS NO COORDINATES: every position is (0, 0, 0). The trajectory read with it
// supplies them; until then the Structure is a topology only.
//
// Read: the header line ("PSF" and its flags), the !NTITLE section (skipped), the
// !NATOM section: per atom its id, segment id, residue id (a number, maybe with an
// insertion letter: "12A"), residue name, atom name, type, charge and mass. The fields
// are taken as whitespace-separated words; where that fails (a blank segment id) by the
// fixed columns of the standard (I8,1X,A4,1X,A4,1X,A4,1X,A4,1X,A4,1X,2G14.6) or EXT
// (I10,1X,A8,...,A6,1X,2G14.6) format. Later sections (!NBOND, ...) are ignored: Structure
// has no bond list (bonds come from bonds.h).
//
// Elements from the mass (element_guess.h: the nearest standard atomic weight within
// 0.1 u; under 0.5 u a virtual site or Drude particle, element 0), else from the name
// in its residue's context; if no atom has a mass of 0.5 u or more (masses left out),
// all elements come from the names. Chains from the segment id (chain name = segid; a
// blank segid: "A"), residues where the segment, residue id or residue name changes;
// flags as topology_builder.h says. Serial = the atom id.
//
// Every failure is an InputError "name:LINE: what" (or "name: what"): no "PSF" header, no
// !NATOM section, an atom count larger than the lines that follow, a malformed atom line.
#pragma once
#include <string>

#include "common/chem/structure.h"

namespace ocular {

// Whether `text` looks like a PSF file: its first word (after blank lines) is "PSF".
bool looks_like_psf(const std::string& text);

// Reads PSF text; `name` stands for the file in messages and in Structure::source.
Structure read_psf(const std::string& text, const std::string& name);

}  // namespace ocular
