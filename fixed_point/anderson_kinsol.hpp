#pragma once
/// Anderson acceleration of the fixed point x = H(x) by SUNDIALS KINSOL's fixed-point solver
/// (KINSol with KIN_FP and KINSetMAA(m); Walker & Ni 2011): with r_k = x̃_k − x_k and the
/// last m differences ΔR of residuals and ΔX̃ of x̃,
///   γ = argmin |r_k − ΔR γ|,   x_{k+1} = x̃_k − ΔX̃ γ   (damped: mixed with β, damping),
/// i.e. IQN-ILS with at most m columns, no reuse across steps and no relaxation of the first
/// iteration (x_1 = x̃_0, or x_0 + β r_0 with damping β < 1).
///
/// KINSOL drives the iteration and calls H itself, so this scheme implements solve_step, not
/// accelerate(), which throws. Its stopping rules are ours: H is wrapped in a callback that
/// measures the residual with ConvergenceMonitor and, when the step must stop, returns a
/// failure code to KINSOL (KINSOL's own test, on the step length, is switched off). The
/// interface data live in an N_Vector over Vector (kinsol_nvector.hpp), so KINSOL's
/// reductions are parallel. Nothing carries across steps: KINSOL starts its Anderson history
/// afresh in every KINSol call, i.e. every step.

#include "fixed_point/acceleration.hpp"

namespace fsilab::fixed_point {

struct AndersonSettings {
  int m = 5;             ///< Anderson depth: residual differences kept (KINSetMAA)
  double damping = 1.0;  ///< β in (0, 1]: 1 is undamped (KINSetDampingAA)
  int delay = 0;         ///< plain fixed-point iterations before Anderson starts (KINSetDelayAA)
};

class AndersonKinsol final : public Acceleration {
 public:
  explicit AndersonKinsol(const AndersonSettings& settings = {});
  std::string name() const override { return "anderson"; }
  nlohmann::json settings() const override;

  IterationReport solve_step(const FixedPointMap& H, Vector& x, const ConvergenceCriteria& criteria) override;
  /// Throws std::logic_error: KINSOL drives its own iteration; call solve_step.
  AccelerationInfo accelerate(Vector& x, const Vector& x_tilde) override;

 private:
  AndersonSettings settings_;
};

}  // namespace fsilab::fixed_point
