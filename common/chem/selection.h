// Atom selection language (VMD-like, with PyMOL aliases): keywords such as protein,
// chain A, resid 10 to 20, name C*, beta > 50, within 5 of ligand, same residue as X,
// combined with not/and/or and parentheses. The grammar, every keyword's exact
// definition and the error messages are in docs/selection-language.md.
//
// Nothing is guessed: an unknown word, character or operator is an InputError quoting
// the expression, naming the problem and its 1-based column, e.g.
//   selection "chain A and" : expected a term after 'and' at column 12
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "common/chem/structure.h"

namespace ocular {

// Mask of s.atom_count() entries: 1 = selected, 0 = not.
std::vector<uint8_t> evaluate_selection(const Structure& s, const std::string& expr);

// Parses only (for validating scenes before a structure is loaded); throws exactly when
// evaluate_selection does (every error is a syntax error).
void check_selection_syntax(const std::string& expr);

}  // namespace ocular
