#pragma once
/// Mean, amplitude and frequency of an oscillating signal over its last full period, the
/// Turek–Hron convention: mean = (max + min)/2, amplitude = (max - min)/2, frequency =
/// 1/period.
///
/// Periods are delimited by upward crossings of the mid level (linearly interpolated) with a
/// hysteresis band of a quarter of the range, so that the small high-frequency ripple a
/// non-dissipative scheme leaves on the signal cannot create false periods; the extremes
/// inside the last period are refined by a parabola through the discrete extremum and its
/// neighbours.
///
/// (The fluid module has its own peak-based ruler in fluid/time_series.hpp; both belong in
/// core/ once they are reconciled.)

#include <vector>

namespace fsilab::solid {

struct Oscillation {
  bool found = false;  ///< at least one full period in the signal
  double mean = 0.0, amplitude = 0.0, frequency = 0.0;
  double period_begin = 0.0, period_end = 0.0;
  int periods = 0;  ///< full periods seen
};

Oscillation last_period(const std::vector<double>& t, const std::vector<double>& y);

}  // namespace fsilab::solid
