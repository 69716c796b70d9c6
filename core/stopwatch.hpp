#pragma once
/// Wall-clock intervals for the cost columns of runs and solves. A steady clock, so that a
/// system-time change during a run does not show up as negative or inflated seconds.

#include <chrono>

namespace fsilab {

using SteadyClock = std::chrono::steady_clock;

/// Seconds elapsed since `start` (a SteadyClock::now() taken earlier).
inline double seconds_since(SteadyClock::time_point start) {
  return std::chrono::duration<double>(SteadyClock::now() - start).count();
}

}  // namespace fsilab
