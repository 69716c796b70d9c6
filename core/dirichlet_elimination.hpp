#pragma once
/// Repeated solves with one matrix whose Dirichlet dofs stay the same while their values change
/// (mesh motion: the same boundary every step, a new displacement on it). apply_dirichlet
/// (core/assembler.hpp) would produce the same eliminated matrix every time, so it is
/// eliminated once and can be handed to a solver once (one factorization, or one AMG
/// hierarchy, per run instead of per move); each right-hand side is then what apply_dirichlet
/// would have built: the lifting b = -A g on the free rows, and diag g on the prescribed rows
/// (their own scale, so that they are as well conditioned as their neighbours).

#include "core/linalg.hpp"

#include <Teuchos_RCP.hpp>

#include <vector>

namespace fsilab {

class DirichletElimination {
 public:
  /// `A`: fill-complete, not yet eliminated (kept for the lifting). `dofs`: the prescribed
  /// owned dofs (local indices of A's domain map), each once.
  DirichletElimination(Teuchos::RCP<const la::CrsMatrix> A, std::vector<int> dofs);

  /// A with the rows and columns of the prescribed dofs eliminated.
  Teuchos::RCP<const la::CrsMatrix> eliminated() const { return eliminated_; }

  /// b for the Dirichlet values g: g holds them at the prescribed dofs and zero elsewhere.
  void rhs(const la::Vector& g, la::Vector& b) const;

 private:
  Teuchos::RCP<const la::CrsMatrix> matrix_;
  Teuchos::RCP<la::CrsMatrix> eliminated_;
  std::vector<int> dofs_;
  std::vector<double> diagonal_;  ///< of the eliminated rows
};

}  // namespace fsilab
