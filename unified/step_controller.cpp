#include "unified/step_controller.hpp"

#include "core/run_record.hpp"

#include <fmt/format.h>

#include <algorithm>

namespace fsilab::unified {

StepController::Outcome StepController::step(const Stepped& stepped, double t, double k) const {
  // A failure below the first half of a cut-back leaves a half-advanced state: rewind it all.
  const Rewind start = stepped.save();
  Outcome outcome;
  try {
    advance(stepped, t, k, 0, start, outcome);
  } catch (...) {
    start();
    throw;
  }
  return outcome;
}

void StepController::advance(const Stepped& stepped, double t_end, double dt, int depth, const Rewind& start,
                             Outcome& outcome) const {
  try {
    stepped.attempt(t_end, dt);
    ++outcome.sub_steps;
    return;
  } catch (const Diverged& e) {
    start();
    if (depth >= max_cut_backs_)
      throw Diverged(fmt::format("{} — after {} cut-backs of the step to {:.3e}", e.what(), depth, dt));
    outcome.causes.push_back(e.what());
    outcome.cut_backs = std::max(outcome.cut_backs, depth + 1);
  }
  advance(stepped, t_end - 0.5 * dt, 0.5 * dt, depth + 1, start, outcome);
  advance(stepped, t_end, 0.5 * dt, depth + 1, stepped.save(), outcome);
}

}  // namespace fsilab::unified
