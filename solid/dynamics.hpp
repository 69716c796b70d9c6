#pragma once
/// Time stepping of the solid with a scheme of the generalized-alpha family (time_scheme.hpp):
/// one Newton solve per step for u_{n+1}, with the consistent Jacobian
///   (1 - alpha_m) / (beta dt^2) M + (1 - alpha_f) K(u_{n+1-alpha_f}).
///
/// The loads (body force, tractions) are whatever the SolidOperator holds when step() is
/// called; a coupling sets the interface traction before each step (or each coupling
/// iteration: step() may be repeated from the same state with restore()).

#include "core/assembler.hpp"
#include "solid/newton.hpp"
#include "solid/solid_operator.hpp"
#include "solid/time_scheme.hpp"

namespace fsilab::solid {

class Dynamics {
 public:
  /// `clamped`: the dofs held at zero displacement (and velocity).
  Dynamics(const SolidOperator& op, TimeScheme scheme, std::vector<int> clamped, LinearSolver& solver,
           NewtonSettings newton);

  /// State at t0 from u0 and v0 (owned map); a0 solves M a0 = f_ext - f_int(u0).
  void initialize(const la::Vector& u0, const la::Vector& v0, double t0 = 0.0);
  /// Advances by dt. Throws fsilab::Diverged (with the residual history) if Newton fails.
  NewtonReport step(double dt);

  /// The static equilibrium f_int(u) = f_ext under the loads held now, by Newton from the
  /// present displacement (a steady coupling's solid: no inertia, no time); at rest after it.
  /// restore() returns to the state before it. Throws fsilab::Diverged if Newton fails.
  NewtonReport equilibrium();
  /// The state before the last step() (for coupling iterations that redo a step).
  void restore();
  /// Continue from a saved state (restart): u, v and a at time t, taken as they are (a is not
  /// recomputed, so that the next step is the one the interrupted run would have taken).
  void resume(const la::Vector& u, const la::Vector& v, const la::Vector& a, double t);

  /// Holds the owned dofs `dofs` where they stand (a valve's leaflet tips at contact): from
  /// the next step on they are Dirichlet dofs at their current displacement, and their
  /// velocity and acceleration are zero now, so that the time scheme keeps them at rest
  /// instead of reflecting the motion they had. Replaces the previous held set; an empty list
  /// releases them. The clamped dofs stay clamped.
  void hold(const std::vector<int>& dofs);

  double time() const { return time_; }
  const la::Vector& displacement() const { return *u_; }
  const la::Vector& velocity() const { return *v_; }
  const la::Vector& acceleration() const { return *a_; }
  const TimeScheme& scheme() const { return scheme_; }

  /// 1/2 v.M v.
  double kinetic_energy() const;
  /// Kinetic + stored energy - f_ext.u (the potential of dead loads): conserved by the exact
  /// solution of an undamped problem under constant loads.
  double total_energy() const;

 private:
  const SolidOperator* op_;
  TimeScheme scheme_;
  DirichletBC clamped_;
  std::size_t num_clamped_ = 0;  ///< clamped_ is these, then the held dofs (hold)
  LinearSolver* solver_;
  NewtonSettings newton_;
  Teuchos::RCP<la::FECrsMatrix> mass_;
  Teuchos::RCP<la::Vector> u_, v_, a_, u_old_, v_old_, a_old_;
  double time_ = 0.0, time_old_ = 0.0;
};

}  // namespace fsilab::solid
