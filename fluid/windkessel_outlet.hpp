#pragma once
/// A Windkessel (windkessel.hpp) closing the outlet of a flow solver, explicitly: the step
/// t^{n-1} -> t^n imposes the traction -p_out n with p_out the model's outlet pressure at
/// t^{n-1} (from the flow rate Q^{n-1} of the accepted state), held over the step; once the
/// step is solved the model advances to t^n with the step's Q^n. Lagging p_out by one step
/// keeps each step's nonlinear system that of a prescribed pressure — its Jacobian has no
/// flow-rate coupling across the outlet — at the price of a first-order splitting error in k
/// (the model itself is second order); at a steady state nothing lags.
///
/// A step may be solved more than once (the coupling iterations of a partitioned run redo it
/// from t^{n-1}): begin_step(t^{n-1}) then returns to the model's state at t^{n-1}, so the
/// state at t^n always comes from the last solve.

#include "fluid/windkessel.hpp"

namespace fsilab::fluid {

class WindkesselOutlet {
 public:
  /// The model at time `t0` (p_c = settings.p0) with the flow rate `Q0` of the state at t0.
  WindkesselOutlet(const WindkesselSettings& settings, double Q0, double t0 = 0.0);

  /// The step to `t` of length `k` starts: from the state last ended at t - k, or again from
  /// the state it started from if this step is being redone. Throws std::logic_error for any
  /// other start.
  void begin_step(double t, double k);
  /// The step's solve ended with the outward flow rate `Q`.
  void end_step(double Q);

  /// p_out that the step under way imposes (the model at its start).
  double applied_pressure() const { return start_.p_c + R_p_ * start_.Q; }
  /// The model at the end of the last step solved: p_out, p_c, Q and its time.
  double outlet_pressure() const { return model_.outlet_pressure(); }
  const Windkessel& model() const { return model_; }
  double time() const { return time_; }
  /// The model at time t in the given state, as from a checkpoint: the next step starts at t.
  void restore(double t, const Windkessel::State& state);

 private:
  Windkessel model_;         ///< at time_
  double R_p_;               ///< for applied_pressure
  double time_ = 0.0;        ///< of the model's state
  Windkessel::State start_;  ///< at start_time_: where the step under way began
  double start_time_ = 0.0;
  double end_time_ = 0.0, k_ = 0.0;  ///< of the step under way
};

}  // namespace fsilab::fluid
