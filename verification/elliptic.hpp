#pragma once
/// Steady elliptic problems with manufactured solutions: the first cases through the whole
/// pipeline (mesh -> partition -> assembly -> solve -> errors/probes -> output).
///
///   Poisson:            -Laplace u = f in Omega, u = g on the boundary
///   linear elasticity:  -div sigma(u) = f,  sigma = 2 mu eps(u) + lambda tr(eps(u)) I,
///                       u = g on the boundary
/// with u the TrigProduct of manufactured.hpp, discretized by continuous P1 or P2 Lagrange
/// elements. The errors in L2 and in the H1 seminorm are computed by quadrature of degree
/// 2p + 2 against the exact solution, so that their rates over uniform refinement verify the
/// discretization: L2 O(h^{p+1}), H1 O(h^p).

#include "core/function_space.hpp"
#include "core/linear_solver.hpp"

#include <Teuchos_ParameterList.hpp>

#include <memory>
#include <string>

namespace fsilab::verification {

enum class EllipticProblem { poisson, linear_elasticity };

struct EllipticSettings {
  EllipticProblem problem = EllipticProblem::poisson;
  int degree = 1;
  double youngs_modulus = 1.0;  ///< E (linear elasticity)
  double poisson_ratio = 0.3;   ///< nu in [0, 0.5)
  Teuchos::ParameterList solver;
};

struct EllipticResult {
  std::unique_ptr<FunctionSpace> space;
  Teuchos::RCP<la::Vector> solution;      ///< on space->owned_map()
  double l2_error = 0.0, h1_error = 0.0;  ///< ||u - u_h||, |u - u_h|_1
  double l2_norm = 0.0, h1_norm = 0.0;    ///< of the exact solution, for relative errors
  SolveStats solve;
  std::string solver_description;  ///< LinearSolver::description() of the solver used
  double assembly_seconds = 0.0;
};

EllipticResult solve_manufactured(const Mesh& mesh, const EllipticSettings& settings);

/// Errors of a discrete field against the manufactured solution (collective).
void manufactured_errors(const FunctionSpace& space, const la::Vector& solution, double& l2_error, double& h1_error,
                         double& l2_norm, double& h1_norm);

}  // namespace fsilab::verification
