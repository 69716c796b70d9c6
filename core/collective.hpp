#pragma once
/// Errors that arise on some ranks only. MPI collectives need every rank, so a rank that
/// throws alone leaves the others waiting in the next collective; checks whose outcome can
/// differ between ranks go through throw_on_every_rank() instead of throwing directly.

#include <mpi.h>

#include <string>

namespace Teuchos {
template <typename Ordinal>
class Comm;
}

namespace fsilab {

/// Collective: throws std::runtime_error on every rank when `error` is set on any, with the
/// message of the lowest failing rank (suffixed "(on rank N)" on the others); returns on
/// every rank when no rank has an error.
void throw_on_every_rank(MPI_Comm comm, const std::string& error);

/// The same over a Tpetra object's communicator (an MPI one, or a serial one, where it
/// throws when `error` is set).
void throw_on_every_rank(const Teuchos::Comm<int>& comm, const std::string& error);

}  // namespace fsilab
