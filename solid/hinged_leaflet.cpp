#include "solid/hinged_leaflet.hpp"

#include <arkode/arkode_erkstep.h>
#include <fmt/format.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>

#include <cmath>
#include <cstdlib>
#include <exception>
#include <stdexcept>

#include "core/run_record.hpp"

namespace fsilab::solid {

std::string to_string(Stop stop) {
  switch (stop) {
    case Stop::none:
      return "none";
    case Stop::closed:
      return "closed";
    case Stop::open:
      return "open";
  }
  return "?";
}

/// The state, the rules of the stops and the ARKODE objects. ARKODE's user data points here,
/// not at the HingedLeaflet, so that moving a leaflet keeps the pointer valid.
struct HingedLeaflet::Integrator {
  HingeSettings settings;
  HingeMoment moment;
  State state;
  std::vector<HingeEvent> events;

  SUNContext context = nullptr;
  N_Vector y = nullptr;  // (θ, θ')
  void* arkode = nullptr;
  std::exception_ptr callback_error;  // C frames must not be unwound through
  std::string solver_message;

  ~Integrator() {
    if (arkode) ERKStepFree(&arkode);
    if (y) N_VDestroy(y);
    if (context) SUNContext_Free(&context);
  }

  double limit(Stop stop) const { return stop == Stop::open ? settings.open_angle : settings.closed_angle; }

  double evaluate_moment(double t, double angle, double angular_velocity) const {
    const double M = moment(t, angle, angular_velocity);
    if (!std::isfinite(M))
      throw Diverged(
          fmt::format("hinged leaflet: the moment is {} at t = {}, angle = {}, "
                      "angular velocity = {}",
                      M, t, angle, angular_velocity));
    return M;
  }

  /// > 0 while the moment presses the leaflet onto its stop at time t.
  double pressing(double t) const {
    const double M = evaluate_moment(t, limit(state.stop), 0.0);
    return state.stop == Stop::open ? M : -M;
  }

  /// Paper §4.2.3: "As soon as a leaflet exceeds this angular barrier during systole or diastole,
  /// its position is locked. The leaflets are released from the fully open position if the mean
  /// pressure above the valve exceeds the mean pressure under the valve, and is disengaged from
  /// the closed position as soon as a new heart cycle starts."
  /// A rigid leaflet has only the hinge moment to see the pressure difference by, so it leaves
  /// the open stop when the moment turns towards closing. It leaves the closed stop at the next
  /// cycle start, or later when the moment there still presses it shut: released against its
  /// stop it would cross the barrier at once. Without a cycle period the moment alone decides, at
  /// both stops. The impact is fully inelastic (θ' = 0), as a lock is in the paper.
  void lock(Stop stop, double t) {
    state.stop = stop;
    state.angle = limit(stop);
    state.angular_velocity = 0.0;
    state.release_gate = -std::numeric_limits<double>::infinity();
    if (stop == Stop::closed && settings.cycle_period > 0.0)
      state.release_gate = (std::floor(t / settings.cycle_period) + 1.0) * settings.cycle_period;
    events.push_back({t, stop, true});
    release_if_pulled(t);
  }

  void release(double t) {
    events.push_back({t, state.stop, false});
    state.stop = Stop::none;
    state.release_gate = -std::numeric_limits<double>::infinity();
  }

  void release_if_pulled(double t) {
    if (state.stop != Stop::none && t >= state.release_gate && pressing(t) < 0.0) release(t);
  }

  /// A state reached other than through a root (the start, restore(), a new moment, a cycle
  /// start that fell on the end of a step) may already be due for release.
  void settle() {
    if (state.stop == Stop::none) return;
    if (state.time >= state.release_gate) state.release_gate = -std::numeric_limits<double>::infinity();
    release_if_pulled(state.time);
  }

  static int rhs(double t, N_Vector y, N_Vector ydot, void* data) {
    auto& self = *static_cast<Integrator*>(data);
    const double* u = N_VGetArrayPointer(y);
    double* du = N_VGetArrayPointer(ydot);
    if (self.state.stop != Stop::none) {  // the stop takes the moment
      du[0] = du[1] = 0.0;
      return 0;
    }
    try {
      du[0] = u[1];
      du[1] = self.evaluate_moment(t, u[0], u[1]) / self.settings.inertia;
    } catch (...) {
      self.callback_error = std::current_exception();
      return -1;
    }
    return 0;
  }

