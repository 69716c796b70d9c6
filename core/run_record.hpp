#pragma once
/// What a run leaves behind for the benchmark tools: `summary.json` (DESIGN §5: case, settings,
/// mesh, iterations, cost, quantities, status) and `history.csv` (one row per step).
///
/// summary.json is written at the start with status "failed" and reason "did not finish", and
/// replaced (write to a temporary file, then rename) when the run ends, so a killed or crashed
/// run never leaves a half-written file, nor the summary of an earlier run in the same place.
/// A run resumed in the directory of the run it continues keeps that run's history rows up to
/// the checkpoint's step, so that history.csv covers the whole run.
/// Only rank 0 writes; the cost figures are reduced over the ranks in finish().

#include <mpi.h>

#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace fsilab {

enum class RunStatus { completed, diverged, failed, interrupted };
std::string to_string(RunStatus status);

/// Thrown by a solver when its iteration diverges (residual growth, NaN, iteration cap): a
/// result of the testbed, recorded with status "diverged", not a crash. Throw it on every rank.
class Diverged : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Iterations spent in one step.
struct StepIterations {
  long nonlinear = 0;
  long linear = 0;
  long coupling = 0;
};

/// One row of history.csv.
struct StepReport {
  long step = 0;
  double time = 0.0;
  StepIterations iterations;
  /// Further columns, in order (quantities of interest, residuals, mesh quality, ...).
  std::vector<std::pair<std::string, double>> values;
};

/// history.csv read back (the inverse of RunRecord::end_step): each column by its header name,
/// one value per row, NaN for a cell a row left empty. Throws std::runtime_error naming the
/// file when it cannot be read or a cell is not a number.
std::map<std::string, std::vector<double>> read_history(const std::filesystem::path& file);

class RunRecord {
 public:
  /// Starts the clocks and (rank 0) creates `directory` and the provisional summary.json.
  RunRecord(MPI_Comm comm, std::filesystem::path directory);
  /// A record still open here (an exception escaped past every handler) is written as failed.
  ~RunRecord();
  RunRecord(const RunRecord&) = delete;
  RunRecord& operator=(const RunRecord&) = delete;

  /// What ran: the case name, its strategy and the resolved settings (the whole case).
  void set_case(std::string name, std::string strategy, nlohmann::json settings);
  /// Global sizes: cells, vertices and degrees of freedom per field ("u": 1089).
  void set_mesh(long long cells, long long vertices, std::map<std::string, long long> dofs);
  /// A quantity of interest: {"value": ...} or {"mean", "amplitude", "frequency"}, each with
  /// optional "reference" and "error" objects (DESIGN §5).
  void set_quantity(const std::string& name, nlohmann::json quantity);

  /// Wall time of a phase, added to cost.phases[name] when the timer goes out of scope:
  ///   { auto t = record.phase("assembly"); assemble(...); }
  class PhaseTimer {
   public:
    PhaseTimer(RunRecord& record, std::string name);
    ~PhaseTimer();
    PhaseTimer(PhaseTimer&& other) noexcept;
    PhaseTimer(const PhaseTimer&) = delete;
    PhaseTimer& operator=(const PhaseTimer&) = delete;
    PhaseTimer& operator=(PhaseTimer&&) = delete;

   private:
    RunRecord* record_;
    std::string name_;
    std::chrono::steady_clock::time_point start_;
  };
  [[nodiscard]] PhaseTimer phase(std::string name) { return PhaseTimer(*this, std::move(name)); }
  /// Adds time measured elsewhere (inside a solver that times its own parts) to a phase.
  void add_phase_seconds(const std::string& name, double seconds);

  /// Appends a row to history.csv (flushed at once) and counts the step's iterations. The
  /// columns are fixed by the first row: a later row may leave a value out (empty cell) but
  /// may not add a column (std::logic_error).
  void end_step(const StepReport& report);

  /// What a checkpoint keeps of the record, so that a run resumed from it reports the whole
  /// run: steps, iteration counters and cost so far (CPU summed over the ranks, wall time the
  /// slowest rank's, the phases). The same value on every rank. Collective.
  nlohmann::json carried() const;
  /// A run resumed after `step` from a checkpoint whose carried() is `earlier`. Null: a
  /// checkpoint written before records were carried; the summary then says that its steps,
  /// iterations and cost are this process's only ("resumed": {"whole_run": false}).
  void resume(long step, const nlohmann::json& earlier);

