// Reading molecular structures (PDB, mmCIF, GRO, PSF, and gzip of any) into a Structure.
// GRO and PSF have readers of their own (gro_reader.h, psf_reader.h; a PSF has no
// coordinates: all positions are 0).
//
// One model is read. Of the alternate locations of an atom site, the conformer with
// the highest occupancy is kept (ties: the first in the file). Flags (water, hetero,
// protein, nucleic, hydrogen), residues, chains and van der Waals radii
// (element_data.h) are filled in.
//
// Every failure is an InputError with a one-line message that names the file, and for
// a bad PDB line its number ("file:12: ..."): missing or unreadable file, corrupt gzip,
// unknown format, truncated or malformed ATOM/HETATM records, non-finite or absurd
// (|x| > 1e7 A) coordinates, a model number out of range, no atoms.
//
// Legacy PDB files with an ID and line serial in columns 73-80 (e.g. 1995 releases)
// are recognised and read as 72-column files; elements then come from atom names.
#pragma once
#include <string>

#include "common/chem/structure.h"

namespace ocular {

struct LoadOptions {
  int model = 1;  // 1-based model index (position in the file, not the MODEL number)
};

// Reads `path`. The format comes from the content (mmCIF starts with "data_", PSF with
// "PSF", GRO has a title, an atom count and fixed-column atom lines, PDB has PDB
// records); for GRO, the model is the frame. gzip is recognised by its magic bytes
// (".gz" names are not required).
Structure load_structure(const std::string& path, const LoadOptions& options = {});

// Parses text held in memory (e.g. an embedded PDB file): mmCIF if it starts with
// "data_" (after blanks and comments), PSF or GRO if it looks like one, else PDB.
// `name_for_messages` stands in for the path in Structure::source and in error messages.
Structure load_structure_from_memory(const std::string& text, const std::string& name_for_messages,
                                     const LoadOptions& options = {});

// Largest coordinate magnitude accepted, Angstrom: anything beyond is a corrupt file.
constexpr double kMaxAbsCoordinateA = 1e7;

}  // namespace ocular
