#pragma once
/// What a partitioned coupling sees of the solid (DESIGN §3.3, Dirichlet–Neumann): it sets
/// the fluid traction on the interface, advances or redoes a time step, and reads the
/// interface displacement and velocity. Everything else stays inside solid/.
///
/// Vectors are on the solid's displacement space (owned map, components interleaved); the
/// interface nodes are those on the facets of the interface markers. The traction is per unit
/// *reference* area (first Piola): a fluid traction t on the deformed interface enters as
/// t da / dA, which the coupling computes from the solid's F (for a conforming interface the
/// fluid's facet measures give da directly).

#include "solid/dynamics.hpp"

#include <memory>
#include <vector>

namespace fsilab::solid {

class CouplingInterface {
 public:
  /// `op` carries the body loads; `interface_markers` name the wet boundary.
  CouplingInterface(SolidOperator& op, std::vector<int> interface_markers, std::vector<int> clamped_dofs,
                    TimeScheme scheme, LinearSolver& solver, NewtonSettings newton);

  /// Start at rest (u = v = 0) at t0.
  void initialize(double t0 = 0.0);
  /// The traction for the next step() (replaces the previous one).
  void set_interface_traction(const la::Vector& traction);
  /// One step of dt from the last accepted state; throws fsilab::Diverged.
  NewtonReport step(double dt);
  /// The static equilibrium under the present traction, from the present displacement
  /// (Dynamics::equilibrium); throws fsilab::Diverged.
  NewtonReport equilibrium() { return dynamics_->equilibrium(); }
  /// Back to the state before the last step() (a coupling iteration redoes the step).
  void restore() { dynamics_->restore(); }
  /// Continue from a saved u, v, a at time t (restart; Dynamics::resume).
  void resume(const la::Vector& u, const la::Vector& v, const la::Vector& a, double t) {
    dynamics_->resume(u, v, a, t);
  }

  /// Holds the owned dofs `dofs` at their current displacement, at rest (Dynamics::hold);
  /// an empty list releases them.
  void hold(const std::vector<int>& dofs) { dynamics_->hold(dofs); }

  const la::Vector& displacement() const { return dynamics_->displacement(); }
  const la::Vector& velocity() const { return dynamics_->velocity(); }
  const la::Vector& acceleration() const { return dynamics_->acceleration(); }
  /// Owned dofs of the interface nodes (all components).
  const std::vector<int>& interface_dofs() const { return interface_dofs_; }
  const SolidOperator& solid() const { return *op_; }
  double time() const { return dynamics_->time(); }

 private:
  SolidOperator* op_;
  std::vector<int> markers_, interface_dofs_;
  std::unique_ptr<Dynamics> dynamics_;
};

}  // namespace fsilab::solid
