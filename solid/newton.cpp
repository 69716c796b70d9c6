#include "solid/newton.hpp"

#include <Teuchos_CommHelpers.hpp>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace fsilab::solid {

NewtonReport newton_solve(const NonlinearProblem& problem, la::Vector& u, const DirichletBC& dirichlet,
                          LinearSolver& solver, const NewtonSettings& settings) {
  NewtonReport report;
  DirichletBC increment;
  increment.dofs = dirichlet.dofs;
  increment.values.resize(dirichlet.dofs.size());
  la::Vector du(u.getMap());
  double reference = 0.0;
  double previous = -1.0;
  for (;;) {
    auto rhs = problem.residual(u);
    rhs->scale(-1.0);
    // The scale of the problem: the largest full residual, reactions at the Dirichlet dofs
    // included (they are of the size of the internal forces even where the free residual
    // starts at zero, as when only boundary data drive the problem).
    reference = std::max(reference, rhs->norm2());
    bool boundary_reached = true;
    {
      auto r = rhs->getDataNonConst(0);
      auto uv = u.getData(0);
      for (std::size_t i = 0; i < dirichlet.dofs.size(); ++i) {
        r[dirichlet.dofs[i]] = 0.0;
        increment.values[i] = dirichlet.values[i] - uv[dirichlet.dofs[i]];
        boundary_reached = boundary_reached && increment.values[i] == 0.0;
      }
    }
    int reached = boundary_reached ? 1 : 0, all_reached = 0;
    Teuchos::reduceAll(*u.getMap()->getComm(), Teuchos::REDUCE_MIN, reached, Teuchos::outArg(all_reached));
    const double norm = rhs->norm2();
    report.residuals.push_back(norm);
    if (!std::isfinite(norm)) {
      report.message = "the residual is not finite (an inverted element?)";
      return report;
    }
    // Round-off bounds the residual from below by ~eps times the stress scale (F^T F - I
    // cancels digits near F = I), which can exceed rtol times the residual when the motion is
    // small. So a residual already under sqrt(rtol) of the reference that no longer falls
    // (by 2x per iteration, where Newton would square it) has reached that floor: converged.
    const bool stagnated = previous >= 0.0 && norm > 0.5 * previous &&
                           norm <= std::sqrt(settings.relative_tolerance) * reference;
    previous = norm;
    if (all_reached && (norm <= settings.relative_tolerance * reference || norm <= settings.absolute_tolerance ||
                        stagnated)) {
      report.converged = true;
      return report;
    }
    if (report.iterations >= settings.max_iterations) {
      report.message = fmt::format("no convergence in {} iterations", settings.max_iterations);
      return report;
    }
    auto J = problem.jacobian(u);
    Assembler::apply_dirichlet(*J, *rhs, increment);
    solver.set_operator(J);
    du.putScalar(0.0);
    const SolveStats stats = solver.solve(*rhs, du);
    ++report.iterations;
    report.linear_iterations += stats.iterations;
    if (!stats.converged) {
      report.message = fmt::format("linear solve failed (relative residual {:.2e}{})", stats.relative_residual,
                                   stats.message.empty() ? "" : ", " + stats.message);
      return report;
    }
    u.update(1.0, du, 1.0);
    // The boundary values exactly, not up to the solver's round-off, so that "reached" holds.
    auto uv = u.getDataNonConst(0);
    for (std::size_t i = 0; i < dirichlet.dofs.size(); ++i) uv[dirichlet.dofs[i]] = dirichlet.values[i];
  }
}

std::string residual_history(const NewtonReport& report) {
  std::string out;
  for (double r : report.residuals) out += (out.empty() ? "" : " -> ") + fmt::format("{:.2e}", r);
  return out;
}

}  // namespace fsilab::solid
