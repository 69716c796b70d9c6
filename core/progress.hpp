#pragma once
/// Progress of a time loop, one line on rank 0 at most every `interval` seconds (and always
/// for the first and the last step): step, simulated time / end, iterations, elapsed, ETA.
///   step 120  t 0.12 / 1 (12.0%)  iterations nonlinear 3, linear 41  elapsed 0:00:07  ETA 0:00:51

#include "core/run_record.hpp"

#include <mpi.h>

#include <chrono>
#include <iostream>
#include <string>

namespace fsilab {

class Progress {
 public:
  /// `end_time`: when the run stops in simulated time (<= 0: unknown); `max_steps`: the step
  /// cap, if any (0: none). The ETA comes from whichever is nearer to being reached.
  Progress(MPI_Comm comm, double end_time, long max_steps = 0, std::ostream& out = std::cout,
           double interval_seconds = 1.0);

  /// A restarted run: the ETA counts from `step` at `time`, where this process took over, so
  /// that its rate is not spread over steps it never ran (the percentage stays the run's).
  void resumed_from(long step, double time);

  /// Reports a finished step; prints when due.
  void update(const StepReport& report);

  /// The line update() would print for `report` after `elapsed_seconds` (for tests and logs).
  std::string line(const StepReport& report, double elapsed_seconds) const;

 private:
  double fraction_done(const StepReport& report, long step0, double time0) const;

  int rank_ = 0;
  double end_time_, start_time_ = 0.0;
  long max_steps_, start_step_ = 0;
  std::ostream& out_;
  double interval_;
  std::chrono::steady_clock::time_point start_;
  double last_print_ = -1.0;  ///< elapsed seconds at the last line (-1: none yet)
};

/// "1:02:03" from seconds.
std::string format_duration(double seconds);

}  // namespace fsilab
