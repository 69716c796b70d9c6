#include "coupling/participant.hpp"

#include <stdexcept>

namespace fsilab::coupling {

void ParticipantReport::add_seconds(const std::string& phase, double s) {
  for (auto& [name, total] : seconds)
    if (name == phase) {
      total += s;
      return;
    }
  seconds.push_back({phase, s});
}

double ParticipantReport::seconds_in(const std::string& phase) const {
  for (const auto& [name, total] : seconds)
    if (name == phase) return total;
  return 0.0;
}

void Participant::set_interface_motion(const InterfaceVector&) {
  throw std::logic_error("coupling: this participant takes no interface motion (it is a Neumann participant)");
}

void Participant::interface_load(InterfaceLoad&) const {
  throw std::logic_error("coupling: this participant gives no interface load (it is a Neumann participant)");
}

void Participant::set_interface_load(const InterfaceLoad&) {
  throw std::logic_error("coupling: this participant takes no interface load (it is a Dirichlet participant)");
}

void Participant::interface_motion(InterfaceVector&) const {
  throw std::logic_error("coupling: this participant gives no interface motion (it is a Dirichlet participant)");
}

}  // namespace fsilab::coupling
