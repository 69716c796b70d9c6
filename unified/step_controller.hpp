#pragma once
/// Step control by cut-backs (DESIGN §7): a step whose attempt fails is never accepted; it is
/// redone from the state it started from as two half steps, each of which may be halved again,
/// down to `max_cut_backs` halvings; then the run stops with the cause (Diverged).
///
/// The controller knows nothing of what an attempt does: it is given the attempt, which
/// advances the stepped state from t - k to t or throws Diverged, and a way to save that state
/// and rewind to it. Whatever an attempt costs is the attempt's to record.

#include <functional>
#include <string>
#include <vector>

namespace fsilab::unified {

class StepController {
 public:
  /// Puts the stepped state back to where it was when it was saved.
  using Rewind = std::function<void()>;
  struct Stepped {
    std::function<void(double t, double k)> attempt;  ///< t - k -> t, or throws Diverged
    std::function<Rewind()> save;
  };
  /// How a step went: its accepted sub-steps (2^cuts when cut back evenly), the deepest
  /// halving, and why each failed attempt failed, in the order they were tried.
  struct Outcome {
    int sub_steps = 0;
    int cut_backs = 0;
    std::vector<std::string> causes;
  };

  explicit StepController(int max_cut_backs) : max_cut_backs_(max_cut_backs) {}

  /// Advances from t - k to t. On Diverged the state is rewound to the step's start.
  Outcome step(const Stepped& stepped, double t, double k) const;

 private:
  void advance(const Stepped& stepped, double t_end, double dt, int depth, const Rewind& start, Outcome& outcome) const;
  int max_cut_backs_;
};

}  // namespace fsilab::unified
