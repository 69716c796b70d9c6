#include "coupling/dirichlet_neumann.hpp"

namespace fsilab::coupling {

void DirichletNeumann::begin_step(long n, double t, double dt) {
  flow_->begin_step(n, t, dt);
  structure_->begin_step(n, t, dt);
}

void DirichletNeumann::rewind() {
  flow_->redo_step();
  structure_->redo_step();
}

void DirichletNeumann::apply(const InterfaceVector& x, InterfaceVector& x_tilde) {
  rewind();
  flow_->set_interface_motion(x);
  flow_->solve();
  flow_->interface_load(load_);
  structure_->set_interface_load(load_);
  structure_->solve();
  structure_->interface_motion(x_tilde);
}

fixed_point::FixedPointMap DirichletNeumann::map() {
  return [this](const InterfaceVector& x, InterfaceVector& x_tilde) { apply(x, x_tilde); };
}

}  // namespace fsilab::coupling
