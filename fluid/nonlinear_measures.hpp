#pragma once
/// The measure by which the fluid and the unified solvers judge a nonlinear iteration (the
/// relative increments that their nonlinear::IncrementTest compares), written once so that
/// both stop by the same rule.

#include "core/linalg.hpp"
#include "core/nonlinear_solver.hpp"
#include "core/run_record.hpp"

#include <fmt/format.h>

#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace fsilab::fluid {

struct RelativeIncrements {
  double velocity = 0.0, pressure = 0.0;
};

/// Relative increments of velocity and pressure of a mixed (u, p) vector, dof = node * (dim+1)
/// + component, measured apart (their scales differ). The pressure's scale is at least the
/// dynamic pressure rho U_rms^2, so that a flow whose pressure is nearly zero (uniform flow)
/// does not measure round-off against round-off. Collective.
inline RelativeIncrements relative_increments(const la::Vector& increment, const la::Vector& iterate, int dim,
                                              double rho, double global_nodes, MPI_Comm comm) {
  const int nc = dim + 1;
  double local[4] = {0, 0, 0, 0}, global[4];
  auto a = increment.getData(0);
  auto n = iterate.getData(0);
  for (std::size_t i = 0; i < iterate.getLocalLength(); ++i) {
    const int s = static_cast<int>(i) % nc == dim ? 2 : 0;
    local[s] += a[i] * a[i];
    local[s + 1] += n[i] * n[i];
  }
  MPI_Allreduce(local, global, 4, MPI_DOUBLE, MPI_SUM, comm);
  const double dynamic = rho * global[1] / (dim * global_nodes);  // rho U_rms^2
  return {std::sqrt(global[0] / std::max(global[1], 1e-300)),
          std::sqrt(global[2] / std::max({global[3], dynamic * dynamic * global_nodes, 1e-300}))};
}

/// A (u, p) solver's step result from the iteration's report: counts, the last relative
/// increments, the residual and the seconds (any result type with these fields).
template <class StepResult>
StepResult step_result_of(const nonlinear::Report& report) {
  StepResult result;
  result.iterations = report.iterations;
  result.factorizations = report.factorizations;
  result.linear_iterations = report.linear_iterations;
  if (!report.increments.empty()) {
    result.velocity_increment = report.increments[0];
    result.pressure_increment = report.increments[1];
  }
  result.residual_norm = report.residual();
  result.assembly_seconds = report.assembly_seconds;
  result.solve_seconds = report.solve_seconds;
  result.setup_seconds = report.setup_seconds;
  return result;
}

/// Throws Diverged, in the words of `solver` ("fluid", "unified") at `when` ("t = 0.5"), unless
/// the (u, p) iteration of `report` converged: the linear solve that failed, or the last
/// relative increments against `tolerance` and the residual.
inline void throw_unless_converged(const nonlinear::Report& report, const std::string& solver, double t,
                                   const std::string& when, double tolerance) {
  if (report.outcome == nonlinear::Outcome::linear_solve_failed)
    throw Diverged(fmt::format("{}: linear solve at t = {} did not converge (relative residual {:.3e}) {}", solver, t,
                               report.last_solve.relative_residual, report.last_solve.message));
  if (report.converged()) return;
  const double velocity = report.increments.empty() ? 0.0 : report.increments[0];
  const double pressure = report.increments.empty() ? 0.0 : report.increments[1];
  throw Diverged(fmt::format(
      "{}: the nonlinear iteration at {} did not converge in {} iterations (relative increments velocity {:.3e}, "
      "pressure {:.3e}; tolerance {:.1e}; residual {:.3e})",
      solver, when, report.iterations, velocity, pressure, tolerance, report.residual()));
}

}  // namespace fsilab::fluid
