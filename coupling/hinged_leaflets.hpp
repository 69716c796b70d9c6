#pragma once
/// Several rigid leaflets on their hinges (a bileaflet mechanical valve) as one Neumann
/// participant (participant.hpp): each interface entry belongs to one leaflet, each leaflet is
/// a RigidLeafletParticipant on its own entries, and the composite splits the load among them
/// and assembles their motions into the one interface vector the coupling iterates on. The
/// leaflets do not interact except through the flow.
///
/// Which leaflet an interface vertex belongs to: the nearest hinge (axis, in 3D), in the reference
/// configuration — the plates of a valve each lie next to their own hinge (checked by the
/// setup, hinged_problem.cpp), and a geometric rule gives the same answer on any partition.
/// The load follows the plate (RigidLeafletGeometry::follower_load): the flow's pressure and
/// shear act on the plate as it stands, so the moment of a step is that of the forces about the
/// hinge axis in the configuration the flow computed them in, the fluid mesh's current one — at
/// convergence the step's end, where the moment balance I θ'' = M closes. (Forces held fixed in
/// space while the lever turns would add −sin φ Σ r·F, and the pressure on the plate's ends,
/// along its lever, makes that term large.)
/// Report phase: "leaflet" (the ODE solves of all leaflets).

#include "core/mesh.hpp"
#include "coupling/rigid_leaflet_participant.hpp"

#include <memory>
#include <vector>

namespace fsilab::coupling {

/// One leaflet of the valve: its hinge rules, its geometry (RigidLeafletGeometry's point lists
/// are its own entries'), where its entries sit in the composite's vectors, and its start.
struct LeafletPart {
  solid::HingeSettings settings;
  RigidLeafletGeometry geometry;
  std::vector<int> motion_vertices;  ///< slots (vertex index) in the interface vector
  std::vector<int> load_vertices;    ///< slots (vertex index) in the interface load
  double angle0 = 0.0;
};

class HingedLeaflets final : public Participant {
 public:
  /// Every slot of the motion and the load must belong to exactly one leaflet; throws
  /// std::invalid_argument otherwise (`motion_slots`, `load_slots`: this rank's vertex counts).
  /// `fluid`, `load_vertices`: the flow's mesh and its vertex of each load slot, whose current
  /// positions are the follower load's points.
  HingedLeaflets(MPI_Comm comm, std::vector<LeafletPart> parts, int motion_slots, const Mesh& fluid,
                 std::vector<int> load_vertices, double t0 = 0.0);

  void begin_step(long n, double t, double dt) override;
  void redo_step() override;
  void set_interface_load(const InterfaceLoad& load) override;
  void solve() override;
  void interface_motion(InterfaceVector& x) const override;
  const ParticipantReport& report() const override { return report_; }

  int size() const { return static_cast<int>(leaflets_.size()); }
  const RigidLeafletParticipant& leaflet(int k) const { return *leaflets_[k]; }

 private:
  MPI_Comm comm_;
  std::vector<LeafletPart> parts_;
  std::vector<std::unique_ptr<RigidLeafletParticipant>> leaflets_;
  int motion_slots_ = 0, load_slots_ = 0;
  const Mesh* fluid_;
  std::vector<int> load_vertices_;
  ParticipantReport report_;
};

}  // namespace fsilab::coupling
