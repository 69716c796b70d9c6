#pragma once
/// The partitioned Dirichlet–Neumann strategy as a time stepper (core/time_loop.hpp): one
/// step is the predictor's first iterate, the scheme's solve_step over the map H of
/// dirichlet_neumann.hpp, and the step's row.
///
/// The row: the quantities the case defines (ux_A, uy_A, in 3D uz_A, where solid.probe is
/// given; drag and lift, in 3D side_force, the z part, where fluid.body is; Q_<group> per
/// fluid.flow_rate group; and always the largest interface displacement u_interface_max with
/// the reference x of its vertex, x_interface_max; for a valve the quantities of
/// partitioned_valve.hpp), then min_quality (the fluid mesh's), fluid_newton, solid_newton,
/// coupling_residual, Aitken's last omega (for a scheme that has one), and the wall seconds of
/// fluid, solid and mesh motion.
/// A step whose coupling does not converge ends the run as diverged; on_diverged puts the
/// last accepted state back (the participants' step-start states and the scheme's carried
/// state, IQN-ILS's columns, as the step began), which the time loop checkpoints.
/// Each quantity's summary entry: a periodic reference ([mean, amplitude, frequency]: FSI2,
/// FSI3) is met by the last full period's statistics, as the unified solver reports, anything
/// else by the end value; with the extremes of the whole run beside it (a transient such as
/// the pressure wave peaks before the end).

#include "core/time_loop.hpp"
#include "coupling/dirichlet_neumann.hpp"
#include "coupling/partitioned_checkpoint.hpp"
#include "coupling/partitioned_problem.hpp"
#include "coupling/partitioned_valve.hpp"

#include <memory>

namespace fsilab::coupling {

/// What the summary sums over the whole run, carried through checkpoints.
struct RunTotals {
  long coupling = 0, max_coupling = 0, fluid = 0, solid = 0;
  long fluid_factorizations = 0;  ///< counted for the summary when the fluid reuses them
};

class PartitionedStepper final : public TimeStepper {
 public:
  /// Starts at rest: the predictor's one state is the zero interface displacement.
  PartitionedStepper(PartitionedProblem& problem, RunRecord& record);

  void advance(long n, double t, double dt, StepReport& row, StepQuantities& quantities) override;
  /// The fluid, the solid and the scheme back to the step's start: the last accepted state.
  bool on_diverged(double t) override;
  nlohmann::json totals() const override;
  void restore_totals(const nlohmann::json& totals) override;
  void write_checkpoint(const std::string& path, long step, double time, const nlohmann::json& run) override;
  ResumedState read_checkpoint(const std::string& path, double dt, bool new_dt_allowed) override;
  nlohmann::json quantity(const std::string& name, const std::vector<double>& t, const std::vector<double>& y,
                          const nlohmann::json& reference) const override;
  void finish(RunRecord& record, long steps) override;

  /// The valve's quantities and closed state; null for a case without a valve section.
  const PartitionedValve* valve() const { return valve_.get(); }

 private:
  /// The case's quantities at the end of the step, `x` the converged interface displacement.
  void measure(const InterfaceVector& x, StepQuantities& quantities);

  PartitionedProblem* problem_;
  RunRecord* record_;
  DirichletNeumann coupling_;
  PartitionedCheckpoint checkpoint_;
  la::Vector solid_ghosted_;  ///< the solid displacement with ghosts, for the probe
  RunTotals totals_;
  fixed_point::CarriedState scheme_at_step_start_;  ///< what a failed step's iterations changed
  std::unique_ptr<PartitionedValve> valve_;  ///< for a valve case
};

}  // namespace fsilab::coupling
