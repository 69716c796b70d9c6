#include "core/dirichlet_elimination.hpp"

#include "core/assembler.hpp"

#include <utility>

namespace fsilab {

DirichletElimination::DirichletElimination(Teuchos::RCP<const la::CrsMatrix> A, std::vector<int> dofs)
    : matrix_(std::move(A)), dofs_(std::move(dofs)) {
  eliminated_ = Teuchos::rcp(new la::CrsMatrix(*matrix_, Teuchos::Copy));
  DirichletBC bc;
  bc.dofs = dofs_;
  bc.values.assign(dofs_.size(), 0.0);
  la::Vector scratch(matrix_->getDomainMap());
  Assembler::apply_dirichlet(*eliminated_, scratch, bc);
  la::Vector diagonal(matrix_->getRowMap());
  eliminated_->getLocalDiagCopy(diagonal);
  auto dv = diagonal.getData(0);
  for (int dof : dofs_) diagonal_.push_back(dv[dof]);
}

void DirichletElimination::rhs(const la::Vector& g, la::Vector& b) const {
  matrix_->apply(g, b, Teuchos::NO_TRANS, -1.0, 0.0);
  auto bv = b.getDataNonConst(0);
  auto gv = g.getData(0);
  for (std::size_t k = 0; k < dofs_.size(); ++k) bv[dofs_[k]] = diagonal_[k] * gv[dofs_[k]];
}

}  // namespace fsilab
