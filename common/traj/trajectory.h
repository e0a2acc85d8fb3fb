// Molecular-dynamics trajectories: the coordinates of one topology's atoms over frames,
// read frame by frame from XTC, TRR (GROMACS), DCD (CHARMM/NAMD) or a multi-model PDB.
//
// A reader indexes its file when it opens (the byte offset of every complete frame, found
// by reading frame headers only), so frame k is random access and the frame count is the
// file's, not a header's claim (a DCD's NSET may disagree with its size). A file damaged
// after some complete frames opens with those frames and says so in warning(); a file
// with no complete frame is an InputError. Coordinates are converted to Angstrom (XTC/TRR
// store nm) and held in double; memory is one frame at a time (the index is 8 to 16
// bytes a frame), whatever the file's size.
//
// Every failure is an InputError with one line naming the file, and where it applies the
// frame (0-based) and the byte offset: "traj.xtc: frame 12 at byte 40960: ...". Nothing a
// reader does exits the process or reads past what the header sizes allow.
#pragma once
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "common/base/vec3.h"

namespace ocular {

// The periodic box of a frame: three edge vectors in Angstrom (GROMACS's triclinic
// convention: a along x, b in the xy plane; DCD's a, b, c, alpha, beta, gamma are
// converted to it).
struct UnitCell {
  Vec3d a, b, c;
};

struct TrajectoryFrame {
  std::vector<Vec3d> position_A;   // one per atom, Angstrom
  std::optional<double> time_ps;   // where the format stores it (XTC, TRR; DCD: start + k * delta)
  std::optional<int64_t> step;     // MD integration step, where stored
  std::optional<UnitCell> box;     // where stored
};

class TrajectoryReader {
 public:
  virtual ~TrajectoryReader() = default;
  virtual const std::string& path() const = 0;
  virtual const char* format() const = 0;  // "xtc", "trr", "dcd", "pdb"
  virtual size_t atom_count() const = 0;
  virtual size_t frame_count() const = 0;
  // Reads frame k (0-based) into *out (position_A resized to atom_count()). InputError for
  // k >= frame_count(), a damaged frame, or non-finite or absurd (|x| > 1e7 A) coordinates.
  virtual void read_frame(size_t k, TrajectoryFrame* out) = 0;
  // Empty, or one line saying what was left out (e.g. "truncated at byte 123456 after 98
  // complete frames; the rest is ignored").
  virtual const std::string& warning() const = 0;
};

// Opens `path` by its content (XTC/TRR magic numbers, DCD's record marker and "CORD",
// PDB records), not its name. InputError for a missing, unreadable or unknown file.
std::unique_ptr<TrajectoryReader> open_trajectory(const std::string& path);

}  // namespace ocular