  /// Two roots in every mode, so that ERKStepRootInit is called once: free, the two stop angles;
  /// locked, the moment turning away from the stop and (closed, before the next cycle) the
  /// cycle start. A constant stands in for a root a mode does not have.
  static int roots(double t, N_Vector y, double* g, void* data) {
    auto& self = *static_cast<Integrator*>(data);
    const double* u = N_VGetArrayPointer(y);
    const State& s = self.state;
    try {
      if (s.stop == Stop::none) {
        g[0] = u[0] - self.settings.closed_angle;
        g[1] = self.settings.open_angle - u[0];
      } else if (std::isfinite(s.release_gate)) {  // cleared by the root at the cycle start
        g[0] = 1.0;
        g[1] = s.release_gate - t;
      } else {
        g[0] = self.pressing(t);
        g[1] = 1.0;
      }
    } catch (...) {
      self.callback_error = std::current_exception();
      return -1;
    }
    return 0;
  }

  static void capture_message(int, const char* module, const char* function, char* message, void* data) {
    *static_cast<std::string*>(data) = fmt::format("{} {}: {}", module, function, message);
  }

  /// SUNDIALS hands the name over in malloc'ed memory.
  static std::string flag_name(int flag) {
    char* name = ERKStepGetReturnFlagName(flag);
    std::string copy = name ? name : "?";
    std::free(name);
    return copy;
  }

  void check(int flag, const char* call) const {
    if (flag < 0)
      throw std::runtime_error(
          fmt::format("hinged leaflet: {} failed with flag {} ({})", call, flag_name(flag), solver_message));
  }

  void create() {
    check(SUNContext_Create(nullptr, &context), "SUNContext_Create");
    y = N_VNew_Serial(2, context);
    load_state();
    arkode = ERKStepCreate(rhs, state.time, y, context);
    if (!y || !arkode) throw std::runtime_error("hinged leaflet: could not create the ARKODE objects");
    check(ERKStepSetErrHandlerFn(arkode, capture_message, &solver_message), "ERKStepSetErrHandlerFn");
    check(ERKStepSetUserData(arkode, this), "ERKStepSetUserData");
    check(ERKStepSStolerances(arkode, settings.relative_tolerance, settings.absolute_tolerance), "ERKStepSStolerances");
    check(ERKStepRootInit(arkode, 2, roots), "ERKStepRootInit");
    // The released leaflet starts on a stop root (g = 0); ARKODE rightly sets it aside until the
    // leaflet has left the stop, and needs not say so.
    check(ERKStepSetNoInactiveRootWarn(arkode), "ERKStepSetNoInactiveRootWarn");
    // A long locked stretch or a tight tolerance over a cycle: the step count is not the
    // measure of trouble here, ARKODE's own failures are.
    check(ERKStepSetMaxNumSteps(arkode, 1000000), "ERKStepSetMaxNumSteps");
    if (settings.max_step > 0.0) check(ERKStepSetMaxStep(arkode, settings.max_step), "ERKStepSetMaxStep");
  }

  void load_state() {
    double* u = N_VGetArrayPointer(y);
    u[0] = state.angle;
    u[1] = state.angular_velocity;
  }

  void restart(double t_end) {
    load_state();
    check(ERKStepReInit(arkode, rhs, state.time, y), "ERKStepReInit");
    check(ERKStepSetStopTime(arkode, t_end), "ERKStepSetStopTime");  // the moment ends with the step
  }

  void advance_to(double t_end) {
    settle();
    while (state.time < t_end) {
      // ARKODE refuses an interval of round-off size; the state cannot change across it.
      if (t_end - state.time <= 8.0 * std::numeric_limits<double>::epsilon() * std::abs(t_end)) {
        state.time = t_end;
        break;
      }
      restart(t_end);
      double t_reached = state.time;
      callback_error = nullptr;
      const int flag = ERKStepEvolve(arkode, t_end, y, &t_reached, ARK_NORMAL);
      if (callback_error) std::rethrow_exception(callback_error);
      if (flag < 0)
        throw Diverged(fmt::format("hinged leaflet: ARKODE failed at t = {} on the way to t = {}: {} ({})", t_reached,
                                   t_end, flag_name(flag), solver_message));
      const double* u = N_VGetArrayPointer(y);
      state.time = flag == ARK_ROOT_RETURN ? t_reached : t_end;
      if (state.stop == Stop::none) {
        state.angle = u[0];
        state.angular_velocity = u[1];
      }
      if (flag == ARK_ROOT_RETURN) {
        int found[2] = {0, 0};
        check(ERKStepGetRootInfo(arkode, found), "ERKStepGetRootInfo");
        on_root(found);
      } else if (state.stop == Stop::none) {
        // A stop root set aside at a release and never re-armed would let the leaflet through.
        if (state.angle > settings.open_angle) lock(Stop::open, state.time);
        else if (state.angle < settings.closed_angle) lock(Stop::closed, state.time);
      }
    }
  }

