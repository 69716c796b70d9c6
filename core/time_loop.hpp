#pragma once
/// The one time loop every strategy runs under (DESIGN §2): the unified continuum and the
/// partitioned Dirichlet–Neumann driver each implement TimeStepper — advance one step and
/// say what it cost — and run_time_loop does the rest, the same way for both:
///  * start at rest, or resume a checkpoint (with the same step, or another one when the case
///    allows it: step n then ends at t0 + (n - n0) dt from the checkpoint's (n0, t0)), after
///    checking that the checkpoint is this case's (core/case_identity.hpp);
///  * per step: the stepper's advance, the history row (its quantities first, then its
///    diagnostics), the series of each quantity, progress with ETA, the checkpoint cadence
///    (every so many steps and every so many wall-clock minutes, core/checkpoint_cadence.hpp);
///  * SIGINT and SIGTERM (core/interrupt.hpp): the step under way is finished, a checkpoint
///    of it written, and Interrupted thrown, which the command line turns into the status
///    `interrupted`, the command that resumes, and exit 128 + signal;
///  * at the end: a last checkpoint, and each quantity's statistics against its reference;
///  * a step that diverges: the last accepted step's fields and a checkpoint of it (where the
///    stepper can put its state back, TimeStepper::on_diverged), named in summary.json
///    "last_good" beside the status and the cause, for the post-mortem or a resume with
///    another time step.
/// What a checkpoint carries for the loop is the metadata object `run` — the series, the
/// stepper's totals, the record's counters — which the stepper stores beside its own state
/// and hands back on resume, so that the resumed run's summary covers the whole run.

#include "core/checkpoint.hpp"
#include "core/run_record.hpp"

#include <nlohmann/json.hpp>

#include <string>
#include <utility>
#include <vector>

namespace fsilab {

/// The values of a step that are kept as series (ux_A, drag, ...), in the order they are
/// first recorded; they open the history row, before the stepper's diagnostic columns.
using StepQuantities = std::vector<std::pair<std::string, double>>;

/// A checkpoint read back by a stepper: the state is in place, `run` is what the loop had
/// stored, `new_dt` says the checkpoint's step differs from the case's (allowed only when the
/// case asked for it; the stepper refuses it otherwise, naming the key).
struct ResumedState {
  CheckpointState state;
  nlohmann::json run;
  bool new_dt = false;
  std::string note;  ///< for the "resumed from" line (", dt 0.002 -> 0.001")
};

class TimeStepper {
 public:
  virtual ~TimeStepper() = default;

  /// Advances from t - dt to t (step n): fills the row's iterations and diagnostic values and
  /// the step's quantities. Throws Diverged (on every rank) when the step fails.
  virtual void advance(long n, double t, double dt, StepReport& row, StepQuantities& quantities) = 0;
  /// After the row of step n is recorded: field output at its interval, and the like.
  virtual void after_step(long /*n*/, double /*t*/) {}
  /// After a step diverged: puts the state back to the last accepted step's (at t) and writes
  /// its fields where the stepper writes fields, for the post-mortem. Returns whether the state
  /// is that step's, so that a checkpoint of it may be written (collective).
  virtual bool on_diverged(double /*t*/) { return false; }

  /// Counters the stepper sums over the run, carried through checkpoints.
  virtual nlohmann::json totals() const = 0;
  virtual void restore_totals(const nlohmann::json& totals) = 0;

  /// Writes the state of step `step` at `time` and the loop's `run` metadata (collective).
  virtual void write_checkpoint(const std::string& path, long step, double time, const nlohmann::json& run) = 0;
  /// Restores a checkpoint written by write_checkpoint (collective); refuses another case's,
  /// and another time step unless `new_dt_allowed`, with a message naming file and key.
  virtual ResumedState read_checkpoint(const std::string& path, double dt, bool new_dt_allowed) = 0;

  /// The summary entry of one quantity's series: by default its statistics against its
  /// reference (core/quantity.hpp series_quantity).
  virtual nlohmann::json quantity(const std::string& name, const std::vector<double>& t, const std::vector<double>& y,
                                  const nlohmann::json& reference) const;
  /// After the last step: the stepper's own summary entries and closing line (collective).
  virtual void finish(RunRecord& record, long steps) = 0;
};

struct TimeLoopSettings {
  double dt = 0.0, end_time = 0.0;
  long max_steps = 0;               ///< 0: none
  int checkpoint_interval = 0;      ///< steps; 0: none besides the end, a signal and the wall clock
  double checkpoint_minutes = 0.0;  ///< wall-clock minutes between checkpoints; 0: none
  /// The case's identity (core/case_identity.hpp), stored in every checkpoint; a restart from a
  /// checkpoint whose identity differs is refused, naming the keys.
  nlohmann::json identity = nlohmann::json::object();
  std::string restart;          ///< checkpoint to resume, or empty
  bool restart_new_dt = false;  ///< the checkpoint may have another time step
  std::string section;          ///< "unified" or "coupling": where the keys above live, for messages
  nlohmann::json reference = nlohmann::json::object();  ///< per quantity (coupling.reference)
  std::string reference_source;                         ///< added to each reference, if not empty
};

/// Runs the stepper from the start (or the checkpoint) to the end of the window. Throws
/// Diverged from a failed step (with the step and time), Interrupted on SIGINT/SIGTERM.
void run_time_loop(TimeStepper& stepper, const TimeLoopSettings& settings, RunRecord& record);

/// The loop's settings from a case: time.dt, time.end (with time.steady one step, dt = end: the
/// steppers then solve the steady state at time.end), time.max_steps, output.checkpoint_minutes,
/// the section's checkpoint_interval, restart, restart_new_dt; coupling.reference and
/// reference_source; the case's identity.
TimeLoopSettings time_loop_settings(const nlohmann::json& case_settings, const std::string& section);

}  // namespace fsilab