  /// How an interrupted run goes on: the checkpoint and the command that resumes it
  /// (summary.json "resume"; null for a run that was not interrupted).
  void set_resume(const std::string& checkpoint, const std::string& command) {
    resume_ = {{"checkpoint", checkpoint}, {"command", command}};
  }

  /// After a divergence: the last accepted step and where its state was kept (summary.json
  /// "last_good": step, time, checkpoint or null, and an error where writing it failed).
  void set_last_good(nlohmann::json last_good) { last_good_ = std::move(last_good); }

  /// Ends the run: reduces the cost figures over the ranks and writes summary.json.
  /// Collective: call it on every rank. A summary that cannot be written (a full disk) throws
  /// std::runtime_error naming the file on every rank; the one there before stays.
  void finish(RunStatus status, const std::string& reason = "");
  /// Ends the run as failed without any communication, for the error path, where the other
  /// ranks may not be able to take part. The cost figures are this rank's own. Throws as
  /// finish() does, on rank 0 only.
  void fail(const std::string& reason);

  bool finished() const { return finished_; }
  /// The status finish() or fail() recorded (meaningful once finished()).
  RunStatus status() const { return status_; }
  const std::filesystem::path& directory() const { return directory_; }
  MPI_Comm comm() const { return comm_; }
  int rank() const { return rank_; }
  /// The summary as it would be written now (rank-local cost figures).
  nlohmann::json summary(RunStatus status, const std::string& reason) const;

 private:
  struct Phase {
    double wall_seconds = 0.0;
    long calls = 0;
  };
  struct Counter {
    long total = 0;
    long max = 0;
    void add(long n);
  };
  struct Cost {
    double wall_seconds, cpu_seconds, peak_rss_mb;
    std::map<std::string, Phase> phases;
  };

  Cost local_cost() const;
  Cost reduced_cost() const;
  Cost with_earlier(Cost cost) const;  ///< the cost so far, the earlier processes' included
  nlohmann::json make_summary(RunStatus status, const std::string& reason, const Cost& cost) const;
  void write_summary(const nlohmann::json& summary) const;
  void write_history_row(const StepReport& report);
  /// Appends `text` (`what`: "the row of step 12") to history.csv and flushes it; throws
  /// std::runtime_error naming the file and the cause when it cannot.
  void append_to_history(const std::string& text, const std::string& what);
  /// The rows of an earlier history.csv in this directory up to `step`, which a resumed run's
  /// history begins with (rank 0).
  void keep_earlier_rows(long step);

  MPI_Comm comm_;
  int rank_ = 0, size_ = 1;
  std::filesystem::path directory_;
  std::chrono::steady_clock::time_point start_;
  double cpu_start_ = 0.0;
  std::string started_;  ///< UTC date and time of the start
  bool finished_ = false;
  RunStatus status_ = RunStatus::failed;

  std::string case_name_, strategy_;
  nlohmann::json settings_;
  nlohmann::json mesh_;
  nlohmann::json quantities_ = nlohmann::json::object();
  std::map<std::string, Phase> phases_;
  long steps_ = 0;
  Counter nonlinear_, linear_, coupling_;
  Cost earlier_{0.0, 0.0, 0.0, {}};  ///< what the processes before a restart spent
  long resumed_after_ = -1;          ///< the checkpoint's step, -1: not resumed
  bool whole_run_ = true;            ///< the counters and cost cover the steps before it too
  nlohmann::json resume_;            ///< set_resume's, null unless interrupted
  nlohmann::json last_good_;         ///< set_last_good's, null unless diverged

  std::FILE* history_ = nullptr;
  long history_bytes_ = 0;  ///< written to history.csv so far, every row complete
  std::vector<std::string> columns_;                               ///< the extra columns, fixed by the first row
  std::pair<std::string, std::vector<std::string>> earlier_rows_;  ///< header and rows resumed
};

}  // namespace fsilab
