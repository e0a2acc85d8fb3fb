// DCD trajectories (CHARMM, NAMD, X-PLOR): an own reader of the Fortran-record layout,
// hardened against damaged and hostile files.
//
// Layout: a header of three or four records (84 bytes "CORD" + the 20 ints ICNTRL; the
// title, NTITLE lines of 80 bytes; NATOM; with NAMNF fixed atoms, the 1-based indices of
// the free atoms), then per frame an optional unit-cell record (6 doubles), the X, Y and
// Z records (float32 Angstrom) and, in 4D files, a fourth record that is skipped. Either
// byte order (told by the first record marker, 84) and 4- or 8-byte record markers.
//   ICNTRL[0] NSET, [1] ISTART, [2] NSAVC, [8] NAMNF, [9] DELTA (AKMA time units: a
//   float in CHARMM files, a double over [9..10] in X-PLOR files, as in VMD's and
//   MDAnalysis' readers), [10] unit cell present, [11] 4D, [19] CHARMM version (0 for
//   X-PLOR; only CHARMM files have the unit-cell and 4D flags).
// The unit cell is stored as A, gamma, B, beta, alpha, C; the angles as degrees or as
// their cosines (CHARMM, NAMD > 2.5), or the six numbers are a symmetric box matrix (new
// CHARMM): told apart as MDAnalysis does, and converted to edge vectors (a along x, b in
// the xy plane). A, B and C all zero: no box.
// Fixed atoms: frame 0 holds all atoms, later frames only the free ones; the fixed atoms
// keep frame 0's positions (held in memory from the open on).
//
// Frames are indexed on open from the header (every frame after the first has the same
// size): the frame count is that of the complete frames in the file, whatever NSET says;
// a disagreement or a partial last frame is reported in warning(). Each record marker is
// checked when its frame is read. time_ps = (ISTART + k NSAVC) DELTA * 0.0488882129 ps
// where DELTA is set (finite, non-zero); step = ISTART + k NSAVC.
#pragma once
#include <memory>
#include <string>

#include "common/traj/trajectory.h"

namespace ocular {

// One AKMA time unit in picoseconds.
constexpr double kAkmaTimePs = 0.0488882129;

// Opens a DCD file. InputError (one line naming the path) for a missing or unreadable
// file, a file that is not a DCD, a damaged header or one with no complete frame.
std::unique_ptr<TrajectoryReader> open_dcd(const std::string& path);

}  // namespace ocular
