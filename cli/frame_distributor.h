// Frames of a trajectory spread over MPI ranks (`mpirun -np N ocular render|area ...`):
// under mpirun with more than one rank (Open MPI's OMPI_COMM_WORLD_SIZE, or PMI_SIZE) the
// module ocular-mpi.so is loaded (cli/mpi/mpi_frames.h) and rank 0 hands out frame
// indices one at a time (dynamic scheduling); otherwise this process takes every frame in
// order and nothing of MPI is loaded. Each rank renders with all its TBB threads.
#pragma once
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace ocular::cli {

class FrameDistributor {
 public:
  FrameDistributor();   // DeviceError when under mpirun and the MPI module cannot start
  ~FrameDistributor();  // MPI_Finalize
  FrameDistributor(const FrameDistributor&) = delete;
  FrameDistributor& operator=(const FrameDistributor&) = delete;

  bool distributed() const { return size_ > 1; }
  int rank() const { return rank_; }
  int size() const { return size_; }
  // Hands out 0 .. count-1 (every rank calls it once, with the same count).
  void begin(size_t count);
  // The next index for this rank; none when all are handed out.
  std::optional<size_t> next();
  // Collective: on rank 0 every rank's `mine`, in rank order; elsewhere empty.
  std::vector<std::string> gather(const std::string& mine);
  // Collective: whether any rank passed true.
  bool any(bool mine);
  // Hands out 0 .. count-1 (begin) and runs body(i) for each index this rank gets. In one
  // process an exception from body propagates. Under MPI a failing index is said in one
  // line naming its frame (frame_of(i)), the rank goes on with the others, and the result
  // is true (the caller then fails the run after the collectives, any()).
  template <class FrameOf, class Body>
  bool run(size_t count, FrameOf frame_of, Body body) {
    bool failed = false;
    begin(count);
    while (const std::optional<size_t> i = next()) {
      try {
        body(*i);
      } catch (const std::exception& e) {
        if (!distributed()) throw;
        report_failure(frame_of(*i), e.what());
        failed = true;
      }
    }
    return failed;
  }

 private:
  void report_failure(size_t frame, const char* what) const;  // "ocular: error: MPI rank R: frame K: ..."
  struct Api;
  Api* api_ = nullptr;
  int rank_ = 0, size_ = 1;
  size_t count_ = 0, next_ = 0;
};

// Whether this process was started by mpirun with more than one rank.
bool under_mpi();
// This process's MPI rank from mpirun's environment (0 outside MPI): warnings that every
// rank would repeat are said by rank 0 alone.
int mpi_rank_from_environment();

}  // namespace ocular::cli
