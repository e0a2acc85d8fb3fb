#include "cli/mpi/mpi_frames.h"

#include <dlfcn.h>
#include <mpi.h>

#include <atomic>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <thread>
#include <vector>

namespace {

constexpr int kTagRequest = 7101, kTagReply = 7102;

MPI_Comm g_comm = MPI_COMM_NULL;  // a duplicate of MPI_COMM_WORLD: our messages only
int g_rank = 0, g_size = 1;
long g_count = 0;
std::atomic<long> g_next{0};  // rank 0: the next index to hand out
std::thread g_server;         // rank 0: answers the other ranks' requests
bool g_done = false;          // this rank has seen the end

void serve() {
  int finished = 0;  // ranks told "no more"
  while (finished < g_size - 1) {
    int dummy = 0;
    MPI_Status st;
    MPI_Recv(&dummy, 1, MPI_INT, MPI_ANY_SOURCE, kTagRequest, g_comm, &st);
    long v = g_next.fetch_add(1);
    if (v >= g_count) {
      v = -1;
      ++finished;
    }
    MPI_Send(&v, 1, MPI_LONG, st.MPI_SOURCE, kTagReply, g_comm);
  }
}

void join_server() {
  if (g_server.joinable()) g_server.join();
}

}  // namespace

extern "C" {

int ocular_mpi_init(int* rank, int* size, char* error, size_t error_size) {
  // Open MPI's components are plugins that need libmpi's symbols global; this module was
  // loaded RTLD_LOCAL, so promote the library first.
  if (!::dlopen("libmpi.so.40", RTLD_NOW | RTLD_GLOBAL | RTLD_NOLOAD)) ::dlopen("libmpi.so", RTLD_NOW | RTLD_GLOBAL);
  int provided = 0;
  if (MPI_Init_thread(nullptr, nullptr, MPI_THREAD_MULTIPLE, &provided) != MPI_SUCCESS) {
    std::snprintf(error, error_size, "MPI_Init_thread failed");
    return 1;
  }
  if (provided < MPI_THREAD_MULTIPLE) {
    std::snprintf(error, error_size, "this MPI gives thread level %d, the frame server needs MPI_THREAD_MULTIPLE",
                  provided);
    MPI_Finalize();
    return 1;
  }
  MPI_Comm_dup(MPI_COMM_WORLD, &g_comm);
  MPI_Comm_rank(g_comm, &g_rank);
  MPI_Comm_size(g_comm, &g_size);
  *rank = g_rank;
  *size = g_size;
  return 0;
}

void ocular_mpi_begin(long count) {
  g_count = count;
  g_next = 0;
  g_done = false;
  if (g_rank == 0 && g_size > 1) g_server = std::thread(serve);
}

long ocular_mpi_next() {
  if (g_done) return -1;
  long v = -1;
  if (g_rank == 0) {
    v = g_next.fetch_add(1);
    if (v >= g_count) v = -1;
  } else {
    int dummy = 0;
    MPI_Send(&dummy, 1, MPI_INT, 0, kTagRequest, g_comm);
    MPI_Recv(&v, 1, MPI_LONG, 0, kTagReply, g_comm, MPI_STATUS_IGNORE);
  }
  if (v < 0) g_done = true;
  return v;
}

void ocular_mpi_gather(const char* data, size_t size, char** out, size_t* out_size) {
  if (g_rank == 0) join_server();  // every rank has been told "no more" before it gathers
  long long mine = (long long)size;
  std::vector<long long> sizes(g_rank == 0 ? size_t(g_size) : 0);
  MPI_Gather(&mine, 1, MPI_LONG_LONG, sizes.data(), 1, MPI_LONG_LONG, 0, g_comm);
  // Chunks of at most 1 GiB per message (int counts).
  std::vector<int> counts(sizes.size()), displs(sizes.size());
  size_t total = 0;
  for (size_t r = 0; r < sizes.size(); ++r) total += size_t(sizes[r]) + 8;
  char* buf = g_rank == 0 ? static_cast<char*>(std::malloc(total ? total : 1)) : nullptr;
  size_t at = 0;
  for (size_t r = 0; r < sizes.size(); ++r) {
    uint64_t n = uint64_t(sizes[r]);
    std::memcpy(buf + at, &n, 8);
    at += 8;
    displs[r] = int(at);
    counts[r] = int(n);
    at += n;
  }
  MPI_Gatherv(data, int(size), MPI_CHAR, buf, counts.data(), displs.data(), MPI_CHAR, 0, g_comm);
  if (g_rank == 0) {
    *out = buf;
    *out_size = total;
  }
}

void ocular_mpi_free(char* p) { std::free(p); }

int ocular_mpi_max(int value) {
  if (g_rank == 0) join_server();
  int out = value;
  MPI_Allreduce(&value, &out, 1, MPI_INT, MPI_MAX, g_comm);
  return out;
}

void ocular_mpi_finalize() {
  join_server();
  if (g_comm != MPI_COMM_NULL) MPI_Comm_free(&g_comm);
  MPI_Finalize();
}

}  // extern "C"
