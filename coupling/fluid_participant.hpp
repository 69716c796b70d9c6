#pragma once
/// The flow as the Dirichlet participant (participant.hpp): the ALE Navier–Stokes solver on the
/// fluid region, with its mesh moved by the linear smoother from the interface displacement.
///
/// set_interface_motion(x): the displacement of each interface vertex, by fluid vertex
/// (InterfaceMap::scatter_to_fluid_vertices), is the smoother's data on the interface; the
/// other marked boundaries (`fixed`) stay; the mesh velocity M follows, and u = M holds on the
/// interface (NavierStokes::add_mesh_velocity_condition): the wall moves with the mesh, whose
/// rate over the step the Crank–Nicolson mean of the interface data equals exactly. A cell that
/// the motion inverts ends the step as diverged, on every rank together.
/// solve(): one Navier–Stokes step. interface_load(): minus the residual on the velocity rows of
/// the owned interface vertices, the rows whose sum is the fluid's force on the body.
/// The step's state is the mesh position and (U, P); the mesh velocity, the residual and the
/// interface velocity are recomputed by every iteration before they are read.
/// Report phases: "mesh_motion", "fluid", and the fluid's own "fluid_assembly", "fluid_solve".
///
/// Held vertices (hold_at_rest) are put back where they were after the smoother's move, with
/// M = 0 there: the ALE map is arbitrary inside the fluid, so this is a valid mesh motion as
/// long as M is the vertices' true rate, which it is.

#include "coupling/interface_map.hpp"
#include "coupling/participant.hpp"
#include "fluid/mesh_motion.hpp"
#include "fluid/quality_smoother.hpp"
#include "fluid/navier_stokes.hpp"

#include <Teuchos_ParameterList.hpp>

#include <memory>
#include <vector>

namespace fsilab::coupling {

class FluidParticipant final : public Participant {
 public:
  /// Adds the interface condition to `fluid` and builds the smoother on the mesh as it stands
  /// (the reference configuration). `interface_tag`: the interface's facet tag in the fluid mesh.
  FluidParticipant(fluid::NavierStokes& fluid, Mesh& mesh, const InterfaceMap& interface, int interface_tag,
                   const std::vector<int>& fixed_tags, const Teuchos::ParameterList& solver)
      : FluidParticipant(fluid, mesh, interface, std::vector<int>{interface_tag}, fixed_tags, solver) {}
  /// The interface as the union of the facet groups `interface_tags`.
  FluidParticipant(fluid::NavierStokes& fluid, Mesh& mesh, const InterfaceMap& interface,
                   const std::vector<int>& interface_tags, const std::vector<int>& fixed_tags,
                   const Teuchos::ParameterList& solver);
  FluidParticipant(const FluidParticipant&) = delete;  // the smoother reads this object's data
  FluidParticipant& operator=(const FluidParticipant&) = delete;

  void begin_step(long n, double t, double dt) override;
  void redo_step() override;
  void set_interface_motion(const InterfaceVector& x) override;
  void solve() override;
  void interface_load(InterfaceLoad& load) const override;
  const ParticipantReport& report() const override { return report_; }

  /// Holds the local vertices `vertices` at rest where they stand (a closed valve's rigid
  /// plug): from the next step on their velocity is zero (no-slip) and the mesh motion leaves
  /// them in place. The flow there is stopped at once (U = 0 at them), so that the step's mean
  /// velocity Ū and its end value U^n are both zero. An empty list releases them.
  void hold_at_rest(const std::vector<int>& vertices);

  /// The steady coupling (time.steady): solve() is the steady Navier–Stokes solve on the mesh
  /// the interface's displacement gives, with the mesh and the interface at rest (M = 0), and a
  /// redone step starts it from the last solution rather than from the step's start.
  void set_steady(bool steady) { steady_ = steady; }

  /// The quality smoother after the linear one (paper §3.5.2, as the unified continuum's):
  /// once the fluid's worst cell falls below `threshold` times its quality as built, `steps`
  /// pseudo-steps, the interface and the `fixed` facets held. The linear move then starts from
  /// the step's initial mesh rather than the reference, so that the corrections stay.
  void smooth_quality(double threshold, int steps, const std::vector<int>& fixed);

 private:
  /// The held vertices back at their positions, at rest.
  void hold_in_place();

  fluid::NavierStokes* fluid_;
  Mesh* mesh_;
  const InterfaceMap* interface_;
  std::vector<double> interface_displacement_;  ///< by vertex, Mesh::x layout; set at interface vertices
  fluid::LinearSmoother smoother_;
  std::unique_ptr<fluid::QualitySmoother> quality_smoother_;  ///< smooth_quality, or null
  double quality_floor_ = 0.0;                                ///< threshold x the quality as built
  int quality_steps_ = 0;
  std::vector<int> interface_tags_;
  std::vector<int> quality_fixed_;     ///< the facets the quality smoother holds: fixed and interface
  std::vector<double> x_old_;          ///< the mesh at t^{n-1}
  std::vector<int> held_;              ///< vertices held at rest (hold_at_rest)
  std::vector<double> held_position_;  ///< their positions, dim per vertex
  la::Vector u_old_;                   ///< (U, P) at t^{n-1}
  long step_ = 0;
  double t_ = 0.0, dt_ = 0.0;
  bool steady_ = false;
  ParticipantReport report_;
};

}  // namespace fsilab::coupling
