#include "unified/continuum_mesh_motion.hpp"

#include "fluid/mesh_motion.hpp"

#include <memory>
#include <utility>

namespace fsilab::unified {

ContinuumMeshMotion::ContinuumMeshMotion(Mesh& mesh, const std::vector<char>& solid_vertex,
                                         const std::vector<int>& fixed, const Teuchos::ParameterList& solver)
    : mesh_(&mesh),
      reference_(mesh.x),
      space_(mesh, 1, mesh.dim),
      assembler_(space_),
      matrix_(assembler_.new_matrix()),
      solver_(solver, {}, mesh.dim),
      displacement_(space_.owned_map()) {
  const int d = mesh.dim;
  fluid::assemble_mesh_stiffness(mesh, assembler_, *matrix_);
  Assembler::finish(*matrix_);

  // The solid wins over a fixed facet at a shared vertex (the flag's clamp touches the
  // cylinder, which is fixed: both prescribe zero there, so the order is only for clarity).
  std::vector<char> is_solid(space_.num_owned_dofs(), 0);
  for (int n = 0; n < space_.num_owned_nodes(); ++n)
    if (solid_vertex[space_.node_vertex(n)])
      for (int a = 0; a < d; ++a) solid_dofs_.push_back(n * d + a), is_solid[n * d + a] = 1;
  std::vector<int> prescribed = solid_dofs_;
  for (int dof : assembler_.boundary_dofs(fixed))
    if (!is_solid[dof]) prescribed.push_back(dof);
  elimination_ = std::make_unique<DirichletElimination>(matrix_, std::move(prescribed));
  solver_.set_operator(elimination_->eliminated());
}

void ContinuumMeshMotion::smooth_from(const std::vector<double>& base) {
  const int d = mesh_->dim;
  // g: the solid displacements, zero elsewhere (the fixed facets are at zero too). The guess
  // holds g at the solid dofs and the last move elsewhere (zero at the fixed facets as well).
  la::Vector g(space_.owned_map()), b(space_.owned_map());
  {
    auto gv = g.getDataNonConst(0);
    auto xv = displacement_.getDataNonConst(0);
    for (int dof : solid_dofs_) {
      const std::size_t i = static_cast<std::size_t>(space_.node_vertex(dof / d)) * d + dof % d;
      gv[dof] = xv[dof] = mesh_->x[i] - base[i];
    }
  }
  elimination_->rhs(g, b);
  last_iterations_ = solver_.solve(b, displacement_).iterations;

  la::Vector ghosted(space_.overlap_map());
  space_.to_ghosted(displacement_, ghosted);
  auto dv = ghosted.getData(0);
  for (int n = 0; n < space_.num_nodes(); ++n) {
    const std::size_t v = static_cast<std::size_t>(space_.node_vertex(n));
    for (int a = 0; a < d; ++a) mesh_->x[v * d + a] = base[v * d + a] + dv[n * d + a];
  }
}

}  // namespace fsilab::unified
