#pragma once
/// Newton's method for R(u) = 0 with the consistent Jacobian, the physics behind two
/// callbacks (the shape of MFEM's Operator::Mult / GetGradient), so that the static solver,
/// every time scheme and the coupling use the same loop: core's NonlinearSolver with the
/// solid's two policies.
///
/// Dirichlet dofs reach their target values through the first increment
/// (DirichletPolicy::reached_by_first_increment), so that the first linearised step carries a
/// prescribed boundary motion into the interior instead of crushing the boundary cells; after
/// it they stay fixed. Convergence is judged by the residual (nonlinear::ResidualTest): the
/// free residual against the largest full residual of the iteration, reactions at the
/// Dirichlet dofs included, with the round-off floor counted as converged.

#include "core/assembler.hpp"
#include "core/linalg.hpp"
#include "core/linear_solver.hpp"

#include <functional>
#include <string>
#include <vector>

namespace fsilab::solid {

struct NewtonSettings {
  double relative_tolerance = 1e-10;  ///< ||R_free|| <= rtol max_k ||R(u_k)|| ...
  double absolute_tolerance = 0.0;    ///< ... or ||R|| <= atol
  int max_iterations = 25;
};

struct NewtonReport {
  int iterations = 0;             ///< linear solves (Jacobian assemblies)
  long linear_iterations = 0;     ///< Krylov iterations summed (0 for a direct solver)
  std::vector<double> residuals;  ///< ||R|| before each iteration and at the end
  bool converged = false;
  std::string message;  ///< why it stopped without converging
};

struct NonlinearProblem {
  std::function<Teuchos::RCP<la::Vector>(const la::Vector& u)> residual;
  std::function<Teuchos::RCP<la::CrsMatrix>(const la::Vector& u)> jacobian;
};

/// Iterates u in place. Never throws for non-convergence (the report says so); a NaN
/// residual stops at once with converged == false.
NewtonReport newton_solve(const NonlinearProblem& problem, la::Vector& u, const DirichletBC& dirichlet,
                          LinearSolver& solver, const NewtonSettings& settings);

/// "1.2e+03 -> 4.5e-02 -> 3.1e-08", for messages.
std::string residual_history(const NewtonReport& report);

}  // namespace fsilab::solid
