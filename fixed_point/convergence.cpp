#include "fixed_point/convergence.hpp"

#include <fmt/format.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <stdexcept>

namespace fsilab::fixed_point {

std::string to_string(IterationStatus status) {
  switch (status) {
    case IterationStatus::converged:
      return "converged";
    case IterationStatus::diverged:
      return "diverged";
    case IterationStatus::stalled:
      return "stalled";
    case IterationStatus::iteration_cap:
      return "iteration cap";
    case IterationStatus::single_pass:
      return "single pass";
  }
  return "unknown";
}

std::vector<std::string> IterationReport::notes() const {
  std::vector<std::string> all;
  for (std::size_t k = 0; k < updates.size(); ++k)
    for (const auto& note : updates[k].notes) all.push_back(fmt::format("iteration {}: {}", k, note));
  return all;
}

nlohmann::json IterationReport::to_json() const {
  nlohmann::json omega = nlohmann::json::array(), columns = nlohmann::json::array();
  for (const auto& u : updates) {
    omega.push_back(std::isnan(u.omega) ? nlohmann::json(nullptr) : nlohmann::json(u.omega));
    columns.push_back(u.columns);
  }
  return {{"scheme", scheme},
          {"status", to_string(status)},
          {"reason", reason},
          {"iterations", iterations},
          {"residuals", residual_norms},
          {"omega", omega},
          {"columns", columns},
          {"notes", notes()}};
}

void validate(const ConvergenceCriteria& criteria) {
  if (!(criteria.relative_tolerance >= 0.0) || !(criteria.absolute_tolerance >= 0.0))
    throw std::invalid_argument("coupling convergence: tolerances must be >= 0");
  if (criteria.max_iterations < 1) throw std::invalid_argument("coupling convergence: max_iterations must be >= 1");
  if (!(criteria.divergence_factor > 1.0))
    throw std::invalid_argument("coupling convergence: divergence_factor must be > 1");
  if (criteria.stall_window < 0) throw std::invalid_argument("coupling convergence: stall_window must be >= 0");
}

ConvergenceMonitor::ConvergenceMonitor(const ConvergenceCriteria& criteria, IterationReport& report)
    : criteria_(criteria), report_(report) {
  validate(criteria);
  report_.iterations = 0;
  report_.residual_norms.clear();
}

IterationStatus ConvergenceMonitor::stop(IterationStatus status, std::string reason) {
  report_.status = status;
  report_.reason = std::move(reason);
  return status;
}

IterationStatus ConvergenceMonitor::stalled(const std::string& reason) {
  return stop(IterationStatus::stalled, reason);
}

IterationStatus ConvergenceMonitor::diverged(const std::string& reason) {
  return stop(IterationStatus::diverged, reason);
}

std::optional<IterationStatus> ConvergenceMonitor::record(double residual, double x_tilde_norm) {
  const auto& c = criteria_;
  auto& r = report_.residual_norms;
  const int k = static_cast<int>(r.size());
  r.push_back(residual);
  report_.iterations = k + 1;

  if (!std::isfinite(residual) || !std::isfinite(x_tilde_norm))
    return stop(IterationStatus::diverged, fmt::format("residual not finite at iteration {}", k));
  if (residual <= c.absolute_tolerance || residual <= c.relative_tolerance * x_tilde_norm)
    return stop(
        IterationStatus::converged,
        fmt::format("|r| = {:.3e} <= max(absolute {:.1e}, relative {:.1e} * |H(x)| = "
                    "{:.3e}) after {} iterations",
                    residual, c.absolute_tolerance, c.relative_tolerance, c.relative_tolerance * x_tilde_norm, k + 1));
  if (residual > c.divergence_factor * r[0])
    return stop(IterationStatus::diverged,
                fmt::format("residual grew past {:.0e} * |r_0|: |r_{}| = {:.3e}, |r_0| = {:.3e}", c.divergence_factor,
                            k, residual, r[0]));

  if (residual < r[best_iteration_]) best_iteration_ = k;
  const int w = c.stall_window;
  if (w > 0 && k - best_iteration_ >= w) {
    if (residual > r[k - w])
      return stop(IterationStatus::diverged,
                  fmt::format("residual grew over the last {} iterations with no new minimum: "
                              "|r_{}| = {:.3e} -> |r_{}| = {:.3e}",
                              w, k - w, r[k - w], k, residual));
    return stop(IterationStatus::stalled,
                fmt::format("no progress over {} iterations: smallest |r| = {:.3e} at iteration "
                            "{}, |r_{}| = {:.3e}",
                            w, r[best_iteration_], best_iteration_, k, residual));
  }
  if (k + 1 >= c.max_iterations)
    return stop(IterationStatus::iteration_cap,
                fmt::format("not converged in {} iterations: |r| = {:.3e}", k + 1, residual));
  return std::nullopt;
}

}  // namespace fsilab::fixed_point
