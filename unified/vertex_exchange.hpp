#pragma once
/// The minimum of a per-vertex value over the ranks that hold the vertex (its owner and the
/// ranks where it is a ghost). Tpetra's combine modes have no minimum, so the exchange is its
/// own: ghosts send their values to the owner, which keeps the least and sends it back, two
/// MPI_Alltoallv over a pattern built once per mesh.

#include "core/mesh.hpp"

#include <vector>

namespace fsilab::unified {

class VertexMinExchange {
 public:
  /// Collective: learns which ranks hold each owned vertex as a ghost.
  explicit VertexMinExchange(const Mesh& mesh);

  /// Collective: every copy of every vertex gets the least value over its copies. Returns
  /// the local vertices whose value fell.
  std::vector<int> minimize(std::vector<double>& value) const;

 private:
  MPI_Comm comm_;
  std::vector<int> ghost_counts_, ghost_displacements_;  ///< per owner rank, into ghost_
  std::vector<int> ghost_;                               ///< local ghost vertices, by owner
  std::vector<int> owned_counts_, owned_displacements_;  ///< per ghosting rank, into owned_
  std::vector<int> owned_;                               ///< local owned vertices, by ghosting rank
};

}  // namespace fsilab::unified
