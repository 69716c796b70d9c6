#pragma once
/// A rigid leaflet on its hinge as the Neumann participant (participant.hpp), around
/// solid::HingedLeaflet: its one unknown is the angle θ, its interface vertices are rigidly
/// attached to it.
///
/// Motion: the reference vertices X_i (given at the angle θ_ref) turn about the hinge axis
/// (through h along a; in 2D the z line through h) by φ = s (θ − θ_ref), s = +1 when opening
/// turns counterclockwise about a and −1 when clockwise, so the displacement is the exact
/// rotation d_i = R(φ)(X_i − h) − (X_i − h) (solid/hinge_axis.hpp).
/// Load: the moment about the axis of the nodal forces F_j at the load's vertices, taken with
/// the leaflet as it turns during the step — for forces fixed over the step,
///   M(θ) = s Σ_j a · ((R(φ) r_j) × F_j) = s (cos φ Σ a · (r_j × F_j) − sin φ Σ r⊥_j · F_j),
/// r_j = X_j − h, r⊥_j its part across the axis (in 2D a · (r × F) = r × F and r⊥ = r), so the
/// two sums (over all ranks) are all the ODE needs from the interface.
/// The step's state is the leaflet's (angle, angular velocity, stop, events); redoing the step
/// restores it, and the leaflet integrates each step afresh from it, so a redone step with the
/// same load gives the same angle to the bit.
/// Report phase: "leaflet"; iterations 0 (the ODE has no Newton iteration).

#include "coupling/participant.hpp"
#include "solid/hinge_axis.hpp"
#include "solid/hinged_leaflet.hpp"

#include <mpi.h>

#include <array>
#include <vector>

namespace fsilab::coupling {

struct RigidLeafletGeometry {
  int dim = 2;  ///< coordinates per point: 2, or 3 with the axis below
  std::array<double, 3> hinge{0, 0, 0};
  std::array<double, 3> axis{0, 0, 1};  ///< the hinge axis' unit direction (3D; z in 2D)
  double reference_angle = 0.0;  ///< θ_ref: the angle at which the reference positions are given
  int opening_sense = 1;         ///< s: +1 opening turns counterclockwise, −1 clockwise
  /// Reference positions (dim coordinates per vertex) of this rank's interface motion entries, and of its
  /// interface load entries, each in the order of its vector.
  std::vector<double> motion_points, load_points;
  /// A follower load (pressure and shear on the plate turn with it): load_points are where the
  /// flow computed the load (set_load_points, before each load), and its moment about the hinge
  /// is the same at every angle of the step, s Σ a · (r_j × F_j). Off: the forces stay fixed in space
  /// while the lever turns (above).
  bool follower_load = false;
};

class RigidLeafletParticipant final : public Participant {
 public:
  /// The leaflet starts at angle0 at t0 with no load. Throws std::invalid_argument for an
  /// opening sense other than ±1, a dim other than 2 or 3, a 3D axis that is not a unit vector,
  /// or a point list whose length is no multiple of dim (and what HingedLeaflet throws).
  RigidLeafletParticipant(MPI_Comm comm, const solid::HingeSettings& settings, RigidLeafletGeometry geometry,
                          double angle0, double angular_velocity0 = 0.0, double t0 = 0.0);
  RigidLeafletParticipant(const RigidLeafletParticipant&) = delete;  // the leaflet's moment refers to this object
  RigidLeafletParticipant& operator=(const RigidLeafletParticipant&) = delete;

  void begin_step(long n, double t, double dt) override;
  void redo_step() override;
  void set_interface_load(const InterfaceLoad& load) override;
  void solve() override;
  void interface_motion(InterfaceVector& x) const override;
  const ParticipantReport& report() const override { return report_; }

  const solid::HingedLeaflet& leaflet() const { return leaflet_; }
  const RigidLeafletGeometry& geometry() const { return geometry_; }
  /// s (cos φ Σ a·(r×F) − sin φ Σ r⊥·F) for the load last set (s Σ a·(r×F) for a follower
  /// load): the ODE's moment at angle θ.
  double moment_at(double angle) const;
  /// A follower load's points (dim coordinates per load entry), where the flow stands now.
  void set_load_points(std::vector<double> points);

 private:
  double turn(double angle) const { return geometry_.opening_sense * (angle - geometry_.reference_angle); }

  MPI_Comm comm_;
  RigidLeafletGeometry geometry_;
  solid::HingedLeaflet leaflet_;
  solid::HingedLeaflet::State saved_;
  solid::HingeAxis hinge_axis() const;

  double torque_ = 0.0, radial_ = 0.0;  ///< Σ a · (r × F) and Σ r⊥ · F over all ranks
  double t_ = 0.0;
  ParticipantReport report_;
};

}  // namespace fsilab::coupling
