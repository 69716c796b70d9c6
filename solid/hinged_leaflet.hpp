#pragma once
/// A rigid leaflet of a bileaflet mechanical valve on its hinge: one rotational degree of
/// freedom θ (the opening angle, growing towards the open position),
///   I θ'' = M(t, θ, θ') + stop moments,
/// with M the moment about the hinge axis (the fluid's, in a coupled run) and the stops of
/// the paper §4.2.3 at the closing and opening angles. Integrated by ARKODE's adaptive
/// explicit Runge–Kutta (ERKStep, order 4), with root functions that land on the stop angle,
/// the release instant and the cycle start exactly. Explicit, because the moment of a
/// partitioned step is a given function of time, not a stiff one (a moment that damps θ' far
/// faster than the step would make the steps small, not wrong); one-step, because the
/// integrator restarts at every advance_to() (below), where a multistep method (CVODE's BDF)
/// would restart at first order each coupling step.
///
/// Each advance_to() integrates the initial value problem from the current state alone (the
/// integrator restarts), so that a coupling iteration that restores a state and redoes a
/// step gets the same result to the bit, and the moment is never asked for past the end of
/// the step.

#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace fsilab::solid {

/// M(t, θ, θ'): the moment about the hinge axis, positive in the opening direction [N m]
/// (per unit depth in 2D).
using HingeMoment = std::function<double(double t, double angle, double angular_velocity)>;

/// The stop that holds the leaflet, if any.
enum class Stop { none, closed, open };
std::string to_string(Stop stop);

struct HingeSettings {
  double inertia = 0.0;       ///< I about the hinge axis [kg m^2] (per unit depth in 2D)
  double closed_angle = 0.0;  ///< θ at the closing stop [rad]
  double open_angle = 0.0;    ///< θ at the opening stop [rad], > closed_angle
  /// > 0: the closing stop holds until the next heart cycle starts (t = k T, the paper's rule);
  /// 0: the moment alone releases it, as at the opening stop.
  double cycle_period = 0.0;
  double relative_tolerance = 1e-8;
  double absolute_tolerance = 1e-10;  ///< on θ [rad] and θ' [rad/s]
  /// > 0 caps the step [s]: a locked leaflet gives ARKODE nothing to resolve, so its steps grow
  /// without bound and a moment that changes sign twice within one of them would be missed.
  double max_step = 0.0;
};

/// A leaflet reaching a stop (locked) or leaving it (released).
struct HingeEvent {
  double time = 0.0;
  Stop stop = Stop::none;
  bool locked = false;
};

class HingedLeaflet {
 public:
  /// Everything advance_to() depends on besides the moment.
  struct State {
    double time = 0.0;
    double angle = 0.0;
    double angular_velocity = 0.0;
    Stop stop = Stop::none;
    /// The closed stop holds at least until this cycle start; -inf: no such hold.
    double release_gate = -std::numeric_limits<double>::infinity();
    std::size_t events = 0;  ///< how many of events() had happened
  };

  /// Throws std::invalid_argument naming the parameter for unphysical input. A leaflet that
  /// starts at a stop and does not move away from it starts locked there.
  HingedLeaflet(const HingeSettings& settings, HingeMoment moment, double angle0, double angular_velocity0 = 0.0,
                double t0 = 0.0);
  ~HingedLeaflet();
  HingedLeaflet(HingedLeaflet&&) noexcept;
  HingedLeaflet& operator=(HingedLeaflet&&) noexcept;

  /// A coupling iteration hands over the fluid moment of its current iterate.
  void set_moment(HingeMoment moment);

  /// Integrates to t >= time(). Throws fsilab::Diverged if ARKODE fails or the moment is not
  /// finite, and rethrows what the moment throws.
  void advance_to(double t);
  void step(double dt) { advance_to(time() + dt); }

  double time() const;
  double angle() const;
  double angular_velocity() const;
  Stop stop() const;
  bool locked() const { return stop() != Stop::none; }
  /// Every lock and release since construction, in time order.
  const std::vector<HingeEvent>& events() const;
  const HingeSettings& settings() const;

  State state() const;
  /// Back to a state of this leaflet (later events are forgotten).
  void restore(const State& state);

 private:
  struct Integrator;
  std::unique_ptr<Integrator> impl_;
};

}  // namespace fsilab::solid
