#include "cli/trajectory_frames.h"

#include <algorithm>
#include <cstdio>

#include "cli/frame_distributor.h"
#include "common/base/error.h"
#include "common/chem/selection.h"
#include "common/traj/frame_range.h"
#include "common/traj/read_ahead_reader.h"
#include "common/traj/superposition.h"

namespace ocular::cli {

TrajectoryFrames::TrajectoryFrames(const std::string& trajectory_path, const std::string& frames_spec,
                                   const Structure& topology, const std::string& fit_selection,
                                   const FrameProcessing& processing)
    : reader_(open_trajectory(trajectory_path)), structure_(std::make_shared<Structure>(topology)),
      processing_(processing) {
  structure_->has_coordinates = true;  // the frames give them
  if (processing.smooth == 0 || processing.smooth % 2 == 0 || processing.smooth > 1001)
    throw InputError("--smooth " + std::to_string(processing.smooth) + ": the window must be an odd number of frames, 1 to 1001");
  if (reader_->atom_count() != topology.atom_count())
    throw InputError(trajectory_path + ": " + std::to_string(reader_->atom_count()) + " atoms a frame, but the topology " +
                     topology.source + " has " + std::to_string(topology.atom_count()));
  if (!reader_->warning().empty() && mpi_rank_from_environment() == 0)
    std::fprintf(stderr, "ocular: warning: %s: %s\n", trajectory_path.c_str(), reader_->warning().c_str());
  frames_ = frames_in(parse_frame_range(frames_spec, "--frames"), reader_->frame_count(), "--frames");
  // Read ahead (common/traj/read_ahead_reader.h): the frames of the range and their smoothing
  // windows, a few frames in advance on a background thread, except under MPI, where the
  // next frame a rank gets is not known (then a cache only, for the windows).
  {
    const size_t half = processing.smooth / 2, count = reader_->frame_count();
    std::vector<size_t> plan;
    for (size_t k : frames_)
      for (size_t j = k >= half ? k - half : 0; j <= std::min(count - 1, k + half); ++j)
        if (plan.empty() || j > plan.back()) plan.push_back(j);
    const size_t ahead = under_mpi() ? 0 : kReadAheadFrames;
    const size_t capacity = read_ahead_capacity(reader_->atom_count(), ahead + processing.smooth + 1);
    reader_ = std::make_unique<ReadAheadReader>(std::move(reader_), std::move(plan), capacity, ahead);
  }
  const std::vector<uint8_t> mask = evaluate_selection(topology, fit_selection);
  for (size_t i = 0; i < mask.size(); ++i)
    if (mask[i]) fit_atoms_.push_back(uint32_t(i));
  if (processing.unwrap) {
    reader_->read_frame(0, &frame_);
    if (!frame_.box)
      throw InputError(trajectory_path + ": --unwrap: frame 0 has no periodic box (the format or the file stores none)");
    unwrapper_ = std::make_unique<PbcUnwrapper>(topology, *frame_.box, frame_.position_A);
  }
  if (!fit_atoms_.empty()) {
    read_processed(0, &frame_);
    for (uint32_t i : fit_atoms_) fit_reference_.push_back(frame_.position_A[i]);
  }
}

// Frame k as read and unwrapped (not smoothed).
void TrajectoryFrames::read_processed(size_t k, TrajectoryFrame* out) {
  reader_->read_frame(k, out);
  if (unwrapper_) {
    if (!out->box) throw InputError(reader_->path() + ": --unwrap: frame " + std::to_string(k) + " has no periodic box");
    unwrapper_->unwrap(*out->box, &out->position_A);
  }
}

void TrajectoryFrames::load(size_t k) {
  read_processed(k, &frame_);
  if (processing_.smooth > 1) {
    const size_t half = processing_.smooth / 2, count = reader_->frame_count();
    const size_t lo = k >= half ? k - half : 0, hi = std::min(count - 1, k + half);
    std::vector<Vec3d> sum(frame_.position_A.size(), Vec3d{0, 0, 0});
    std::vector<Vec3d> fit_here, fit_there;
    for (uint32_t i : fit_atoms_) fit_here.push_back(frame_.position_A[i]);
    TrajectoryFrame other;
    for (size_t j = lo; j <= hi; ++j) {
      const TrajectoryFrame* f = &frame_;
      if (j != k) {
        read_processed(j, &other);
        f = &other;
      }
      if (!fit_atoms_.empty() && j != k) {
        fit_there.clear();
        for (uint32_t i : fit_atoms_) fit_there.push_back(f->position_A[i]);
        const Superposition sp = superpose(fit_there, fit_here);
        for (size_t i = 0; i < sum.size(); ++i) sum[i] += sp.apply(f->position_A[i]);
      } else {
        for (size_t i = 0; i < sum.size(); ++i) sum[i] += f->position_A[i];
      }
    }
    const double w = 1.0 / double(hi - lo + 1);
    for (size_t i = 0; i < sum.size(); ++i) frame_.position_A[i] = sum[i] * w;
  }
  structure_->position = frame_.position_A;
  rmsd_A_.reset();
  fit_.reset();
  if (fit_atoms_.empty()) return;
  std::vector<Vec3d> mobile;
  mobile.reserve(fit_atoms_.size());
  for (uint32_t i : fit_atoms_) mobile.push_back(frame_.position_A[i]);
  fit_ = superpose(mobile, fit_reference_);
  rmsd_A_ = fit_->rmsd_A;
}

std::shared_ptr<const Structure> TrajectoryFrames::fitted_structure() {
  if (!fit_) return structure_;
  if (!fitted_) fitted_ = std::make_shared<Structure>(*structure_);
  for (size_t i = 0; i < structure_->position.size(); ++i) fitted_->position[i] = fit_->apply(structure_->position[i]);
  return fitted_;
}

}  // namespace ocular::cli
