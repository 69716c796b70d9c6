#pragma once
/// An exception that one rank throws alone leaves the others waiting in a collective or a
/// send that never completes, and the thrower then hangs too, in the first collective its
/// unwinding meets (closing a parallel HDF5 file): the run stops without a word. Only a
/// failure that every rank shares can unwind cleanly into a summary.

#include <mpi.h>

#include <exception>

namespace fsilab {

/// Waits up to `grace_seconds` for every rank of `comm` to reach this call too (each with its
/// own exception). Returns if they all do, so that the caller rethrows and the failure is
/// reported as usual; otherwise prints `what` with the rank, step and time to standard error
/// and aborts the job (MPI_Abort, exit code 1). One rank: returns at once.
void agree_on_failure_or_abort(const std::exception& e, long step, double time, MPI_Comm comm,
                               double grace_seconds = 30.0);

}  // namespace fsilab
