#include "solid/coupling_interface.hpp"

namespace fsilab::solid {

CouplingInterface::CouplingInterface(SolidOperator& op, std::vector<int> interface_markers,
                                     std::vector<int> clamped_dofs, TimeScheme scheme, LinearSolver& solver,
                                     NewtonSettings newton)
    : op_(&op), markers_(std::move(interface_markers)) {
  interface_dofs_ = op.boundary_dofs(markers_);
  dynamics_ = std::make_unique<Dynamics>(op, std::move(scheme), std::move(clamped_dofs), solver, newton);
}

void CouplingInterface::initialize(double t0) {
  la::Vector zero(op_->space().owned_map());
  dynamics_->initialize(zero, zero, t0);
}

void CouplingInterface::set_interface_traction(const la::Vector& traction) {
  op_->set_traction_field(markers_, traction);
}

NewtonReport CouplingInterface::step(double dt) { return dynamics_->step(dt); }

}  // namespace fsilab::solid
