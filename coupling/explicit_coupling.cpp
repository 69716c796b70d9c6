#include "coupling/explicit_coupling.hpp"

#include <fmt/format.h>

#include "core/run_record.hpp"

namespace fsilab::coupling {

CouplingReport ExplicitCoupling::solve_step(const FixedPointMap& H, InterfaceVector& x,
                                            const ConvergenceCriteria& criteria) {
  CouplingReport report;
  report.scheme = name();
  ConvergenceMonitor monitor(criteria, report);
  InterfaceVector x_tilde = InterfaceVector::zeros_like(x);
  try {
    H(x, x_tilde);
  } catch (const fsilab::Diverged& e) {
    monitor.diverged(fmt::format("the fixed-point map failed: {}", e.what()));
    return report;
  }
  const double residual = norm(x_tilde - x);
  const auto status = monitor.record(residual, norm(x_tilde));
  if (status == CouplingStatus::diverged) return report;  // not finite
  report.status = CouplingStatus::single_pass;
  report.reason = fmt::format("explicit coupling: one pass, |H(x) - x| = {:.3e}", residual);
  report.updates.push_back(accelerate(x, x_tilde));
  return report;
}

AccelerationInfo ExplicitCoupling::accelerate(InterfaceVector& x, const InterfaceVector& x_tilde) {
  x = x_tilde;
  AccelerationInfo info;
  info.omega = 1.0;
  return info;
}

}  // namespace fsilab::coupling
