#include "core/time_loop.hpp"

#include "core/case_identity.hpp"
#include "core/checkpoint_cadence.hpp"
#include "core/interrupt.hpp"
#include "core/lone_failure.hpp"
#include "core/progress.hpp"
#include "core/quantity.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <iostream>

namespace fsilab {

using nlohmann::json;

json TimeStepper::quantity(const std::string&, const std::vector<double>& t, const std::vector<double>& y,
                           const json& reference) const {
  return series_quantity(t, y, reference);
}

TimeLoopSettings time_loop_settings(const json& case_settings, const std::string& section) {
  const json& time = case_settings.at("time");
  const json& s = case_settings.at(section);
  TimeLoopSettings loop;
  loop.dt = time.at("dt");
  loop.end_time = time.at("end");
  loop.max_steps = time.value("steps", 0L);
  // A steady solve is one step over the whole window: the steppers drop the time derivative,
  // and the loop's start, checkpoint, history and summary stay those of any run.
  if (time.value("steady", false)) {
    if (!(loop.end_time > 0.0))
      throw std::runtime_error("time.steady: time.end must be > 0, the time whose boundary data the steady state has");
    loop.dt = loop.end_time;
  }
  loop.checkpoint_interval = s.at("checkpoint_interval");
  loop.checkpoint_minutes = case_settings.at("output").at("checkpoint_minutes");
  loop.identity = case_identity(case_settings);
  if (s.contains("restart")) loop.restart = s.at("restart");
  loop.restart_new_dt = s.at("restart_new_dt");
  loop.section = section;
  const json& coupling = case_settings.at("coupling");
  loop.reference = coupling.value("reference", json::object());
  loop.reference_source = coupling.value("reference_source", "");
  return loop;
}

namespace {

/// The series the loop keeps of each quantity, in the order they were first recorded.
struct Series {
  std::vector<double> times;
  std::vector<std::pair<std::string, std::vector<double>>> values;

  void add(double t, const StepQuantities& quantities) {
    times.push_back(t);
    std::size_t k = 0;
    for (const auto& [name, v] : quantities) {
      if (k == values.size()) values.push_back({name, {}});
      values[k++].second.push_back(v);
    }
  }
};

/// The loop's position: step n ends at t0 + (n - n0) dt, where (n0, t0) is (0, 0), or the
/// checkpoint's when the run goes on from one with another time step.
struct Clock {
  long n0 = 0, first = 1, last = 0;
  double t0 = 0.0, dt = 0.0;
  double time_of(long n) const { return t0 + static_cast<double>(n - n0) * dt; }
};

class Loop {
 public:
  Loop(TimeStepper& stepper, const TimeLoopSettings& settings, RunRecord& record)
      : stepper_(stepper), settings_(settings), record_(record) {
    clock_.dt = settings.dt;
  }

  void run() {
    if (!settings_.restart.empty()) resume();
    clock_.last = clock_.n0 + std::lround((settings_.end_time - clock_.t0) / settings_.dt);
    if (settings_.max_steps > 0) clock_.last = std::min(clock_.last, settings_.max_steps);
    if (clock_.first > clock_.last + 1)
      throw std::runtime_error(
          fmt::format("{}.restart: {} is at step {} (t = {}), past this case's end at step {} (t = {}): raise time.end",
                      settings_.section, settings_.restart, clock_.first - 1, clock_.time_of(clock_.first - 1),
                      clock_.last, clock_.time_of(clock_.last)));
    Progress progress(record_.comm(), settings_.end_time, clock_.last);
    progress.resumed_from(clock_.first - 1, clock_.time_of(clock_.first - 1));
    const InterruptHandlers handlers;
    CheckpointCadence cadence(settings_.checkpoint_interval, settings_.checkpoint_minutes, record_.comm());
    bool written = false;  // a checkpoint of the last step taken
    for (long n = clock_.first; n <= clock_.last; ++n) {
      const StepReport row = step(n);
      progress.update(row);
      written = n < clock_.last && cadence.due(n);  // the last step's is written below in any case
      if (written) write_checkpoint(n), cadence.written();
      if (const int signal = agreed_interrupt(record_.comm())) {
        if (!written) write_checkpoint(n);
        throw Interrupted(signal, n, clock_.time_of(n), checkpoint_path(), settings_.section + ".restart");
      }
    }
    write_checkpoint(clock_.last);
    summarize();
  }

 private:
  void resume() {
    refuse_another_case();
    const ResumedState r = stepper_.read_checkpoint(settings_.restart, settings_.dt, settings_.restart_new_dt);
    if (r.new_dt) {
      clock_.n0 = r.state.step;
      clock_.t0 = r.state.time;
    }
    clock_.first = r.state.step + 1;
    stepper_.restore_totals(r.run.at("totals"));
    series_.times = r.run.at("times").get<std::vector<double>>();
    series_.values = r.run.at("series").get<decltype(series_.values)>();
    record_.resume(r.state.step, r.run.value("record", json()));
    if (record_.rank() == 0)
      std::cout << fmt::format("  resumed from {} at step {} (t = {}){}\n", settings_.restart, r.state.step,
                               r.state.time, r.note);
  }

