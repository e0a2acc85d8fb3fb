// ReadAheadReader (common/traj/read_ahead_reader.h) over an in-memory trajectory whose
// frame k has every coordinate k + atom / 1000: it returns the wrapped reader's frames, reads
// the plan ahead on its own thread, reads each frame of a smoothing sweep once, never holds
// more than its capacity, reports a frame that failed on the background thread only when
// that frame is asked for, and stops cleanly in the middle of slow reads.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <functional>
#include <memory>
#include <thread>

#include "common/base/error.h"
#include "common/traj/read_ahead_reader.h"

namespace ocular {
namespace {

struct Counters {
  std::atomic<int> reads{0};
  std::atomic<int> concurrent{0}, max_concurrent{0};
  std::atomic<bool> off_caller_thread{false};
};

class FakeReader : public TrajectoryReader {
 public:
  FakeReader(size_t frames, Counters* c, size_t bad = SIZE_MAX, int sleep_ms = 0)
      : frames_(frames), c_(c), bad_(bad), sleep_ms_(sleep_ms), caller_(std::this_thread::get_id()) {}
  const std::string& path() const override { return path_; }
  const char* format() const override { return "fake"; }
  size_t atom_count() const override { return 3; }
  size_t frame_count() const override { return frames_; }
  const std::string& warning() const override { return warning_; }
  void read_frame(size_t k, TrajectoryFrame* out) override {
    const int now = ++c_->concurrent;
    if (now > c_->max_concurrent) c_->max_concurrent = now;
    if (std::this_thread::get_id() != caller_) c_->off_caller_thread = true;
    if (sleep_ms_) std::this_thread::sleep_for(std::chrono::milliseconds(sleep_ms_));
    ++c_->reads;
    --c_->concurrent;
    if (k >= frames_) throw InputError("fake.xtc: frame " + std::to_string(k) + " is past the end");
    if (k == bad_) throw InputError("fake.xtc: frame " + std::to_string(k) + " at byte 123: damaged");
    out->position_A.clear();
    for (int i = 0; i < 3; ++i) out->position_A.push_back(Vec3d{1, 1, 1} * (double(k) + i / 1000.0));
    out->time_ps = double(k) * 2;
  }

 private:
  size_t frames_;
  Counters* c_;
  size_t bad_;
  int sleep_ms_;
  std::thread::id caller_;
  std::string path_ = "fake.xtc", warning_;
};

bool eventually(const std::function<bool()>& f) {
  for (int i = 0; i < 2000; ++i) {
    if (f()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return f();
}

std::vector<size_t> all(size_t n) {
  std::vector<size_t> v;
  for (size_t k = 0; k < n; ++k) v.push_back(k);
  return v;
}

TEST(ReadAheadReader, ReturnsTheFramesAndReadsAheadOnItsOwnThread) {
  Counters c;
  ReadAheadReader r(std::make_unique<FakeReader>(50, &c), all(50), 6, 4);
  EXPECT_EQ(r.frame_count(), 50u);
  EXPECT_EQ(r.atom_count(), 3u);
  EXPECT_STREQ(r.format(), "fake");
  TrajectoryFrame f;
  r.read_frame(0, &f);
  ASSERT_EQ(f.position_A.size(), 3u);
  EXPECT_EQ(f.position_A[2].x, 0.002);
  // Frames 1..3 are read without being asked for, on the background thread.
  EXPECT_TRUE(eventually([&] { return r.frames_read() >= 4; }));
  EXPECT_TRUE(c.off_caller_thread);
  for (size_t k = 0; k < 50; ++k) {
    r.read_frame(k, &f);
    EXPECT_EQ(f.position_A[1].y, double(k) + 0.001) << k;
    EXPECT_EQ(*f.time_ps, 2.0 * double(k));
    EXPECT_LE(r.frames_cached(), 6u);
  }
  EXPECT_EQ(r.frames_read(), 50u);  // each once
  EXPECT_LE(c.max_concurrent, 1);   // the wrapped reader is never entered twice at once
  // Outside the plan order, and again: from the cache or the file, the same values.
  r.read_frame(7, &f);
  EXPECT_EQ(f.position_A[0].z, 7.0);
}

TEST(ReadAheadReader, ASmoothingSweepReadsEachFrameOnce) {
  // A window of 5 frames around each of 0..39 (clipped at the ends): 5 requests a frame.
  for (size_t ahead : {size_t(0), size_t(4)}) {
    Counters c;
    const size_t capacity = ahead + 5 + 1;
    ReadAheadReader r(std::make_unique<FakeReader>(40, &c), all(40), capacity, ahead);
    TrajectoryFrame f;
    for (size_t k = 0; k < 40; ++k)
      for (size_t j = k >= 2 ? k - 2 : 0; j <= std::min<size_t>(39, k + 2); ++j) {
        r.read_frame(j, &f);
        EXPECT_EQ(f.position_A[0].x, double(j));
        EXPECT_LE(r.frames_cached(), capacity);
      }
    EXPECT_EQ(r.frames_read(), 40u) << "ahead " << ahead;
  }
}

TEST(ReadAheadReader, ADamagedFrameFailsOnlyWhenAskedFor) {
  Counters c;
  ReadAheadReader r(std::make_unique<FakeReader>(20, &c, 5), all(20), 8, 4);
  TrajectoryFrame f;
  r.read_frame(3, &f);  // the background thread reads 4..6 and meets the damage at 5
  EXPECT_TRUE(eventually([&] { return r.frames_read() >= 4; }));
  r.read_frame(4, &f);
  EXPECT_EQ(f.position_A[0].x, 4.0);
  for (int twice = 0; twice < 2; ++twice) {
    try {
      r.read_frame(5, &f);
      FAIL() << "frame 5 is damaged";
    } catch (const InputError& e) {
      EXPECT_STREQ(e.what(), "fake.xtc: frame 5 at byte 123: damaged");
    }
  }
  r.read_frame(6, &f);
  EXPECT_EQ(f.position_A[0].x, 6.0);
  EXPECT_THROW(r.read_frame(99, &f), InputError);  // past the end: the wrapped reader's error
}

TEST(ReadAheadReader, StopsInTheMiddleOfSlowReads) {
  Counters c;
  const auto t0 = std::chrono::steady_clock::now();
  {
    ReadAheadReader r(std::make_unique<FakeReader>(1000, &c, SIZE_MAX, 50), all(1000), 16, 16);
    TrajectoryFrame f;
    r.read_frame(0, &f);
  }
  // Destroyed after the read under way: far from the 16 frames x 50 ms of the window.
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 0.5);
  EXPECT_LE(c.reads, 4);
}

TEST(ReadAheadReader, CapacityFitsTheMemoryBound) {
  EXPECT_EQ(read_ahead_capacity(3341, 10), 10u);
  // 47,000 atoms are 1.1 MB a frame: 512 MiB holds 475 of them.
  EXPECT_EQ(read_ahead_capacity(47000, 1002), size_t(512u << 20) / (47000 * 24));
  EXPECT_EQ(read_ahead_capacity(size_t(1) << 30, 100), 2u);  // never fewer than 2
}

}  // namespace
}  // namespace ocular
