#include "core/nonlinear_solver.hpp"

#include "core/stopwatch.hpp"

#include <Teuchos_CommHelpers.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace fsilab::nonlinear {

namespace {

using Clock = SteadyClock;

MPI_Comm raw_comm(const la::Vector& x) { return la::raw_comm(*x.getMap()->getComm()); }

/// -r, with the Dirichlet rows set to the increments the step must make there (where the
/// matrix's rows are the eliminated ones).
la::Vector step_rhs(const la::Vector& r, const DirichletBC& increment) {
  la::Vector rhs(r.getMap());
  rhs.update(-1.0, r, 0.0);
  auto v = rhs.getDataNonConst(0);
  for (std::size_t i = 0; i < increment.dofs.size(); ++i) v[increment.dofs[i]] = increment.values[i];
  return rhs;
}

}  // namespace

/// The state of one solve between its stages.
struct NonlinearSolver::Iteration {
  int index = 0;                         ///< linear steps so far
  const DirichletBC* targets = nullptr;  ///< the Dirichlet values x must hold
  DirichletBC increment;                 ///< what the coming step must add at the Dirichlet dofs
  std::vector<char> is_dirichlet;
  bool factor = false;  ///< this iteration's Jacobian is assembled and factored
};

NonlinearSolver::NonlinearSolver(LinearSolver& linear, ConvergenceTest& test, Settings settings,
                                 FactorizationReuse* reuse)
    : linear_(&linear), test_(&test), settings_(settings), reuse_(reuse) {
  // A kept factorization's Dirichlet rows give a zero increment, never target - x.
  if (reuse_ && settings_.dirichlet != DirichletPolicy::held)
    throw std::invalid_argument("NonlinearSolver: factorization reuse needs held Dirichlet dofs");
}

Report NonlinearSolver::solve(const Problem& problem, const DirichletBC& dirichlet, la::Vector& x) {
  Report report;
  Iteration state;
  state.targets = &dirichlet;
  state.increment.dofs = dirichlet.dofs;
  state.increment.values.assign(dirichlet.dofs.size(), 0.0);
  state.is_dirichlet.assign(x.getLocalLength(), 0);
  for (int dof : dirichlet.dofs) state.is_dirichlet[dof] = 1;
  if (settings_.dirichlet == DirichletPolicy::held) {
    auto xv = x.getDataNonConst(0);
    for (std::size_t i = 0; i < dirichlet.dofs.size(); ++i) xv[dirichlet.dofs[i]] = dirichlet.values[i];
  }
  test_->begin();

  la::Vector x_new(x.getMap());
  for (;; ++state.index) {
    Linearization lin;
    if (judge(problem, state, x, lin, report)) return report;
    bool solved_increment = false;
    la::Vector dx(x.getMap());
    const auto t0 = Clock::now();
    const SolveStats stats = linear_step(problem, state, lin, x, dx, solved_increment, report);
    report.solve_seconds += seconds_since(t0);
    report.setup_seconds += stats.setup_seconds;
    report.linear_iterations += stats.iterations;
    ++report.iterations;
    report.last_solve = stats;
    if (!stats.converged) {
      report.outcome = Outcome::linear_solve_failed;
      return report;
    }
    if (solved_increment) {
      x_new.update(1.0, x, 0.0);
      if (problem.update) problem.update(dx, x_new);
      else x_new.update(1.0, x, 1.0, dx, 0.0);
    } else {
      x_new.update(1.0, dx, 0.0);  // the step solved for the new iterate itself
    }
    if (settings_.dirichlet == DirichletPolicy::reached_by_first_increment) {
      // The targets exactly, not up to the solver's round-off, so that "reached" holds.
      auto xv = x_new.getDataNonConst(0);
      for (std::size_t i = 0; i < dirichlet.dofs.size(); ++i) xv[dirichlet.dofs[i]] = dirichlet.values[i];
    }
    if (problem.increments) report.increments = problem.increments(x, x_new, solved_increment ? &dx : nullptr);
    if (reuse_ && !report.increments.empty()) {
      double largest = report.increments.front();
      for (double m : report.increments) largest = std::max(largest, m);
      reuse_->observe(state.index, largest);
    }
    x.update(1.0, x_new, 0.0);
  }
}

