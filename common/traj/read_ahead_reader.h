// A trajectory reader that reads ahead: the frames a run will ask for (its plan) are read on
// a background thread into a bounded cache while the caller computes on the current one, so
// that decoding and disk I/O overlap the per-frame work; a frame asked for again (the
// neighbours of a smoothing window, the two ends of interpolated images) comes from the
// cache instead of the file.
//
// Memory is bounded: at most `capacity` frames are held (the least recently used one not
// among the next `ahead` of the plan is dropped first), whatever the trajectory's length.
// A frame outside the plan is read on the caller's thread, as by the wrapped reader. A
// frame that fails to read on the background thread fails (with the same exception) only
// when, and each time, the caller asks for it: a damaged frame the run never needs is not
// an error. Reads of the wrapped reader are serialized; nothing else of it is touched after
// construction but its const queries.
#pragma once
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "common/traj/trajectory.h"

namespace ocular {

class ReadAheadReader final : public TrajectoryReader {
 public:
  // `plan`: frames in the order the caller will ask for them (sorted and made unique here);
  // `ahead`: how many frames of the plan past the last one asked for are read in advance
  // (0: no background thread, a cache only); `capacity` >= 1: frames held at most.
  ReadAheadReader(std::unique_ptr<TrajectoryReader> inner, std::vector<size_t> plan, size_t capacity, size_t ahead);
  ~ReadAheadReader() override;  // stops the background thread (after the read under way)
  ReadAheadReader(const ReadAheadReader&) = delete;
  ReadAheadReader& operator=(const ReadAheadReader&) = delete;

  const std::string& path() const override { return inner_->path(); }
  const char* format() const override { return inner_->format(); }
  size_t atom_count() const override { return inner_->atom_count(); }
  size_t frame_count() const override { return inner_->frame_count(); }
  const std::string& warning() const override { return inner_->warning(); }
  void read_frame(size_t k, TrajectoryFrame* out) override;

  size_t frames_read() const;    // from the file, on either thread (tests, stats)
  size_t frames_cached() const;  // held now (<= capacity)

 private:
  void run();                           // the background thread
  bool make_room();                     // m_ held: a free slot (evicting); false when none may go
  void keep(size_t k, TrajectoryFrame f);  // m_ held
  bool needed_soon(size_t k) const;     // m_ held: among the next `ahead` frames of the plan

  std::unique_ptr<TrajectoryReader> inner_;
  std::vector<size_t> plan_;
  size_t capacity_, ahead_;
  mutable std::mutex m_;
  std::condition_variable cv_;
  std::mutex file_;  // serializes inner_->read_frame
  struct Entry {
    TrajectoryFrame frame;
    uint64_t used = 0;
  };
  std::map<size_t, Entry> cache_;
  std::map<size_t, std::exception_ptr> failed_;  // frames the background thread could not read
  std::set<size_t> in_flight_;                  // being read (by either thread)
  size_t cursor_ = 0;                           // index in plan_ of the last frame asked for
  uint64_t clock_ = 0;
  size_t reads_ = 0;
  bool stop_ = false;
  std::thread thread_;
};

// The frames a reader with `capacity` frames may hold within `max_bytes` of coordinates
// (24 bytes an atom a frame), at least 2.
size_t read_ahead_capacity(size_t atom_count, size_t wanted_frames, size_t max_bytes = size_t(512) << 20);

}  // namespace ocular
