#pragma once
/// The objects of a partitioned run with rigid hinged leaflets (a bileaflet mechanical valve,
/// case section `hinges`): the fluid region of the case's conforming mesh with the
/// Navier–Stokes solver and its smoother, and the leaflets as one Neumann participant
/// (hinged_leaflets.hpp), coupled by the Dirichlet–Neumann map and the case's scheme.
///
/// The interface is every leaflet's facet group (hinges.leaflets) at once: the setup gives
/// them one facet tag ("leaflets") in both regions, so that the fluid participant, its
/// smoother and the interface map see one moving boundary. The solid region (the plates'
/// cells) is not solved; it gives the interface map its numbering and the leaflets their
/// moment of inertia about the hinge, I = rho_s ∫ |x - h|^2 dA over the plate's cells (exact
/// for the polygon: the edge-midpoint rule integrates quadratics on triangles), in 3D
/// I = rho_s ∫ |r⊥|^2 dV over the disc's tetrahedra with r⊥ the lever across the hinge axis
/// (exact, the second-moment formula of a tetrahedron), unless hinges.inertia gives it.
///
/// 2D or 3D from the mesh: in 2D each leaflet turns about the z line through its hinge point;
/// in 3D about the axis through hinges.points (x, y, z) along hinges.axes (solid/hinge_axis.hpp),
/// and a vertex belongs to the leaflet whose axis is nearest.
///
/// Angles: θ as the case states them (hinges.*_angle, degrees, the plate's angle from the
/// valve plane in benchmarks/geometry/bmhv_2d.geo); the mesh is drawn at hinges.mesh_angle,
/// the run starts at hinges.initial_angle (the fluid mesh moved there first).

#include "core/function_space.hpp"
#include "core/probe.hpp"
#include "core/run_record.hpp"
#include "coupling/fluid_participant.hpp"
#include "coupling/hinged_leaflets.hpp"
#include "coupling/interface_map.hpp"
#include "coupling/predictor.hpp"
#include "fixed_point/acceleration.hpp"
#include "fixed_point/convergence.hpp"
#include "fluid/fluid_parameters.hpp"
#include "fluid/navier_stokes.hpp"

#include <nlohmann/json.hpp>

#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace fsilab::coupling {

/// The hinge rules of leaflet k from the case's `hinges` section (angles in radians).
solid::HingeSettings hinge_settings_from_json(const nlohmann::json& hinges, double inertia);

struct HingedProblem {
  /// Collective; the mesh phase and the global sizes go to `record`. Throws std::runtime_error
  /// naming the key for a case it cannot run (strategy unified, a vertex nearer another hinge).
  HingedProblem(const nlohmann::json& settings, RunRecord& record);
  HingedProblem(const HingedProblem&) = delete;
  HingedProblem& operator=(const HingedProblem&) = delete;

  std::string strategy;
  std::vector<std::string> leaflet_names;  ///< hinges.leaflets
  Mesh fluid_mesh, solid_mesh;
  fluid::FluidParameters fluid_parameters;
  std::unique_ptr<fluid::NavierStokes> fluid;
  std::vector<std::pair<std::string, std::vector<int>>> flow_rates;  ///< Q_<group> and its tags
  std::unique_ptr<FunctionSpace> solid_space;                        ///< P1 on the plates: the map's numbering
  std::unique_ptr<InterfaceMap> interface;
  std::unique_ptr<FluidParticipant> flow;
  std::unique_ptr<HingedLeaflets> leaflets;
  std::vector<double> inertia;  ///< per leaflet [kg m^2 / m in 2D, kg m^2 in 3D]
  /// Pressure probes across the channel (along y, at z = 0 in 3D) on the lines x =
  /// hinges.pressure_lines[0] (upstream) and [1] (downstream): their means give the
  /// transvalvular pressure drop.
  std::vector<std::unique_ptr<PointProbe>> upstream, downstream;
  std::unique_ptr<fixed_point::Acceleration> scheme;
  fixed_point::ConvergenceCriteria criteria;
  std::unique_ptr<InterfacePredictor> predictor;
  bool verbose = false;
  bool reset_at_stops = false;  ///< hinges.reset_coupling_at_stops
};

}  // namespace fsilab::coupling
