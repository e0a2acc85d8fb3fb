// GROMACS GRO structure files: one frame (the first, or the one asked for) read into a
// Structure.
//
// Layout per frame: a title line; the atom count; one fixed-column line per atom
// (residue number 1-5, residue name 6-10, atom name 11-15, atom number 16-20, then x, y,
// z in nm and optionally vx, vy, vz, each field as wide as the distance between the
// first two decimal points from column 21 on, as GROMACS reads it: 8 for %8.3f, wider
// for higher precision); a box line (3 or 9 numbers, nm; checked, not kept: Structure
// has no box). Several frames may follow one another; LoadOptions::model picks one.
//
// Coordinates are converted to Angstrom. GRO has no elements and no chains: elements
// are guessed from atom and residue names (element_guess.h: CA of an amino acid is
// carbon, CA of a one-atom residue calcium, OW/HW of water oxygen/hydrogen, TIP4P's MW
// unknown); all atoms are in one chain named "A" (no robust rule tells molecules apart
// from a GRO file alone). Residues start where the residue number or name changes;
// flags as topology_builder.h says. Atom numbers wrap at 100000 in large files: the
// serial is the atom's position (1-based) where the written number agrees with it
// modulo 100000, else the written number.
//
// Every failure is an InputError "name:LINE: what" (or "name: what"): a missing or
// malformed atom count, fewer lines than the count needs, a truncated or malformed atom
// line, a non-finite or absurd coordinate (|x| > 1e7 A), a missing or malformed box line.
#pragma once
#include <string>

#include "common/chem/structure.h"

namespace ocular {

// Whether `text` looks like a GRO file: line 2 is a positive whole number and line 3 an
// atom line (a residue number in columns 1-5, decimal points from column 21 on).
bool looks_like_gro(const std::string& text);

// Reads frame `frame` (1-based) of GRO text; `name` stands for the file in messages and
// in Structure::source.
Structure read_gro(const std::string& text, const std::string& name, int frame = 1);

}  // namespace ocular
