// The common fixed-point loop of one coupling step: evaluate H, measure the residual, stop by
// the rules of ConvergenceMonitor, or let the scheme compute the next iterate.
#include "fixed_point/acceleration.hpp"

#include <fmt/format.h>

#include <chrono>
#include <stdexcept>

#include "core/run_record.hpp"

namespace fsilab::fixed_point {

namespace {

/// Adds the wall time of its scope to `seconds`.
class ScopedTimer {
 public:
  explicit ScopedTimer(double& seconds) : seconds_(seconds) {}
  ~ScopedTimer() { seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count(); }

 private:
  double& seconds_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

}  // namespace

IterationReport Acceleration::solve_step(const FixedPointMap& H, Vector& x, const ConvergenceCriteria& criteria) {
  IterationReport report;
  report.scheme = name();
  ConvergenceMonitor monitor(criteria, report);
  Vector x_tilde = Vector::zeros_like(x);
  {
    ScopedTimer timer(report.acceleration_seconds);
    begin_step(x);
  }
  for (;;) {
    try {
      H(x, x_tilde);
    } catch (const fsilab::Diverged& e) {
      monitor.diverged(fmt::format("the fixed-point map failed at iteration {}: {}", report.iterations, e.what()));
      break;
    }
    const auto status = monitor.record(norm(x_tilde - x), norm(x_tilde));
    ScopedTimer timer(report.acceleration_seconds);
    if (status) {
      if (*status == IterationStatus::converged) end_step(x, x_tilde);
      break;
    }
    const Vector x_k = x;
    report.updates.push_back(accelerate(x, x_tilde));
    if (const auto why = stall_reason(); !why.empty()) {
      x = x_k;  // keep x consistent with the last evaluation of H
      monitor.stalled(why);
      break;
    }
  }
  return report;
}

void Acceleration::begin_step(const Vector&) {}

void Acceleration::end_step(const Vector&, const Vector&) {}

void Acceleration::restore(const CarriedState& state) {
  if (!state.values.empty() || !state.vectors.empty())
    throw std::invalid_argument(fmt::format("{}: carries nothing across steps, but the state to restore holds {}",
                                            name(), state.values.dump()));
}

}  // namespace fsilab::fixed_point
