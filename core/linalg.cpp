#include "core/linalg.hpp"

#include <Teuchos_DefaultMpiComm.hpp>

namespace fsilab::la {

Teuchos::RCP<const Comm> make_comm(MPI_Comm comm) { return Teuchos::rcp(new Teuchos::MpiComm<int>(comm)); }

}  // namespace fsilab::la
