#include "core/progress.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace fsilab {

std::string format_duration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "?";
  const long s = std::lround(seconds);
  return fmt::format("{}:{:02}:{:02}", s / 3600, (s / 60) % 60, s % 60);
}

Progress::Progress(MPI_Comm comm, double end_time, long max_steps, double start_time,
                   std::ostream& out, double interval_seconds)
    : end_time_(end_time),
      start_time_(start_time),
      max_steps_(max_steps),
      out_(out),
      interval_(interval_seconds),
      start_(std::chrono::steady_clock::now()) {
  MPI_Comm_rank(comm, &rank_);
}

double Progress::fraction_done(const StepReport& report) const {
  double f = 0.0;
  if (end_time_ > start_time_) f = (report.time - start_time_) / (end_time_ - start_time_);
  if (max_steps_ > 0) f = std::max(f, static_cast<double>(report.step) / max_steps_);
  return std::clamp(f, 0.0, 1.0);
}

std::string Progress::line(const StepReport& report, double elapsed) const {
  std::string text = fmt::format("step {}  t {:.6g}", report.step, report.time);
  if (end_time_ > start_time_) text += fmt::format(" / {:.6g}", end_time_);
  const double f = fraction_done(report);
  if (f > 0.0) text += fmt::format(" ({:.1f}%)", 100.0 * f);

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
  if (f > 0.0 && f < 1.0) text += "  ETA " + format_duration(elapsed * (1.0 - f) / f);
  return text;
}

void Progress::update(const StepReport& report) {
  if (rank_ != 0) return;
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const bool last = fraction_done(report) >= 1.0;
  if (last_print_ >= 0.0 && !last && elapsed - last_print_ < interval_) return;
  last_print_ = elapsed;
  out_ << line(report, elapsed) << std::endl;  // flushed: progress is read while it runs
}

}  // namespace fsilab
