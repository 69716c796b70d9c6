#pragma once
/// The three-element Windkessel (R_p, C, R_d), a 0D model of the arteries downstream of an
/// outlet: the outlet pressure p_out = p_c + R_p Q, with the capacitor's pressure p_c from
///   C dp_c/dt = Q - (p_c - p_distal) / R_d,
/// Q the flow rate out of the domain (fluid_parameters.hpp, WindkesselSettings, for units).
///
/// A step from t^{n-1} to t^n = t^{n-1} + k is the trapezoidal rule (Crank–Nicolson), second
/// order in k and A-stable for any R_d C:
///   C (p_c^n - p_c^{n-1}) / k = (Q^n + Q^{n-1})/2 - ((p_c^n + p_c^{n-1})/2 - p_distal) / R_d,
/// solved for p_c^n in closed form (the ODE is linear). For a constant Q the steady state is
/// p_out = (R_p + R_d) Q + p_distal, which the scheme keeps exactly.

namespace fsilab::fluid {

struct WindkesselSettings;

class Windkessel {
 public:
  /// What a step needs to go on from: the capacitor pressure and the flow rate at the same time
  /// (the trapezoid's previous point). It is the model's checkpoint.
  struct State {
    double p_c = 0.0;  ///< [Pa]
    double Q = 0.0;    ///< the outward flow rate at the time of p_c
  };

  /// Starts from p_c = settings.p0 with flow rate `Q0`.
  Windkessel(const WindkesselSettings& settings, double Q0 = 0.0);

  /// Advances over a step of length k to the flow rate `Q`; returns p_out at its end.
  double advance(double Q, double k);

  double capacitor_pressure() const { return state_.p_c; }
  double flow_rate() const { return state_.Q; }
  double outlet_pressure() const { return state_.p_c + R_p_ * state_.Q; }  ///< p_c + R_p Q
  /// (R_p + R_d) Q + p_distal: p_out of a flow rate held constant for long.
  double steady_pressure(double Q) const { return (R_p_ + R_d_) * Q + p_distal_; }

  const State& state() const { return state_; }
  void restore(const State& state) { state_ = state; }

 private:
  double R_p_, C_, R_d_, p_distal_;
  State state_;
};

}  // namespace fsilab::fluid
