#include "fluid/inflow_waveform.hpp"

#include <algorithm>
#include <cmath>

namespace fsilab::fluid {

double CardiacWaveform::value(double tau) const {
  if (tau < 0.0) return 0.0;
  if (tau < peak_time) return std::sin(0.5 * M_PI * tau / peak_time);
  if (tau < systole) return std::cos(0.5 * M_PI * (tau - peak_time) / (systole - peak_time));
  if (tau < systole + backflow_duration)
    return -backflow_amplitude * std::sin(M_PI * (tau - systole) / backflow_duration);
  return 0.0;
}

namespace {

double interpolate(const std::array<double, 2>& a, const std::array<double, 2>& b, double t) {
  return a[1] + (b[1] - a[1]) * (t - a[0]) / (b[0] - a[0]);
}

}  // namespace

double WaveformTable::value(double t, double period) const {
  const double t0 = rows.front()[0], t1 = rows.back()[0];
  if (periodic) {
    t = t0 + (t - t0) - period * std::floor((t - t0) / period);
    // The wrap from the last row to the first one period later.
    if (t > t1) return interpolate(rows.back(), {t0 + period, rows.front()[1]}, t);
  } else if (t <= t0) {
    return rows.front()[1];
  } else if (t >= t1) {
    return rows.back()[1];
  }
  // The first row with a time above t ends the segment t lies in.
  auto upper = std::upper_bound(rows.begin(), rows.end(), t, [](double x, const auto& r) { return x < r[0]; });
  if (upper == rows.end()) return rows.back()[1];
  if (upper == rows.begin()) return rows.front()[1];
  return interpolate(*(upper - 1), *upper, t);
}

}  // namespace fsilab::fluid
