#pragma once
// The small distributed problems several MPI tests start from: gmsh's unit square (facet
// groups left, right, bottom, top) meshed on rank 0 and distributed over the world, and the
// direct solver parameter list.
#include "core/gmsh_io.hpp"
#include "core/partition.hpp"

#include <Teuchos_ParameterList.hpp>

namespace fsilab::test {

inline Mesh distributed_square(double h) {
  GlobalMesh global;
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  if (rank == 0) global = unit_box_mesh(2, h, 0);
  return distribute(global, MPI_COMM_WORLD);
}

inline Teuchos::ParameterList direct_solver() {
  Teuchos::ParameterList p;
  p.set("type", "direct");
  return p;
}

}  // namespace fsilab::test