  /// Before any state is touched: the checkpoint's case must be this one (its metadata is
  /// rank 0's, the same on every rank, so every rank decides alike).
  void refuse_another_case() const {
    const std::string key = settings_.section + ".restart";
    CheckpointState state;
    try {
      state = read_checkpoint_state(settings_.restart, record_.comm());
    } catch (const std::runtime_error& e) {
      throw std::runtime_error(fmt::format("{}: {}", key, e.what()));
    }
    const json& run = state.metadata.value("run", json::object());
    if (!run.contains("case"))
      throw std::runtime_error(
          fmt::format("{}: {} carries no case identity (not written by this time loop); "
                      "it cannot be checked against this case, so it is not resumed",
                      key, settings_.restart));
    // The written identity passes through case_identity again, so that a key freed since
    // (one that moves nothing) does not refuse an older checkpoint.
    if (const std::string d = identity_differences(case_identity(run.at("case")), settings_.identity); !d.empty())
      throw std::runtime_error(fmt::format("{}: {} was written for another case: {}", key, settings_.restart, d));
  }

  StepReport step(long n) {
    const double t = clock_.time_of(n);
    StepReport row;
    row.step = n;
    row.time = t;
    StepQuantities quantities;
    try {
      stepper_.advance(n, t, settings_.dt, row, quantities);
    } catch (const Diverged& e) {
      const std::string cause = fmt::format("step {} (t = {}): {}", n, t, e.what());
      keep_last_good(n - 1);
      throw Diverged(cause);
    } catch (const std::exception& e) {
      agree_on_failure_or_abort(e, n, t, record_.comm());
      throw;
    }
    series_.add(t, quantities);
    row.values.insert(row.values.begin(), quantities.begin(), quantities.end());
    record_.end_step(row);
    stepper_.after_step(n, t);
    return row;
  }

  std::string checkpoint_path() const { return (record_.directory() / "checkpoint.h5").string(); }

  /// After step n + 1 diverged: step n's fields and checkpoint, and where they are in the
  /// summary. A failure to write them is recorded there too; the divergence stays the cause.
  void keep_last_good(long n) {
    json last_good = {{"step", n}, {"time", clock_.time_of(n)}, {"checkpoint", nullptr}};
    try {
      if (stepper_.on_diverged(clock_.time_of(n))) {
        write_checkpoint(n);
        last_good["checkpoint"] = checkpoint_path();
        last_good["resume"] =
            fmt::format("--set {}.restart={} (with another step: --dt K --set {}.restart_new_dt=true)",
                        settings_.section, checkpoint_path(), settings_.section);
      }
    } catch (const std::exception& e) {
      last_good["error"] = e.what();
    }
    if (record_.rank() == 0) {
      std::string where = last_good.contains("error") ? ": not written, " + last_good["error"].get<std::string>()
                          : last_good["checkpoint"].is_null() ? ""
                                                              : ": its checkpoint is " + checkpoint_path();
      std::cout << fmt::format("  last good step {} (t = {}){}\n", n, clock_.time_of(n), where);
    }
    record_.set_last_good(std::move(last_good));
  }

  void write_checkpoint(long n) {
    auto timer = record_.phase("checkpoint");
    const json run = {{"dt", settings_.dt},
                      {"case", settings_.identity},
                      {"totals", stepper_.totals()},
                      {"times", series_.times},
                      {"series", series_.values},
                      {"record", record_.carried()}};  // so that a resumed run's summary covers the whole run
    stepper_.write_checkpoint(checkpoint_path(), n, clock_.time_of(n), run);
  }

  void summarize() {
    for (const auto& [name, y] : series_.values) {
      json q = stepper_.quantity(name, series_.times, y, settings_.reference.value(name, json()));
      if (q.contains("reference") && !settings_.reference_source.empty())
        q["reference"]["source"] = settings_.reference_source;
      record_.set_quantity(name, q);
    }
    const long steps = clock_.last;
    stepper_.finish(record_, steps);
    if (record_.rank() == 0) {
      std::string line;
      for (const auto& [name, y] : series_.values) line += fmt::format("  {} {:.6e}", name, y.back());
      std::cout << line << "\n";
    }
  }

  TimeStepper& stepper_;
  const TimeLoopSettings& settings_;
  RunRecord& record_;
  Clock clock_;
  Series series_;
};

}  // namespace

void run_time_loop(TimeStepper& stepper, const TimeLoopSettings& settings, RunRecord& record) {
  Loop(stepper, settings, record).run();
}

}  // namespace fsilab
