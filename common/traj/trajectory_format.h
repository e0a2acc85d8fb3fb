// Which trajectory format a file holds, from its first bytes (not its name).
#pragma once
#include <string>

namespace ocular {

enum class TrajectoryFormat { Xtc, Trr, Dcd, Pdb, Unknown };

const char* to_string(TrajectoryFormat f);  // "xtc", "trr", "dcd", "pdb", "unknown"

// XTC: the XDR (big-endian) int 1995 at byte 0; TRR: 1993; DCD: a Fortran record marker
// of 84 (either byte order, 4- or 8-byte markers) followed by "CORD"; PDB: text whose
// first record is a PDB record (HEADER, TITLE, REMARK, CRYST1, MODEL, ATOM, HETATM, ...).
// InputError (one line naming the file) when it cannot be opened or read.
TrajectoryFormat detect_trajectory_format(const std::string& path);
// The same from the first bytes of a file (at most 64 are looked at).
TrajectoryFormat detect_trajectory_format_from_bytes(const unsigned char* data, size_t size);

}  // namespace ocular
