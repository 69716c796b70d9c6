#pragma once
/// The split iteration of Unicorn's unified solver (DESIGN §7): inside each nonlinear
/// iteration the pressure is solved first with the velocity held, then the momentum (with the
/// solid stress, whose tangent it carries) with the new pressure — one block Gauss–Seidel
/// sweep on the step's Newton system
///   [J_uu J_up] [du]   [-r_u]        J_pp dp = -r_p,
///   [J_pu J_pp] [dp] = [-r_p]   as   J_uu du = -r_u - J_up dp.
/// The pressure block is the PSPG term (delta1 grad p, grad q): with delta1 ~ k/rho it is the
/// pressure Poisson equation of a projection step, which is why the split converges at all.
/// It trades one coupled saddle-point solve for two smaller, better-conditioned ones (an
/// elliptic pressure, a momentum block), at the price of more nonlinear iterations; the
/// unified solver offers both so that the difference can be measured. Next to a compliant
/// solid the bare sweep diverges (an added-mass mode; split_relaxation.hpp has the measured
/// spectrum), so the continuum hands each sweep to a coupling scheme as a fixed-point map.
/// Measured (RESULTS.md): on a channel flow the split with IQN-ILS reaches the coupled
/// solution in 2.5 times the iterations (bare: 5 times); on FSI1 in 3.5 (level 0) to 7 (level
/// 1) times the coupled Newton iterations, at 3.8 and 7.3 times its cost.

#include "core/function_space.hpp"
#include "core/linear_solver.hpp"

#include <Teuchos_ParameterList.hpp>

#include <vector>

namespace fsilab::unified {

class SplitIteration {
 public:
  /// `mixed`: the continuum's (u, p) space, dof = node * (d+1) + component.
  /// `pressure_first`: Unicorn's order; otherwise momentum, then the pressure.
  SplitIteration(const FunctionSpace& mixed, const Teuchos::ParameterList& solver, bool pressure_first = true);

  /// dw from one sweep, given the assembled (not yet eliminated) Jacobian J, rhs = -r and the
  /// owned Dirichlet dofs of the mixed space, where dw = 0. `anchored`: owned pressure dofs
  /// (the do-nothing outflow) whose diagonal is doubled in the pressure block — the block
  /// alone is a Neumann problem, singular; a changed block changes the sweep's contraction,
  /// never its fixed point r = 0, so the split converges to the coupled solve's solution.
  /// Returns the two solves' stats summed (converged only if both did).
  SolveStats solve(const la::CrsMatrix& J, const la::Vector& rhs, const std::vector<int>& dirichlet,
                   const std::vector<int>& anchored, la::Vector& dw);

 private:
  Teuchos::RCP<la::CrsMatrix> block(const la::CrsMatrix& J, bool pressure, const std::vector<char>& anchored) const;
  int sub_dof(int mixed_local, bool pressure) const;

  const FunctionSpace* mixed_;
  int d_, nc_;
  bool pressure_first_;
  Teuchos::RCP<const la::Map> velocity_map_, pressure_map_;
  LinearSolver momentum_solver_, pressure_solver_;
};

}  // namespace fsilab::unified
