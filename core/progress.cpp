#include "core/progress.hpp"

#include "core/stopwatch.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace fsilab {

std::string format_duration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "?";
  const long s = std::lround(seconds);
  return fmt::format("{}:{:02}:{:02}", s / 3600, (s / 60) % 60, s % 60);
}

Progress::Progress(MPI_Comm comm, double end_time, long max_steps, std::ostream& out, double interval_seconds)
    : end_time_(end_time),
      max_steps_(max_steps),
      out_(out),
      interval_(interval_seconds),
      start_(std::chrono::steady_clock::now()) {
  MPI_Comm_rank(comm, &rank_);
}

void Progress::resumed_from(long step, double time) {
  start_step_ = step;
  start_time_ = time;
}

// The fraction done from (step0, time0): from the start for the percentage, from where this
// process took over for the ETA, since the elapsed time covers only the steps it ran.
double Progress::fraction_done(const StepReport& report, long step0, double time0) const {
  double f = 0.0;
  if (end_time_ > time0) f = (report.time - time0) / (end_time_ - time0);
  if (max_steps_ > step0) f = std::max(f, static_cast<double>(report.step - step0) / (max_steps_ - step0));
  return std::clamp(f, 0.0, 1.0);
}

std::string Progress::line(const StepReport& report, double elapsed) const {
  std::string text = fmt::format("step {}  t {:.6g}", report.step, report.time);
  if (end_time_ > start_time_) text += fmt::format(" / {:.6g}", end_time_);
  const double f = fraction_done(report, 0, 0.0);
  if (f > 0.0) text += fmt::format(" ({:.1f}%)", 100.0 * f);
  const double mine = fraction_done(report, start_step_, start_time_);

  // Only the kinds of iteration this solver has; a Poisson solve has no coupling iterations.
  std::string iterations;
  const auto add = [&](const char* name, long n) {
    if (n > 0) iterations += fmt::format("{}{} {}", iterations.empty() ? "" : ", ", name, n);
  };
  add("coupling", report.iterations.coupling);
  add("nonlinear", report.iterations.nonlinear);
  add("linear", report.iterations.linear);
  if (!iterations.empty()) text += "  iterations " + iterations;

  text += "  elapsed " + format_duration(elapsed);
  if (mine > 0.0 && mine < 1.0) text += "  ETA " + format_duration(elapsed * (1.0 - mine) / mine);
  return text;
}

void Progress::update(const StepReport& report) {
  if (rank_ != 0) return;
  const double elapsed = seconds_since(start_);
  const bool last = fraction_done(report, 0, 0.0) >= 1.0;
  if (last_print_ >= 0.0 && !last && elapsed - last_print_ < interval_) return;
  last_print_ = elapsed;
  out_ << line(report, elapsed) << std::endl;  // flushed: progress is read while it runs
}

}  // namespace fsilab
