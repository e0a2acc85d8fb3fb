#include "cli/frame_distributor.h"

#include <cstdio>

#include <cstdint>
#include <cstdlib>
#include <cstring>

#include "cli/sibling_module.h"
#include "common/base/error.h"

namespace ocular::cli {

struct FrameDistributor::Api {
  int (*init)(int*, int*, char*, size_t);
  void (*begin)(long);
  long (*next)();
  void (*gather)(const char*, size_t, char**, size_t*);
  void (*free)(char*);
  int (*max)(int);
  void (*finalize)();
};

bool under_mpi() {
  for (const char* var : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_SIZE"}) {
    const char* v = std::getenv(var);
    if (v && std::atoi(v) > 1) return true;
  }
  return false;
}

int mpi_rank_from_environment() {
  for (const char* var : {"OMPI_COMM_WORLD_RANK", "PMI_RANK", "PMIX_RANK"}) {
    const char* v = std::getenv(var);
    if (v) return std::atoi(v);
  }
  return 0;
}

FrameDistributor::FrameDistributor() {
  if (!under_mpi()) return;
  const char* file = "ocular-mpi.so";
  void* m = load_sibling_module(file);
  auto sym = [&](const char* name) { return sibling_symbol(m, file, name); };
  auto* api = new Api;
  api->init = reinterpret_cast<int (*)(int*, int*, char*, size_t)>(sym("ocular_mpi_init"));
  api->begin = reinterpret_cast<void (*)(long)>(sym("ocular_mpi_begin"));
  api->next = reinterpret_cast<long (*)()>(sym("ocular_mpi_next"));
  api->gather = reinterpret_cast<void (*)(const char*, size_t, char**, size_t*)>(sym("ocular_mpi_gather"));
  api->free = reinterpret_cast<void (*)(char*)>(sym("ocular_mpi_free"));
  api->max = reinterpret_cast<int (*)(int)>(sym("ocular_mpi_max"));
  api->finalize = reinterpret_cast<void (*)()>(sym("ocular_mpi_finalize"));
  char error[256] = {0};
  if (api->init(&rank_, &size_, error, sizeof error) != 0) {
    delete api;
    throw DeviceError(std::string("MPI: ") + error);
  }
  api_ = api;
}

FrameDistributor::~FrameDistributor() {
  if (!api_) return;
  api_->finalize();
  delete api_;
}

void FrameDistributor::begin(size_t count) {
  count_ = count;
  next_ = 0;
  if (api_) api_->begin(long(count));
}

std::optional<size_t> FrameDistributor::next() {
  if (!api_) {
    if (next_ >= count_) return std::nullopt;
    return next_++;
  }
  const long v = api_->next();
  if (v < 0) return std::nullopt;
  return size_t(v);
}

std::vector<std::string> FrameDistributor::gather(const std::string& mine) {
  if (!api_) return {mine};
  char* buf = nullptr;
  size_t total = 0;
  api_->gather(mine.data(), mine.size(), &buf, &total);
  std::vector<std::string> out;
  for (size_t at = 0; buf && at + 8 <= total;) {
    uint64_t n = 0;
    std::memcpy(&n, buf + at, 8);
    at += 8;
    out.emplace_back(buf + at, size_t(n));
    at += size_t(n);
  }
  if (buf) api_->free(buf);
  return out;
}

bool FrameDistributor::any(bool mine) { return api_ ? api_->max(mine ? 1 : 0) != 0 : mine; }

void FrameDistributor::report_failure(size_t frame, const char* what) const {
  std::fprintf(stderr, "ocular: error: MPI rank %d: frame %zu: %s\n", rank_, frame, what);
}

}  // namespace ocular::cli
