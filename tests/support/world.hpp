#pragma once
// The MPI tests' questions about the world they run in, and the reductions their assertions
// need, so that a test reads "world_size() == 1" rather than five lines of MPI.
#include <mpi.h>

namespace fsilab::test {

inline int rank_of(MPI_Comm comm) {
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  return rank;
}

inline int world_rank() { return rank_of(MPI_COMM_WORLD); }

inline int world_size() {
  int size = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  return size;
}

inline double max_over(double local, MPI_Comm comm = MPI_COMM_WORLD) {
  double global = 0.0;
  MPI_Allreduce(&local, &global, 1, MPI_DOUBLE, MPI_MAX, comm);
  return global;
}

inline double sum_over(double local, MPI_Comm comm = MPI_COMM_WORLD) {
  double global = 0.0;
  MPI_Allreduce(&local, &global, 1, MPI_DOUBLE, MPI_SUM, comm);
  return global;
}

}  // namespace fsilab::test
