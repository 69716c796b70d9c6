#pragma once
/// When one step's fixed-point iteration stops, and what it reports.
///
/// The residual of iteration k is r_k = H(x_k) − x_k = x̃_k − x_k, measured in the Euclidean
/// norm over the whole iterate (all ranks). The iteration
///   converges  when |r_k| ≤ absolute_tolerance  or  |r_k| ≤ relative_tolerance · |x̃_k|
///              (preCICE's absolute and relative convergence measures: relative to the
///              iterate, not to |r_0|, so a good predictor does not tighten it);
///   diverges   when r_k is not finite (NaN, Inf), when |r_k| > divergence_factor · |r_0|,
///              or when, with no new smallest residual for stall_window iterations, the
///              residual also grew over that window; H may also throw fsilab::Diverged
///              (an inverted mesh, a failed sub-solver), which ends the step the same way;
///   stalls     when no new smallest residual appeared for stall_window iterations and the
///              residual did not grow, or when the scheme itself names a stall (Aitken's ω
///              collapsing towards 0);
///   is capped  after max_iterations evaluations of H without any of the above.
/// A step that does not converge is a result, never an exception: the report holds the
/// status, the reason in words and the residual history.

#include <limits>
#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <string>
#include <vector>

namespace fsilab::fixed_point {

struct ConvergenceCriteria {
  double relative_tolerance = 1e-6;   ///< on |r_k| / |x̃_k|
  double absolute_tolerance = 1e-12;  ///< on |r_k|, in the unit of the interface data
  int max_iterations = 100;           ///< evaluations of H per step
  double divergence_factor = 1e4;     ///< diverged when |r_k| > factor · |r_0|
  int stall_window = 10;              ///< iterations without a new smallest residual (0: off)
};

/// Throws std::invalid_argument naming the first value out of range.
void validate(const ConvergenceCriteria& criteria);

enum class IterationStatus {
  converged,
  diverged,
  stalled,
  iteration_cap,
  single_pass,  ///< explicit coupling: one pass of H, not iterated (nothing to converge)
};
std::string to_string(IterationStatus status);

/// What one update x_k → x_{k+1} did, for the per-iteration log.
struct AccelerationInfo {
  /// The relaxation factor of a relaxation update x_{k+1} = x_k + ω r_k (explicit 1,
  /// constant ω, Aitken ω_k, the first IQN-ILS iteration ω0, Anderson's damping); NaN for a
  /// quasi-Newton update.
  double omega = std::numeric_limits<double>::quiet_NaN();
  int columns = 0;                 ///< IQN-ILS / Anderson: columns of the least-squares problem
  std::vector<std::string> notes;  ///< events, in words: a filtered column, a capped ω, ...
};

/// One step's fixed-point iteration.
struct IterationReport {
  std::string scheme;
  IterationStatus status = IterationStatus::iteration_cap;
  std::string reason;                     ///< why it stopped, in words
  int iterations = 0;                     ///< evaluations of H
  std::vector<double> residual_norms;     ///< |r_k|, k = 0 .. iterations−1
  std::vector<AccelerationInfo> updates;  ///< one per update x_k → x_{k+1}
  double acceleration_seconds = 0.0;      ///< wall time in the scheme itself (H excluded)

  bool converged() const { return status == IterationStatus::converged; }
  /// Every note of every update, in order ("iteration 3: ...").
  std::vector<std::string> notes() const;
  /// {"scheme", "status", "reason", "iterations", "residuals", "omega", "columns", "notes"}:
  /// what a step record or summary.json keeps.
  nlohmann::json to_json() const;
};

/// Applies ConvergenceCriteria to the residuals of one step as they come; shared by the
/// common iteration loop and by the KINSOL adapter, so that every scheme stops by the same
/// rules. Call record() once per evaluation of H; it returns the final status when the
/// iteration must stop (and report.reason says why), std::nullopt to go on.
class ConvergenceMonitor {
 public:
  ConvergenceMonitor(const ConvergenceCriteria& criteria, IterationReport& report);

  /// |r_k| and |x̃_k| of the evaluation just made (collective values, equal on all ranks).
  std::optional<IterationStatus> record(double residual_norm, double x_tilde_norm);
  /// The scheme named a stall (Aitken ω → 0): stop with that reason.
  IterationStatus stalled(const std::string& reason);
  /// H threw fsilab::Diverged.
  IterationStatus diverged(const std::string& reason);

 private:
  IterationStatus stop(IterationStatus status, std::string reason);

  ConvergenceCriteria criteria_;
  IterationReport& report_;
  int best_iteration_ = 0;  ///< where the smallest residual so far was
};

}  // namespace fsilab::fixed_point
