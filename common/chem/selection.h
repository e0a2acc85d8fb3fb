// Atom selection language.
//
//   all | none | protein | nucleic | water | hetero | hydrogen
//   backbone                 N, CA, C, O of protein residues
//   chain A B                author chain names (case-sensitive)
//   resname ALA GLY          residue names (case-insensitive)
//   resid 10-20 25 -3        author sequence numbers; ranges inclusive
//   index 0-99 120           0-based atom indices; ranges inclusive
//   element C N O            element symbols (case-insensitive; D = hydrogen)
//   name CA CB               atom names (case-insensitive)
//   not X, X and Y, X or Y, ( X )
//
// Precedence: not > and > or. Keywords are case-insensitive. A value list runs until
// the next keyword, parenthesis or the end. "hetero" follows the ATOM_HETERO flag, which
// includes waters (use "hetero and not water" for ligands).
//
// Errors are InputErrors quoting the expression, naming the problem, the offending token
// and its 1-based column, e.g.
//   selection "chain A and" : expected a term after 'and' at column 12
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "common/chem/structure.h"

namespace ocular {

// Mask of s.atom_count() entries: 1 = selected, 0 = not.
std::vector<uint8_t> evaluate_selection(const Structure& s, const std::string& expr);

// Parses only (for validating scenes before a structure is loaded); throws like
// evaluate_selection does on a syntax error.
void check_selection_syntax(const std::string& expr);

}  // namespace ocular