  void on_root(const int found[2]) {
    const double t = state.time;
    if (state.stop == Stop::none) {
      if (found[0]) lock(Stop::closed, t);
      else if (found[1]) lock(Stop::open, t);
    } else if (found[1]) {  // the cycle start
      state.release_gate = -std::numeric_limits<double>::infinity();
      release_if_pulled(t);
    } else if (found[0]) {
      // ARKODE returns the first instant past the sign change, where the moment no longer
      // presses (or is exactly zero): release, not a second look at the sign.
      release(t);
    }
  }
};

namespace {

void require(bool ok, const std::string& message) {
  if (!ok) throw std::invalid_argument("hinged leaflet: " + message);
}

}  // namespace

HingedLeaflet::HingedLeaflet(const HingeSettings& s, HingeMoment moment, double angle0, double angular_velocity0,
                             double t0)
    : impl_(std::make_unique<Integrator>()) {
  require(std::isfinite(s.inertia) && s.inertia > 0.0, fmt::format("inertia must be > 0, got {}", s.inertia));
  require(std::isfinite(s.closed_angle), fmt::format("closed_angle must be finite, got {}", s.closed_angle));
  require(std::isfinite(s.open_angle) && s.open_angle > s.closed_angle,
          fmt::format("open_angle must be > closed_angle = {}, got {}", s.closed_angle, s.open_angle));
  require(std::isfinite(s.cycle_period) && s.cycle_period >= 0.0,
          fmt::format("cycle_period must be >= 0 (0: none), got {}", s.cycle_period));
  require(s.relative_tolerance > 0.0, fmt::format("relative_tolerance must be > 0, got {}", s.relative_tolerance));
  require(s.absolute_tolerance > 0.0, fmt::format("absolute_tolerance must be > 0, got {}", s.absolute_tolerance));
  require(s.max_step >= 0.0, fmt::format("max_step must be >= 0 (0: none), got {}", s.max_step));
  require(static_cast<bool>(moment), "the moment callback is empty");
  require(std::isfinite(angle0) && angle0 >= s.closed_angle && angle0 <= s.open_angle,
          fmt::format("angle0 must lie in [closed_angle, open_angle] = [{}, {}], got {}", s.closed_angle, s.open_angle,
                      angle0));
  require(std::isfinite(angular_velocity0), fmt::format("angular_velocity0 must be finite, got {}", angular_velocity0));
  require(std::isfinite(t0), fmt::format("t0 must be finite, got {}", t0));

  auto& it = *impl_;
  it.settings = s;
  it.moment = std::move(moment);
  it.state.time = t0;
  it.state.angle = angle0;
  it.state.angular_velocity = angular_velocity0;
  it.create();
  // Not it.lock(): the moment is not asked for before the first advance_to, by when a
  // coupling has set it. A cycle that starts at t0 counts as started.
  const Stop at = angle0 == s.open_angle && angular_velocity0 >= 0.0     ? Stop::open
                  : angle0 == s.closed_angle && angular_velocity0 <= 0.0 ? Stop::closed
                                                                         : Stop::none;
  if (at != Stop::none) {
    it.state.stop = at;
    it.state.angular_velocity = 0.0;
    if (at == Stop::closed && s.cycle_period > 0.0)
      it.state.release_gate = std::ceil(t0 / s.cycle_period) * s.cycle_period;
    it.events.push_back({t0, at, true});
  }
}

HingedLeaflet::~HingedLeaflet() = default;
HingedLeaflet::HingedLeaflet(HingedLeaflet&&) noexcept = default;
HingedLeaflet& HingedLeaflet::operator=(HingedLeaflet&&) noexcept = default;

void HingedLeaflet::set_moment(HingeMoment moment) {
  require(static_cast<bool>(moment), "the moment callback is empty");
  impl_->moment = std::move(moment);
}

void HingedLeaflet::advance_to(double t) {
  if (!(t >= impl_->state.time))
    throw std::invalid_argument(
        fmt::format("hinged leaflet: advance_to(t = {}) is behind the leaflet's time {}", t, impl_->state.time));
  impl_->advance_to(t);
}

double HingedLeaflet::time() const { return impl_->state.time; }
double HingedLeaflet::angle() const { return impl_->state.angle; }
double HingedLeaflet::angular_velocity() const { return impl_->state.angular_velocity; }
Stop HingedLeaflet::stop() const { return impl_->state.stop; }
const std::vector<HingeEvent>& HingedLeaflet::events() const { return impl_->events; }
const HingeSettings& HingedLeaflet::settings() const { return impl_->settings; }

HingedLeaflet::State HingedLeaflet::state() const {
  State s = impl_->state;
  s.events = impl_->events.size();
  return s;
}

void HingedLeaflet::restore(const State& s) {
  require(s.events <= impl_->events.size(),
          "restore() got a state from another leaflet (more events than it has seen)");
  impl_->state = s;
  impl_->events.resize(s.events);
}

}  // namespace fsilab::solid
