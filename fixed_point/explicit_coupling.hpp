#pragma once
/// Explicit (loose, staggered) coupling: one fluid and one solid solve per step,
/// x_{n+1} = H(x_pred), with no iteration. The baseline that is expected to fail at density
/// ratio ≈ 1 (DESIGN §3.3): its error is not controlled inside the step, so instability
/// shows as growth over the steps, which the time loop watches. The report has status
/// single_pass and the one residual |H(x) − x|, a measure of the splitting error; a non-finite
/// result or a throwing H is still reported as diverged.

#include "fixed_point/acceleration.hpp"

namespace fsilab::fixed_point {

class ExplicitCoupling final : public Acceleration {
 public:
  std::string name() const override { return "explicit"; }
  nlohmann::json settings() const override { return nlohmann::json::object(); }

  /// One pass: x ← H(x). On return the last call of H was H(x_pred), not H(x).
  IterationReport solve_step(const FixedPointMap& H, Vector& x, const ConvergenceCriteria& criteria) override;
  /// x_{k+1} = x̃_k (ω = 1).
  AccelerationInfo accelerate(Vector& x, const Vector& x_tilde) override;
};

}  // namespace fsilab::fixed_point
