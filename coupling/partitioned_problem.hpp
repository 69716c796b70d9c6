#pragma once
/// The objects of a partitioned Dirichlet–Neumann run, built from a case (partitioned_fsi.hpp):
/// the case's one conforming mesh split into its fluid and solid regions, the Navier–Stokes
/// solver and the elastic solid on them, the interface map between them, the two participants,
/// and the coupling scheme with its convergence criteria and predictor. The interface is the
/// union of the facet groups coupling.interface names (a valve's leaflets: one moving
/// boundary; each group keeps its own tag, so the valve can still tell the leaflets apart). Everything refers to
/// everything else by address, so the problem is built in place and never moves.

#include "core/case_file.hpp"
#include "core/linear_solver.hpp"
#include "core/probe.hpp"
#include "core/run_record.hpp"
#include "coupling/fluid_participant.hpp"
#include "coupling/interface_map.hpp"
#include "coupling/predictor.hpp"
#include "coupling/solid_participant.hpp"
#include "fixed_point/acceleration.hpp"
#include "fixed_point/convergence.hpp"
#include "fluid/fluid_parameters.hpp"
#include "fluid/navier_stokes.hpp"
#include "solid/coupling_interface.hpp"
#include "solid/solid_case.hpp"
#include "solid/solid_operator.hpp"

#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace fsilab::coupling {

struct PartitionedProblem {
  /// Collective; the mesh phase and the global sizes go to `record`. Throws std::runtime_error
  /// for a case the partitioned solver cannot run (strategy unified, a static solid).
  PartitionedProblem(const nlohmann::json& settings, RunRecord& record);
  PartitionedProblem(const PartitionedProblem&) = delete;
  PartitionedProblem& operator=(const PartitionedProblem&) = delete;

  std::string strategy;
  Mesh fluid_mesh, solid_mesh;
  fluid::FluidParameters fluid_parameters;
  std::unique_ptr<fluid::NavierStokes> fluid;
  std::vector<int> body;                                             ///< fluid.body's tags (drag, lift)
  std::vector<std::pair<std::string, std::vector<int>>> flow_rates;  ///< Q_<group> and its tags
  solid::SolidCase solid_case;
  std::unique_ptr<solid::SolidOperator> solid_operator;
  std::unique_ptr<LinearSolver> solid_solver;
  std::unique_ptr<solid::CouplingInterface> solid;
  std::unique_ptr<PointProbe> probe;  ///< at solid.probe, if given
  std::unique_ptr<InterfaceMap> interface;
  std::unique_ptr<FluidParticipant> flow;
  std::unique_ptr<SolidParticipant> structure;
  std::unique_ptr<fixed_point::Acceleration> scheme;
  fixed_point::ConvergenceCriteria criteria;
  std::unique_ptr<InterfacePredictor> predictor;
  bool verbose = false;  ///< coupling.verbose: the residuals of each step on the console
  nlohmann::json valve;  ///< the case's valve section (null: not a valve; partitioned_valve.hpp)
};

}  // namespace fsilab::coupling
