#pragma once
/// Partitioning a GlobalMesh over the ranks of a communicator (METIS k-way on the cell dual
/// graph — the partitioner gmsh itself uses) and building each rank's local Mesh.

#include "core/mesh.hpp"

namespace fsilab {

/// Collective. `global` need only be filled on rank 0 (other ranks pass an empty one); it is
/// broadcast, partitioned, and every rank keeps its owned cells with their vertices, edges and
/// marked facets. With one rank the mesh keeps gmsh's numbering.
Mesh distribute(const GlobalMesh& global, MPI_Comm comm);

/// Cell -> rank assignment used by distribute (exposed for tests).
std::vector<int> partition_cells(const GlobalMesh& global, int num_parts);

}  // namespace fsilab
