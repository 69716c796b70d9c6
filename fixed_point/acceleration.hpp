#pragma once
/// Fixed-point acceleration behind one small interface (the shape of preCICE's
/// acceleration::Acceleration). Physics-free: the partitioned driver (coupling/) iterates the
/// Dirichlet–Neumann map on the interface displacement with it, the unified solver's split
/// iteration (unified/split_relaxation.hpp) its pressure–momentum sweep on the whole (U, P).
///
/// One step's problem is the fixed point x = H(x) (in coupling: H passes x to the fluid, hands
/// the fluid traction to the solid, and returns the solid's interface data x̃ = H(x)).
/// A scheme turns the pair (x_k, x̃_k) into the next iterate x_{k+1}:
///   explicit  x_{k+1} = x̃_k, one pass per step             (explicit_coupling.hpp)
///   constant  x_{k+1} = x_k + ω r_k                         (constant_relaxation.hpp)
///   aitken    x_{k+1} = x_k + ω_k r_k, ω_k by Aitken's Δ²   (aitken.hpp)
///   iqn-ils   quasi-Newton on least squares of past residual differences (iqn_ils.hpp)
///   anderson  Anderson acceleration by SUNDIALS KINSOL      (anderson_kinsol.hpp)
/// with r_k = x̃_k − x_k. make_acceleration() (factory.hpp) builds one from a name and JSON.
///
/// Design. The time loop calls one thing, solve_step(H, x, criteria): the whole fixed-point
/// iteration of a step, with H as a callback. That is the only form that fits every scheme:
/// KINSOL drives its own iteration and calls H itself, so a per-iteration interface alone
/// (preCICE's performAcceleration, called by the time loop) cannot host it. The schemes that
/// update one iterate at a time implement the per-iteration part — begin_step, accelerate,
/// end_step — and inherit the common loop (acceleration.cpp), so that the loop, the stopping
/// rules (convergence.hpp) and the logging are written once; a new relaxation or
/// quasi-Newton scheme is one small class with accelerate(). Rejected: a second interface
/// level (IteratedAcceleration between Acceleration and Aitken) — the only scheme that would
/// not sit below it is Anderson, which instead overrides solve_step and refuses accelerate.
///
/// What carries across steps is explicit: carried_state() returns it (for the step log and
/// for checkpoints) and restore() puts it back, so N steps = N/2 + restart + N/2.

#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "fixed_point/convergence.hpp"
#include "fixed_point/vector.hpp"

namespace fsilab::fixed_point {

/// One Dirichlet–Neumann pass: x̃ = H(x). x_tilde arrives sized like x. It is called on all
/// ranks together; it may throw fsilab::Diverged (on every rank), which ends the step as
/// diverged.
using FixedPointMap = std::function<void(const Vector& x, Vector& x_tilde)>;

/// What a scheme keeps from one step to the next: scalars in `values` (Aitken's last ω; the
/// step and iteration each IQN-ILS column came from) and rank-local interface vectors (the
/// IQN-ILS columns), in an order that `values` describes.
struct CarriedState {
  nlohmann::json values = nlohmann::json::object();
  std::vector<Vector> vectors;
};

class Acceleration {
 public:
  virtual ~Acceleration() = default;

  /// "explicit", "constant", "aitken", "iqn-ils", "anderson": the strategy name (DESIGN §2).
  virtual std::string name() const = 0;
  /// The settings in effect, as the factory would read them back.
  virtual nlohmann::json settings() const = 0;

  /// Solves one step's fixed point x = H(x), starting from the predictor in x. On return x
  /// is the last iterate and the last call of H was H(x), so the sub-solvers hold the state
  /// of x (explicit coupling: x = H(x_pred), its one pass). The report says whether it converged
  /// and why it stopped; a failure is a result, not an exception. Collective.
  virtual IterationReport solve_step(const FixedPointMap& H, Vector& x, const ConvergenceCriteria& criteria);

  // The per-iteration part, called by the common loop of solve_step.

  /// A new step starts from the predictor x0: forget the previous step's iterates, keep what
  /// carries across steps.
  virtual void begin_step(const Vector& x0);
  /// x holds x_k and becomes x_{k+1}; x_tilde = H(x_k).
  virtual AccelerationInfo accelerate(Vector& x, const Vector& x_tilde) = 0;
  /// The step converged at (x, x̃ = H(x)) without a further update: keep what carries.
  virtual void end_step(const Vector& x, const Vector& x_tilde);
  /// Why the scheme cannot make progress (Aitken's ω collapsed), or empty; asked after each
  /// update.
  virtual std::string stall_reason() const { return {}; }

  /// What carries across steps, and putting it back (restart).
  virtual CarriedState carried_state() const { return {}; }
  virtual void restore(const CarriedState& state);
  /// Forget everything that carries across steps (a new run).
  virtual void reset() {}
};

}  // namespace fsilab::fixed_point
