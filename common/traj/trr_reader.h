// GROMACS TRR trajectories (full-precision positions, velocities and forces): an own
// reader that indexes the frame headers on open and reads one frame's positions at a time.
#pragma once
#include <memory>
#include <string>

#include "common/traj/trajectory.h"

namespace ocular {

// Opens a TRR file, single or double precision (decided per frame by its sizes, as GROMACS
// does); see trajectory.h for what a reader promises. Each frame: the magic number 1993,
// the version string "GMX_trn_file", the sizes of the blocks that follow (box, virial,
// pressure, x, v, f), natoms, step, nre, time (ps) and lambda, then the blocks. Positions
// (x) and the box are read and converted to Angstrom (a box of nine zeros, or none, is
// reported as none); virial, pressure, velocities and forces are skipped by their sizes.
//
// Frames without positions (GROMACS writes them when velocities or forces are saved more
// often than positions) are skipped: they get no frame number, and warning() says how many
// were left out. A file none of whose frames has positions is an InputError. natoms must be
// the same in every frame. In messages from opening, "frame K" counts every frame of the
// file; in messages from read_frame, it is the reader's frame number (the byte offset is
// the same in both). Not thread-safe: read_frame reuses one buffer.
std::unique_ptr<TrajectoryReader> open_trr(const std::string& path);

}  // namespace ocular
