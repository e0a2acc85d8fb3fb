// A subcommand over a trajectory (`ocular area|render TOPOLOGY TRAJECTORY --frames A:B[:STEP]`):
// the trajectory opened and checked against the topology, the frames of the range, and
// each frame's coordinates put into a copy of the topology, with the RMSD of the fit
// selection after superposition onto the trajectory's frame 0 (common/traj/superposition.h).
// The frames of the range are read ahead on a background thread into a bounded cache.
#pragma once
#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "common/chem/structure.h"
#include "common/traj/pbc_unwrap.h"
#include "common/traj/superposition.h"
#include "common/traj/trajectory.h"

namespace ocular::cli {

// What is done to each frame after it is read, in this order: periodic unwrapping, then
// temporal smoothing (the mean of the window's frames, each superposed onto this frame on
// the fit atoms first, so that a tumbling molecule does not blur).
struct FrameProcessing {
  bool unwrap = false;     // make molecules whole in the frame's box (common/traj/pbc_unwrap.h)
  size_t smooth = 1;       // window in frames (odd; 1 = none), clipped at the trajectory's ends
};

class TrajectoryFrames {
 public:
  // Frames read in advance of the one being processed (common/traj/read_ahead_reader.h).
  static constexpr size_t kReadAheadFrames = 4;

  // InputError (one line naming the file) for an unreadable trajectory, an atom count that
  // is not the topology's, or a range outside the file. `fit_selection` picks the atoms
  // of the RMSD (none selected: no RMSD).
  TrajectoryFrames(const std::string& trajectory_path, const std::string& frames_spec, const Structure& topology,
                   const std::string& fit_selection, const FrameProcessing& processing = {});

  const std::vector<size_t>& frames() const { return frames_; }
  const TrajectoryReader& reader() const { return *reader_; }
  // Reads frame k into `frame()` and its coordinates into `structure()`.
  void load(size_t k);
  const TrajectoryFrame& frame() const { return frame_; }
  std::shared_ptr<const Structure> structure() const { return structure_; }
  // The same frame superposed onto frame 0 on the fit atoms (every atom moved by the fit's
  // rigid motion); the frame as read when there are no fit atoms.
  std::shared_ptr<const Structure> fitted_structure();
  // RMSD (A) of the fit atoms after superposition onto frame 0; none without fit atoms.
  std::optional<double> rmsd_A() const { return rmsd_A_; }

 private:
  std::unique_ptr<TrajectoryReader> reader_;
  std::vector<size_t> frames_;
  TrajectoryFrame frame_;
  std::shared_ptr<Structure> structure_;
  std::vector<uint32_t> fit_atoms_;
  std::vector<Vec3d> fit_reference_;
  std::optional<double> rmsd_A_;
  std::optional<Superposition> fit_;
  std::shared_ptr<Structure> fitted_;
  FrameProcessing processing_;
  std::unique_ptr<PbcUnwrapper> unwrapper_;
  void read_processed(size_t k, TrajectoryFrame* out);
};

}  // namespace ocular::cli
