#include "core/collective.hpp"

#include <climits>
#include <stdexcept>

#include <Teuchos_DefaultMpiComm.hpp>

namespace fsilab {

void throw_on_every_rank(MPI_Comm comm, const std::string& error) {
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  int mine = error.empty() ? INT_MAX : rank, first = INT_MAX;
  MPI_Allreduce(&mine, &first, 1, MPI_INT, MPI_MIN, comm);
  if (first == INT_MAX) return;
  std::string message = error;
  int length = static_cast<int>(message.size());
  MPI_Bcast(&length, 1, MPI_INT, first, comm);
  message.resize(static_cast<std::size_t>(length));
  MPI_Bcast(message.data(), length, MPI_CHAR, first, comm);
  throw std::runtime_error(rank == first ? message : message + " (on rank " + std::to_string(first) + ")");
}

void throw_on_every_rank(const Teuchos::Comm<int>& comm, const std::string& error) {
  if (const auto* mpi = dynamic_cast<const Teuchos::MpiComm<int>*>(&comm)) {
    throw_on_every_rank(*mpi->getRawMpiComm(), error);
  } else if (!error.empty()) {
    throw std::runtime_error(error);
  }
}

}  // namespace fsilab