/// Assembles at x and decides whether the solve ends here (true, outcome set); otherwise
/// leaves the Jacobian in `lin` when this iteration factors.
bool NonlinearSolver::judge(const Problem& problem, Iteration& state, const la::Vector& x, Linearization& lin,
                            Report& report) {
  const bool by_residual = test_->needs_residual();
  IterateState seen;
  seen.iteration = state.index;
  seen.increments = &report.increments;
  const bool accepted = !by_residual && test_->accepts(seen);
  state.factor = !accepted && (problem.linear_step || !reuse_ || reuse_->refactor());

  auto t0 = Clock::now();
  if (problem.prepare) problem.prepare(x);
  report.prepare_seconds += seconds_since(t0);
  t0 = Clock::now();
  lin = problem.assemble(x, by_residual || !state.factor ? Parts::residual : Parts::both);
  if (settings_.dirichlet == DirichletPolicy::reached_by_first_increment) {
    auto xv = x.getData(0);
    int reached = 1, all_reached = 0;
    for (std::size_t i = 0; i < state.targets->dofs.size(); ++i) {
      state.increment.values[i] = state.targets->values[i] - xv[state.targets->dofs[i]];
      if (state.increment.values[i] != 0.0) reached = 0;
    }
    Teuchos::reduceAll(*x.getMap()->getComm(), Teuchos::REDUCE_MIN, reached, Teuchos::outArg(all_reached));
    seen.boundary_reached = all_reached != 0;
  }
  seen.free_residual = free_norm(*lin.residual, state.is_dirichlet, raw_comm(x));
  if (by_residual) seen.full_residual = lin.residual->norm2();
  report.residuals.push_back(seen.free_residual);
  report.assembly_seconds += seconds_since(t0);

  if (accepted) {
    report.outcome = Outcome::converged;
    return true;
  }
  if (!std::isfinite(seen.free_residual)) {
    report.outcome = Outcome::not_finite;
    return true;
  }
  if (by_residual && test_->accepts(seen)) {
    report.outcome = Outcome::converged;
    return true;
  }
  if (state.index >= settings_.max_iterations) {
    report.outcome = Outcome::iteration_limit;
    return true;
  }
  if (state.factor && !lin.jacobian) {
    t0 = Clock::now();
    lin.jacobian = problem.assemble(x, Parts::jacobian).jacobian;
    report.assembly_seconds += seconds_since(t0);
  }
  return false;
}

/// The linear step into `out`: the increment dx (solved_increment), or, for a Picard-form
/// linearization that factors, the new iterate itself.
SolveStats NonlinearSolver::linear_step(const Problem& problem, Iteration& state, Linearization& lin,
                                        const la::Vector& x, la::Vector& out, bool& solved_increment, Report& report) {
  solved_increment = true;
  if (problem.linear_step) {
    la::Vector rhs(lin.residual->getMap());
    rhs.update(-1.0, *lin.residual, 0.0);
    return problem.linear_step(*lin.jacobian, rhs, out);
  }
  if (!state.factor) {  // chord: the kept factorization on the new residual
    const la::Vector rhs = step_rhs(*lin.residual, state.increment);
    return linear_->solve(rhs, out);
  }
  auto factored = [&](la::Vector& b, const DirichletBC& bc) {
    Assembler::apply_dirichlet(*lin.jacobian, b, bc);
    linear_->set_operator(lin.jacobian);
    if (reuse_) reuse_->factored();
    ++report.factorizations;
  };
  if (lin.iterate_rhs) {
    factored(*lin.iterate_rhs, *state.targets);
    solved_increment = false;
    out.update(1.0, x, 0.0);  // the current iterate as the initial guess
    return linear_->solve(*lin.iterate_rhs, out);
  }
  la::Vector rhs = step_rhs(*lin.residual, state.increment);
  factored(rhs, state.increment);
  return linear_->solve(rhs, out);
}

}  // namespace fsilab::nonlinear
