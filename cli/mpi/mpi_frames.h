// The C interface of the MPI module `ocular-mpi.so` (cli/mpi/mpi_frames.cpp, Open MPI),
// which a subcommand loads only when it runs under mpirun (cli/frame_distributor.h), so
// that a one-process run never loads libmpi. Frames are handed out one at a time from
// rank 0 (a server thread answers each rank's request with the next index: dynamic
// scheduling, long and short frames balance); results go back to rank 0 as bytes.
#pragma once
#include <cstddef>

extern "C" {
// MPI_Init_thread (MPI_THREAD_MULTIPLE); the rank and the number of ranks. 0 on success,
// else nonzero with a message in `error` (at most error_size bytes).
int ocular_mpi_init(int* rank, int* size, char* error, size_t error_size);
// Starts handing out the indices 0 .. count-1 (collective: every rank calls it once).
void ocular_mpi_begin(long count);
// The next index for this rank, or -1 when all are handed out.
long ocular_mpi_next();
// Collective: every rank's bytes reach rank 0, concatenated in rank order, each preceded
// by its 8-byte length. On rank 0 *out (malloc'ed, free with ocular_mpi_free) and *out_size;
// elsewhere nothing.
void ocular_mpi_gather(const char* data, size_t size, char** out, size_t* out_size);
void ocular_mpi_free(char* p);
// Collective: the largest of every rank's value.
int ocular_mpi_max(int value);
void ocular_mpi_finalize();
}
