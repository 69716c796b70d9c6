// One elimination for many Dirichlet values (core/dirichlet_elimination.hpp), on 1 and 2 ranks:
// for every set of values, the kept eliminated matrix and the lifted right-hand side are what
// apply_dirichlet builds from scratch — entry for entry, so that a mesh motion that factors
// once moves the mesh exactly as one that eliminated and factored at every move.
#include "core/dirichlet_elimination.hpp"

#include "core/assembler.hpp"
#include "fluid/mesh_motion.hpp"
#include "support/distributed_square.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace fsilab;

TEST(DirichletElimination, EveryRightHandSideAndTheMatrixAreApplyDirichletsExactly) {
  Mesh mesh = test::distributed_square(0.1);
  FunctionSpace space(mesh, 1, mesh.dim);
  Assembler assembler(space);
  auto A = assembler.new_matrix();
  fluid::assemble_mesh_stiffness(mesh, assembler, *A);
  Assembler::finish(*A);
  const std::vector<int> dofs = assembler.boundary_dofs({mesh.names.facet_tag("left"), mesh.names.facet_tag("top")});
  int count = static_cast<int>(dofs.size()), global_count = 0;
  MPI_Allreduce(&count, &global_count, 1, MPI_INT, MPI_SUM, mesh.comm);
  ASSERT_GT(global_count, 10);
  const DirichletElimination elimination(A, dofs);

  for (double s : {0.0, 0.3, -1.7}) {
    // Values that differ from dof to dof: a smooth field of the dof's position.
    DirichletBC bc;
    la::Vector g(space.owned_map());
    auto gv = g.getDataNonConst(0);
    for (int dof : dofs) {
      const double* X = mesh.vertex(space.node_vertex(dof / mesh.dim));
      bc.dofs.push_back(dof);
      bc.values.push_back(s * (1.0 + X[0] * X[1] + dof % mesh.dim));
      gv[dof] = bc.values.back();
    }
    la::CrsMatrix fresh(*A, Teuchos::Copy);
    la::Vector b_fresh(space.owned_map()), b(space.owned_map());
    Assembler::apply_dirichlet(fresh, b_fresh, bc);
    elimination.rhs(g, b);

    double local = 0.0, global = 0.0;
    auto bf = b_fresh.getData(0);
    auto bk = b.getData(0);
    for (std::size_t i = 0; i < b.getLocalLength(); ++i) local = std::max(local, std::abs(bf[i] - bk[i]));
    const auto& kept = *elimination.eliminated();
    for (int r = 0; r < static_cast<int>(fresh.getNodeNumRows()); ++r) {
      la::CrsMatrix::local_inds_host_view_type c1, c2;
      la::CrsMatrix::values_host_view_type v1, v2;
      fresh.getLocalRowView(r, c1, v1);
      kept.getLocalRowView(r, c2, v2);
      ASSERT_EQ(c1.extent(0), c2.extent(0)) << "row " << r;
      for (std::size_t k = 0; k < c1.extent(0); ++k) {
        ASSERT_EQ(c1(k), c2(k)) << "row " << r;
        local = std::max(local, std::abs(v1(k) - v2(k)));
      }
    }
    MPI_Allreduce(&local, &global, 1, MPI_DOUBLE, MPI_MAX, mesh.comm);
    EXPECT_EQ(global, 0.0) << "values scaled by " << s;
  }
}
