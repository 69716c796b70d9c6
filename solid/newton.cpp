#include "solid/newton.hpp"

#include "core/nonlinear_solver.hpp"

#include <fmt/format.h>

namespace fsilab::solid {

namespace {

std::string failure(const nonlinear::Report& r, const NewtonSettings& settings) {
  switch (r.outcome) {
    case nonlinear::Outcome::converged:
      return "";
    case nonlinear::Outcome::not_finite:
      return "the residual is not finite (an inverted element?)";
    case nonlinear::Outcome::iteration_limit:
      return fmt::format("no convergence in {} iterations", settings.max_iterations);
    case nonlinear::Outcome::linear_solve_failed:
      return fmt::format("linear solve failed (relative residual {:.2e}{})", r.last_solve.relative_residual,
                         r.last_solve.message.empty() ? "" : ", " + r.last_solve.message);
  }
  return "";
}

}  // namespace

NewtonReport newton_solve(const NonlinearProblem& problem, la::Vector& u, const DirichletBC& dirichlet,
                          LinearSolver& solver, const NewtonSettings& settings) {
  nonlinear::Problem core;
  core.assemble = [&](const la::Vector& x, nonlinear::Parts parts) {
    nonlinear::Linearization lin;
    if (parts != nonlinear::Parts::jacobian) lin.residual = problem.residual(x);
    if (parts != nonlinear::Parts::residual) lin.jacobian = problem.jacobian(x);
    return lin;
  };
  nonlinear::ResidualTest test(settings.relative_tolerance, settings.absolute_tolerance);
  nonlinear::NonlinearSolver newton(solver, test,
                                    {settings.max_iterations, nonlinear::DirichletPolicy::reached_by_first_increment});
  const nonlinear::Report r = newton.solve(core, dirichlet, u);

  NewtonReport report;
  report.iterations = r.iterations;
  report.linear_iterations = r.linear_iterations;
  report.residuals = r.residuals;
  report.converged = r.converged();
  report.message = failure(r, settings);
  return report;
}

std::string residual_history(const NewtonReport& report) {
  std::string out;
  for (double r : report.residuals) out += (out.empty() ? "" : " -> ") + fmt::format("{:.2e}", r);
  return out;
}

}  // namespace fsilab::solid
