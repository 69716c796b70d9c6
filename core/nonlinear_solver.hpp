#pragma once
/// One Newton / chord iteration for R(x) = 0, shared by the solid, the fluid and the unified
/// continuum; the physics lives behind the callbacks of a Problem.
///
/// Our own loop rather than KINSOL's or NOX's: the solvers' recorded runs must stay bitwise
/// the same, and both packages bring their own (scaled) norms, step acceptance and vector
/// adapters, which change the floating-point operations. They also lack what the three loops
/// need as it is: reuse of one factorization across iterations and time steps judged by the
/// contraction of the increments (core/factorization_reuse.hpp), a residual-only assembly when
/// nothing is factored, a Picard-form step that solves for the new iterate, Dirichlet targets
/// reached through the first increment, and a hook before each assembly (the unified mesh move).
///
/// Each iteration: the hook, the assembly at x (the Jacobian only when it will be factored),
/// the convergence test (core/nonlinear_convergence.hpp), the linear step on the Dirichlet-
/// eliminated system, the update x_new = x + dx, the problem's increment measures, and the
/// reuse policy's verdict for the next iteration. It never throws for non-convergence: the
/// report says why it stopped, and the caller decides what a failure means.

#include "core/assembler.hpp"
#include "core/factorization_reuse.hpp"
#include "core/linalg.hpp"
#include "core/linear_solver.hpp"
#include "core/nonlinear_convergence.hpp"

#include <Teuchos_RCP.hpp>

#include <functional>
#include <vector>

namespace fsilab::nonlinear {

/// What one assembly is asked for.
enum class Parts { residual, jacobian, both };

/// What an assembly at x gives.
struct Linearization {
  Teuchos::RCP<const la::Vector> residual;  ///< r(x) on the owned map, unless only the Jacobian was asked for
  Teuchos::RCP<la::CrsMatrix> jacobian;     ///< fill-complete, when asked for; eliminated in place by the solver
  /// Optional, with the Jacobian: b(x) of a linearization written A(x) x_new = b(x). The
  /// factored step then solves for x_new itself, not for an increment.
  Teuchos::RCP<la::Vector> iterate_rhs;
};

struct Problem {
  /// Before each assembly at x (optional).
  std::function<void(const la::Vector& x)> prepare;
  std::function<Linearization(const la::Vector& x, Parts parts)> assemble;
  /// Measures of the update x -> x_new, with the solved increment dx (nullptr where the
  /// factored system gave x_new itself). Needed by IncrementTest and by a reuse policy.
  std::function<std::vector<double>(const la::Vector& x, const la::Vector& x_new, const la::Vector* dx)> increments;
  /// Replaces the linear step (optional): dx (zero on entry) from the Jacobian as assembled
  /// and rhs = -r. The Jacobian is then assembled at every iteration, no reuse policy applies.
  std::function<SolveStats(const la::CrsMatrix& jacobian, const la::Vector& rhs, la::Vector& dx)> linear_step;
  /// Replaces x_new = x + dx (optional): a relaxed update. x_new holds x on entry.
  std::function<void(const la::Vector& dx, la::Vector& x_new)> update;
};

/// How the Dirichlet dofs reach their targets.
enum class DirichletPolicy {
  /// The iterate starts at the targets and keeps them: the increments vanish there.
  held,
  /// The first increment carries the iterate to the targets (target - x there), so that the
  /// first linearised step carries a prescribed boundary motion into the interior instead of
  /// crushing the boundary cells; after it the targets are set exactly.
  reached_by_first_increment,
};

struct Settings {
  int max_iterations = 25;  ///< linear steps
  DirichletPolicy dirichlet = DirichletPolicy::held;
};

enum class Outcome { converged, not_finite, iteration_limit, linear_solve_failed };

struct Report {
  Outcome outcome = Outcome::iteration_limit;
  int iterations = 0;              ///< linear steps
  int factorizations = 0;          ///< of the Jacobian by the LinearSolver
  long linear_iterations = 0;      ///< Krylov iterations summed (0 for a direct solver)
  std::vector<double> residuals;   ///< ||r|| on the free dofs at each iterate assembled
  std::vector<double> increments;  ///< the problem's measures of the last update
  SolveStats last_solve;           ///< of the last linear step
  double prepare_seconds = 0.0, assembly_seconds = 0.0, solve_seconds = 0.0;
  double setup_seconds = 0.0;  ///< the part of solve_seconds spent factoring or building preconditioners

  bool converged() const { return outcome == Outcome::converged; }
  double residual() const { return residuals.empty() ? 0.0 : residuals.back(); }
};

class NonlinearSolver {
 public:
  /// `reuse` (optional, held Dirichlet dofs only): when the factorization in `linear` is
  /// kept; its step must have begun (FactorizationReuse::begin_step). Without one, Newton.
  NonlinearSolver(LinearSolver& linear, ConvergenceTest& test, Settings settings, FactorizationReuse* reuse = nullptr);

  /// Iterates x (owned map) in place from its value, which ends as the accepted (or last) iterate.
  Report solve(const Problem& problem, const DirichletBC& dirichlet, la::Vector& x);

 private:
  struct Iteration;
  bool judge(const Problem& problem, Iteration& state, const la::Vector& x, Linearization& lin, Report& report);
  SolveStats linear_step(const Problem& problem, Iteration& state, Linearization& lin, const la::Vector& x,
                         la::Vector& out, bool& solved_increment, Report& report);

  LinearSolver* linear_;
  ConvergenceTest* test_;
  Settings settings_;
  FactorizationReuse* reuse_;
};

}  // namespace fsilab::nonlinear
