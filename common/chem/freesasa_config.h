// FreeSASA classifier configuration files as radius tables (`ocular area --radii FILE`).
//
// The format (FreeSASA 2.1's "Classifier configuration files" page; Debian ships
// /usr/share/freesasa/protor.config, naccess.config, oons.config):
//
//   name: ProtOr            # optional, once; the rest of the line is the name
//   types:                  # TYPE RADIUS CLASS
//   C4H1 1.88 apolar
//   O1H0 1.42 polar
//   atoms:                  # RESIDUE ATOM TYPE
//   ANY CA C4H1             # ANY: every residue without an entry of its own for CA
//   ALA O  O1H0
//
// Rules as Ocular reads them:
//  - '#' starts a comment; blank lines are ignored; fields are separated by blanks.
//  - A line whose first word is "types:" or "atoms:" opens that section (what follows on
//    the same line belongs to it); each section at most once, in either order. Atom lines
//    may refer to types defined further down.
//  - Type lines have exactly three fields; the radius is a finite number in
//    (0, kMaxTableRadiusA] A; the class (polar, apolar, ...) is read but not used. Type
//    names are case-sensitive, as in FreeSASA; a type defined twice is an error.
//  - Atom lines have exactly three fields and name a defined type. Residue and atom names
//    are case-insensitive. Residue ANY (or '*') is the wildcard: an exact residue entry
//    wins over it, as in FreeSASA. A repeated (residue, atom) is an error.
//  - A line before any section (other than name:) is an error, and so is a file without
//    atom entries.
// Every error is an InputError naming the file and line (file only for a table without
// entries). FreeSASA itself warns about and skips duplicates; Ocular refuses them.
#pragma once
#include <string>
#include <vector>

#include "common/chem/protor_radii.h"

namespace ocular {

// One non-blank line of a radius file: its 1-based number and its blank-separated words,
// a '#' comment removed (both formats, protor_radii.h and this one, read lines so).
struct RadiusFileLine {
  int number;
  std::vector<std::string> words;
};
std::vector<RadiusFileLine> radius_file_lines(const std::string& text);

// Whether `text` is in FreeSASA's format: some line (comments aside) starts with the
// word "types:", "atoms:" or "name:".
bool looks_like_freesasa_config(const std::string& text);

// Parses a FreeSASA configuration; `name_for_messages` stands for the file in errors.
RadiiTable parse_freesasa_config(const std::string& text, const std::string& name_for_messages);

}  // namespace ocular
