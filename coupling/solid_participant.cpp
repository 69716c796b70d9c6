#include "coupling/solid_participant.hpp"

namespace fsilab::coupling {

SolidParticipant::SolidParticipant(solid::CouplingInterface& solid, const InterfaceMap& interface)
    : solid_(&solid), interface_(&interface), traction_(solid.solid().space().owned_map()) {}

void SolidParticipant::begin_step(long, double, double dt) {
  dt_ = dt;
  stepped_ = false;
  report_ = {};
}

void SolidParticipant::redo_step() {
  if (stepped_ && !steady_) solid_->restore();  // steady: Newton goes on from the last equilibrium
  stepped_ = false;
}

void SolidParticipant::set_interface_load(const InterfaceLoad& load) {
  interface_->forces_to_traction(load, traction_);
  solid_->set_interface_traction(traction_);
}

void SolidParticipant::solve() {
  stepped_ = true;  // also a step that fails: its half-iterated state is undone by redo_step
  const solid::NewtonReport r = [&] {
    const auto timer = report_.time("solid");
    return steady_ ? solid_->equilibrium() : solid_->step(dt_);
  }();
  report_.iterations += r.iterations;
  report_.linear_iterations += r.linear_iterations;
}

void SolidParticipant::hold_nodes(const std::vector<int>& nodes) {
  const int c = solid_->solid().space().components();
  std::vector<int> dofs;
  for (int node : nodes)
    for (int a = 0; a < c; ++a) dofs.push_back(node * c + a);
  solid_->hold(dofs);
}

void SolidParticipant::interface_motion(InterfaceVector& x) const {
  interface_->gather_solid(solid_->solid().space(), solid_->displacement(), x.local());
}

}  // namespace fsilab::coupling
