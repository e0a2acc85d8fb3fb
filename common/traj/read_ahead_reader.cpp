#include "common/traj/read_ahead_reader.h"

#include <algorithm>

namespace ocular {

ReadAheadReader::ReadAheadReader(std::unique_ptr<TrajectoryReader> inner, std::vector<size_t> plan, size_t capacity,
                                 size_t ahead)
    : inner_(std::move(inner)), plan_(std::move(plan)), capacity_(std::max<size_t>(capacity, 1)), ahead_(ahead) {
  std::sort(plan_.begin(), plan_.end());
  plan_.erase(std::unique(plan_.begin(), plan_.end()), plan_.end());
  ahead_ = std::min(ahead_, capacity_);
  if (ahead_ > 0 && !plan_.empty()) thread_ = std::thread([this] { run(); });
}

ReadAheadReader::~ReadAheadReader() {
  {
    std::lock_guard<std::mutex> lk(m_);
    stop_ = true;
  }
  cv_.notify_all();
  if (thread_.joinable()) thread_.join();
}

bool ReadAheadReader::needed_soon(size_t k) const {
  const size_t end = std::min(plan_.size(), cursor_ + ahead_);
  return std::binary_search(plan_.begin() + std::min(cursor_, plan_.size()), plan_.begin() + end, k);
}

bool ReadAheadReader::make_room() {
  if (cache_.size() < capacity_) return true;
  auto victim = cache_.end();
  for (auto it = cache_.begin(); it != cache_.end(); ++it)
    if (!needed_soon(it->first) && (victim == cache_.end() || it->second.used < victim->second.used)) victim = it;
  if (victim == cache_.end()) return false;
  cache_.erase(victim);
  return true;
}

void ReadAheadReader::keep(size_t k, TrajectoryFrame f) {
  if (!make_room()) return;
  Entry& e = cache_[k];
  e.frame = std::move(f);
  e.used = ++clock_;
}

void ReadAheadReader::run() {
  std::unique_lock<std::mutex> lk(m_);
  while (!stop_) {
    size_t want = SIZE_MAX;
    for (size_t i = cursor_; i < std::min(plan_.size(), cursor_ + ahead_); ++i) {
      const size_t k = plan_[i];
      if (!cache_.count(k) && !failed_.count(k) && !in_flight_.count(k)) {
        want = k;
        break;
      }
    }
    if (want == SIZE_MAX || !make_room()) {
      cv_.wait(lk);
      continue;
    }
    in_flight_.insert(want);
    lk.unlock();
    TrajectoryFrame f;
    std::exception_ptr error;
    {
      std::lock_guard<std::mutex> file(file_);
      try {
        inner_->read_frame(want, &f);
      } catch (...) {
        error = std::current_exception();
      }
    }
    lk.lock();
    in_flight_.erase(want);
    ++reads_;
    if (error)
      failed_[want] = error;
    else
      keep(want, std::move(f));
    cv_.notify_all();
  }
}

void ReadAheadReader::read_frame(size_t k, TrajectoryFrame* out) {
  std::unique_lock<std::mutex> lk(m_);
  const auto at = std::lower_bound(plan_.begin(), plan_.end(), k);
  if (at != plan_.end() && *at == k) {
    cursor_ = size_t(at - plan_.begin());
    cv_.notify_all();  // the read-ahead window moved
  }
  for (;;) {
    auto hit = cache_.find(k);
    if (hit != cache_.end()) {
      hit->second.used = ++clock_;
      *out = hit->second.frame;
      return;
    }
    auto bad = failed_.find(k);
    if (bad != failed_.end()) std::rethrow_exception(bad->second);
    if (!in_flight_.count(k)) break;
    cv_.wait(lk);  // the background thread is reading it
  }
  in_flight_.insert(k);
  lk.unlock();
  TrajectoryFrame f;
  try {
    std::lock_guard<std::mutex> file(file_);
    inner_->read_frame(k, &f);
  } catch (...) {
    lk.lock();
    in_flight_.erase(k);
    ++reads_;
    cv_.notify_all();
    throw;
  }
  lk.lock();
  in_flight_.erase(k);
  ++reads_;
  *out = f;
  keep(k, std::move(f));
  cv_.notify_all();
}

size_t ReadAheadReader::frames_read() const {
  std::lock_guard<std::mutex> lk(m_);
  return reads_;
}

size_t ReadAheadReader::frames_cached() const {
  std::lock_guard<std::mutex> lk(m_);
  return cache_.size();
}

size_t read_ahead_capacity(size_t atom_count, size_t wanted_frames, size_t max_bytes) {
  const size_t per_frame = std::max<size_t>(1, atom_count) * sizeof(Vec3d);
  return std::max<size_t>(2, std::min(wanted_frames, max_bytes / per_frame));
}

}  // namespace ocular
