#include "solid/static_solver.hpp"

#include "core/run_record.hpp"
#include "core/stopwatch.hpp"

#include <fmt/format.h>

#include <chrono>

namespace fsilab::solid {

std::vector<LoadStep> solve_static(const SolidOperator& op, la::Vector& u, const DirichletBC& bc, LinearSolver& solver,
                                   const StaticSettings& settings,
                                   const std::function<void(const LoadStep&)>& on_step) {
  if (settings.load_steps < 1) throw std::invalid_argument("solid: load_steps must be >= 1");
  const auto f_ext = op.external_force();
  std::vector<LoadStep> steps;
  for (int n = 1; n <= settings.load_steps; ++n) {
    const auto t0 = std::chrono::steady_clock::now();
    LoadStep step;
    step.load_factor = static_cast<double>(n) / settings.load_steps;
    DirichletBC target = bc;
    for (double& v : target.values) v *= step.load_factor;
    NonlinearProblem problem;
    problem.residual = [&](const la::Vector& x) {
      auto r = op.internal_force(x);
      r->update(-step.load_factor, *f_ext, 1.0);
      return r;
    };
    problem.jacobian = [&](const la::Vector& x) -> Teuchos::RCP<la::CrsMatrix> { return op.tangent(x); };
    step.newton = newton_solve(problem, u, target, solver, settings.newton);
    step.seconds = seconds_since(t0);
    steps.push_back(step);
    if (on_step) on_step(step);
    if (!step.newton.converged)
      throw Diverged(fmt::format("solid: Newton failed at load step {}/{} (load factor {:.3f}): {}; residuals {}", n,
                                 settings.load_steps, step.load_factor, step.newton.message,
                                 residual_history(step.newton)));
  }
  return steps;
}

}  // namespace fsilab::solid
