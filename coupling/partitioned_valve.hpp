#pragma once
/// A valve under the partitioned strategies (issue 19 C, E): each step's valve quantities,
/// with the unified run's names and meaning (unified/valve_monitor.hpp), and the closed state.
///
/// Quantities, after the step's coupling has converged:
///  * d_min: the smallest distance between the leaflets' facet vertices at their current
///    positions, from the solid (X + u);
///  * contact: 1 while the valve is closed, else 0;
///  * opening_area: the current length of the closing segment in the fluid mesh, 0 while closed;
///  * flow_rate: the flow through the inflow boundaries, inflow positive;
///  * pressure_drop: the mean pressure on valve.upstream minus that on valve.downstream;
///  * von_mises_<k>: the largest von Mises stress (paper eq. 16) of leaflet k's solid cells that
///    touch its wet boundary, from the solid's law (SolidOperator::cell_von_mises).
///
/// The closed state (paper §3.6, as far as a partitioned model can have it): when d_min falls
/// below valve.contact_threshold, the fluid cells touching the closing segment on its upstream
/// side (valve.under) are held rigid — their vertices at rest, the mesh fixed there: a no-slip
/// plug — and the solid holds the interface vertices that the plug touches (the leaflets'
/// tips) where they stand, so that both sides of the interface agree on the plug's edge. They
/// are released at the start of the next cycle (valve.cycle), and the contact is armed again
/// once d_min exceeds twice the threshold, as in the unified model.
///
/// valve.start_stress (paper §4.1.3) is the unified solver's starting configuration and is not
/// applied here: a partitioned run starts from the leaflets as built (say so on the console),
/// so that a comparison with the unified run sets valve.start_stress=0 there.
///
/// What differs from the unified model: there the closed cells become an elastic solid (the
/// contact-closed phase), stress-free at the switch and moving with the leaflets, so the
/// closed valve bulges as one body under the pressure jump; here the fluid cannot carry a
/// solid phase and the solid mesh has no cells in the orifice, so the plug is rigid and the
/// leaflet tips are pinned to it while the rest of each leaflet moves freely. Tip motion while
/// closed (the coapted tips sliding or bulging together) is therefore absent, and the pressure
/// jump across the closed orifice is carried by the plug itself (a Dirichlet region, and the
/// pinned tips' reactions), not passed into the leaflets as the closed cells' stress is there.

#include "core/time_loop.hpp"
#include "coupling/partitioned_problem.hpp"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace fsilab::coupling {

class PartitionedValve {
 public:
  /// `valve`: the case's valve section; `inlet`: the inflow's facet groups. Collective.
  PartitionedValve(PartitionedProblem& problem, const nlohmann::json& valve, const std::vector<std::string>& inlet);

  /// After the step that ended at t converged: closes or releases the valve and adds the
  /// step's quantities. Collective.
  void after_step(double t, StepQuantities& quantities);

  bool closed() const { return closed_; }
  double minimal_distance() const { return d_min_; }
  /// The plug: this rank's fluid cells under the closing segment, and their vertices (local,
  /// owned and ghost, of the plug cells of every rank).
  const std::vector<int>& plug_cells() const { return plug_cells_; }
  const std::vector<int>& plug_vertices() const { return plug_vertices_; }
  long long num_plug_cells() const { return num_plug_cells_; }

  /// Contact events (time, closed/released, d_min) so far.
  const nlohmann::json& events() const { return events_; }
  /// The switch for a checkpoint (closed, armed, its cycle, the events), and back: a closed
  /// valve is held again where the restored state stands.
  nlohmann::json state() const;
  void restore(const nlohmann::json& state);

 private:
  double leaflets_distance();
  double von_mises_max(const std::vector<double>& tau, const std::vector<char>& cells) const;
  void hold(bool closed);

  PartitionedProblem* problem_;
  std::vector<std::vector<int>> leaflet_vertices_;  ///< per leaflet, local solid vertices on its facets
  std::vector<std::vector<char>> leaflet_cells_;    ///< per leaflet, per local solid cell: at its surface
  std::vector<int> closing_, inlet_, upstream_, downstream_;
  std::vector<int> plug_cells_, plug_vertices_;
  std::vector<int> held_nodes_;  ///< owned solid nodes where the plug meets the leaflets
  long long num_plug_cells_ = 0;
  bool contact_ = true, closed_ = false, armed_ = true;
  long closed_cycle_ = -1;
  double threshold_ = 0.0, cycle_ = 0.0, d_min_ = 0.0;
  la::Vector solid_ghosted_, fluid_ghosted_;
  nlohmann::json events_ = nlohmann::json::array();
};

}  // namespace fsilab::coupling
