// GROMACS XTC trajectories (compressed coordinates, Frans van Hoesel's xdr3dfcoord): an own
// reader that indexes the frame headers on open and decodes one frame at a time.
#pragma once
#include <memory>
#include <string>

#include "common/traj/trajectory.h"

namespace ocular {

// Opens an XTC file (see trajectory.h for what a reader promises). Each frame: the magic
// number 1995, natoms, step, time (ps), the box (3x3 nm, rows a, b, c), then natoms raw
// floats for natoms <= 9, else the compressed coordinates. Coordinates and box are
// converted to Angstrom; a box of nine zeros (no periodic box) is reported as none.
// natoms must be the same in every frame. Frames with GROMACS 2023's magic number 2023
// (very large systems, a 64-bit byte count) are not supported: such a frame stops the index
// like a damaged one. Not thread-safe: read_frame reuses one buffer.
std::unique_ptr<TrajectoryReader> open_xtc(const std::string& path);

}  // namespace ocular
