#pragma once
/// The partitioned run with rigid hinged leaflets (hinged_problem.hpp) as a time stepper
/// (core/time_loop.hpp), and its entry point.
///
/// One step: the predictor's first iterate, the scheme's solve_step over the Dirichlet–Neumann
/// map (the flow, then the leaflets), the step's row. The row: per leaflet <name>_angle [deg,
/// from the valve plane], <name>_rate [deg/s], <name>_lock (-1 closed stop, 0 free, +1 open
/// stop) and <name>_moment (the fluid's moment about the hinge at the step's end, positive
/// opening [N m/m]); Q_<group> per fluid.flow_rate group; dp, the transvalvular pressure drop
/// (the mean pressure on the upstream line minus that on the downstream line,
/// hinges.pressure_lines); then min_quality (the fluid mesh's), fluid_newton,
/// coupling_residual, Aitken's last omega and the wall seconds of fluid, mesh motion, leaflets.
/// summary.json: each leaflet's lock and release events (hinge_events) and its inertia.
/// With hinges.reset_coupling_at_stops, a step in which a leaflet locks or is released ends
/// with the predictor restarted from its state and the scheme's history forgotten, as the
/// native valve's partitioned run does at a closure or a release.
///
/// Checkpoints are not written yet: a restart of this problem is refused with a message.

#include "core/case_file.hpp"
#include "core/time_loop.hpp"
#include "coupling/dirichlet_neumann.hpp"
#include "coupling/hinged_problem.hpp"

namespace fsilab::coupling {

class HingedStepper final : public TimeStepper {
 public:
  /// Starts at rest at hinges.initial_angle: the fluid mesh is moved there, and the predictor's
  /// one state is that displacement.
  HingedStepper(HingedProblem& problem, RunRecord& record);

  void advance(long n, double t, double dt, StepReport& row, StepQuantities& quantities) override;
  nlohmann::json totals() const override;
  void restore_totals(const nlohmann::json& totals) override;
  void write_checkpoint(const std::string& path, long step, double time, const nlohmann::json& run) override;
  ResumedState read_checkpoint(const std::string& path, double dt, bool new_dt_allowed) override;
  nlohmann::json quantity(const std::string& name, const std::vector<double>& t, const std::vector<double>& y,
                          const nlohmann::json& reference) const override;
  void finish(RunRecord& record, long steps) override;

 private:
  void measure(StepQuantities& quantities);
  double mean_pressure(const std::vector<std::unique_ptr<PointProbe>>& line);
  /// Whether a leaflet's stop changed since the last call (a lock or a release in the step).
  bool stops_changed();

  HingedProblem* problem_;
  RunRecord* record_;
  DirichletNeumann coupling_;
  la::Vector ghosted_;  ///< (U, P) with ghosts, for the probes
  long total_coupling_ = 0, max_coupling_ = 0, total_fluid_ = 0;
  std::vector<solid::Stop> stops_;  ///< each leaflet's stop at the end of the last step
};

/// The "fsi" problem of a case with a `hinges` section under a coupling scheme.
void run_hinged_fsi(const CaseFile& case_file, RunRecord& record);

}  // namespace fsilab::coupling
