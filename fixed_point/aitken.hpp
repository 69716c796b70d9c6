#pragma once
/// Aitken Δ² dynamic relaxation (Küttler & Wall 2008, Comput. Mech. 43, eq. 44):
///   x_{k+1} = x_k + ω_k r_k,   ω_{k+1} = −ω_k r_kᵀ(r_{k+1} − r_k) / |r_{k+1} − r_k|²,
/// r_k = x̃_k − x_k: the secant estimate of the best relaxation along the last residual
/// difference, so the factor follows the interface's dominant mode (on the added-mass problem
/// ω → 1/(1 + m_a/m_s)). ω is capped, |ω| ≤ omega_max, sign kept. The first ω of a step is
/// initial_omega or, with first_omega = previous, the previous step's last ω; that ω is the
/// only thing carried across steps. A step whose |ω| falls below stall_omega stops as stalled
/// ("Aitken ω collapsed towards 0"), since updates of size ω r no longer move the iterate.

#include "fixed_point/acceleration.hpp"

namespace fsilab::fixed_point {

enum class FirstOmega { initial, previous };

struct AitkenSettings {
  double initial_omega = 0.5;  ///< ω_0 of the first step (of every step with first_omega initial)
  double omega_max = 10.0;     ///< cap on |ω| (a safeguard; Küttler & Wall use none)
  FirstOmega first_omega = FirstOmega::initial;
  double stall_omega = 1e-8;  ///< |ω| below this is a collapse (0: never)
};

class AitkenRelaxation final : public Acceleration {
 public:
  explicit AitkenRelaxation(const AitkenSettings& settings = {});
  std::string name() const override { return "aitken"; }
  nlohmann::json settings() const override;

  void begin_step(const Vector& x0) override;
  AccelerationInfo accelerate(Vector& x, const Vector& x_tilde) override;
  std::string stall_reason() const override;

  /// {"omega": the last ω of the previous step, or null before the first step}.
  CarriedState carried_state() const override;
  void restore(const CarriedState& state) override;
  void reset() override;

  double omega() const { return omega_; }  ///< the ω of the last update

 private:
  double capped(double omega, AccelerationInfo& info) const;

  AitkenSettings settings_;
  double omega_ = 0.0;
  bool have_previous_step_ = false;  ///< omega_ holds a previous step's last ω
  int iteration_ = 0;                ///< updates done in this step
  Vector previous_residual_;
};

}  // namespace fsilab::fixed_point
