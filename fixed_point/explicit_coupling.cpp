#include "fixed_point/explicit_coupling.hpp"

#include <fmt/format.h>

#include "core/run_record.hpp"

namespace fsilab::fixed_point {

IterationReport ExplicitCoupling::solve_step(const FixedPointMap& H, Vector& x, const ConvergenceCriteria& criteria) {
  IterationReport report;
  report.scheme = name();
  ConvergenceMonitor monitor(criteria, report);
  Vector x_tilde = Vector::zeros_like(x);
  try {
    H(x, x_tilde);
  } catch (const fsilab::Diverged& e) {
    monitor.diverged(fmt::format("the fixed-point map failed: {}", e.what()));
    return report;
  }
  const double residual = norm(x_tilde - x);
  const auto status = monitor.record(residual, norm(x_tilde));
  if (status == IterationStatus::diverged) return report;  // not finite
  report.status = IterationStatus::single_pass;
  report.reason = fmt::format("explicit coupling: one pass, |H(x) - x| = {:.3e}", residual);
  report.updates.push_back(accelerate(x, x_tilde));
  return report;
}

AccelerationInfo ExplicitCoupling::accelerate(Vector& x, const Vector& x_tilde) {
  x = x_tilde;
  AccelerationInfo info;
  info.omega = 1.0;
  return info;
}

}  // namespace fsilab::fixed_point
