#include "core/lone_failure.hpp"

#include <fmt/format.h>

#include <chrono>
#include <cstdio>
#include <thread>

namespace fsilab {

void agree_on_failure_or_abort(const std::exception& e, long step, double time, MPI_Comm comm, double grace_seconds) {
  int size = 1, rank = 0;
  MPI_Comm_size(comm, &size);
  if (size == 1) return;
  MPI_Comm_rank(comm, &rank);
  // A barrier that only failing ranks enter: it completes when the failure is everyone's.
  MPI_Request request;
  MPI_Ibarrier(comm, &request);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(grace_seconds);
  for (int done = 0;;) {
    MPI_Test(&request, &done, MPI_STATUS_IGNORE);
    if (done) return;
    if (std::chrono::steady_clock::now() > deadline) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  fmt::print(stderr,
             "fsilab: rank {} of {} failed alone in step {} (t = {}): {} — the other ranks cannot be told, so the "
             "job is aborted (history.csv holds the steps before)\n",
             rank, size, step, time, e.what());
  std::fflush(stderr);
  MPI_Abort(comm, 1);
}

}  // namespace fsilab
