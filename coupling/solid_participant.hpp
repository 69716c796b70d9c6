#pragma once
/// The elastic solid as the Neumann participant (participant.hpp), wrapping
/// solid::CouplingInterface: the interface load becomes the lumped traction of the solid's
/// space (InterfaceMap::forces_to_traction), a solve is one dynamic step, and the motion is the
/// displacement at the interface vertices. The step's state is the one the solid's dynamics
/// keeps before each step, so redoing the step restores it once a solve has run.
/// Report phase: "solid".

#include "coupling/interface_map.hpp"
#include "coupling/participant.hpp"
#include "solid/coupling_interface.hpp"

namespace fsilab::coupling {

class SolidParticipant final : public Participant {
 public:
  SolidParticipant(solid::CouplingInterface& solid, const InterfaceMap& interface);

  void begin_step(long n, double t, double dt) override;
  void redo_step() override;
  void set_interface_load(const InterfaceLoad& load) override;
  void solve() override;
  void interface_motion(InterfaceVector& x) const override;
  const ParticipantReport& report() const override { return report_; }

  /// The steady coupling (time.steady): a solve is the static equilibrium under the load
  /// (solid::CouplingInterface::equilibrium), and a redone step starts it from the last one.
  void set_steady(bool steady) { steady_ = steady; }

  /// Holds the owned solid nodes `nodes` where they stand, at rest (a valve's leaflet tips at
  /// contact: solid::CouplingInterface::hold, every component); an empty list releases them.
  void hold_nodes(const std::vector<int>& nodes);

 private:
  solid::CouplingInterface* solid_;
  const InterfaceMap* interface_;
  la::Vector traction_;
  bool stepped_ = false;  ///< whether a solve of this step has moved the solid on
  bool steady_ = false;
  double dt_ = 0.0;
  ParticipantReport report_;
};

}  // namespace fsilab::coupling
