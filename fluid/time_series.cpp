#include "fluid/time_series.hpp"

#include <algorithm>
#include <cmath>

namespace fsilab::fluid {

PeriodicStats last_period(const std::vector<double>& t, const std::vector<double>& y) {
  PeriodicStats s;
  // Only maxima above the midline of the series' second half count, so that a wiggle of a
  // not yet periodic start or of the solver does not pass for a period.
  double lo = INFINITY, hi = -INFINITY;
  for (std::size_t i = y.size() / 2; i < y.size(); ++i) lo = std::min(lo, y[i]), hi = std::max(hi, y[i]);
  const double midline = 0.5 * (lo + hi);
  std::vector<double> peaks;  // times of local maxima, refined by a parabola
  for (std::size_t i = 1; i + 1 < y.size(); ++i) {
    if (!(y[i] > y[i - 1] && y[i] >= y[i + 1] && y[i] > midline)) continue;
    const double h0 = t[i] - t[i - 1], h1 = t[i + 1] - t[i];
    // Vertex of the parabola through the three points (non-uniform spacing).
    const double d0 = (y[i] - y[i - 1]) / h0, d1 = (y[i + 1] - y[i]) / h1;
    const double curvature = (d1 - d0) / (0.5 * (h0 + h1));
    const double tm = 0.5 * (t[i - 1] + t[i]) - d0 / curvature;
    peaks.push_back(curvature < 0 ? std::clamp(tm, t[i - 1], t[i + 1]) : t[i]);
  }
  if (peaks.size() < 2) return s;
  const double t1 = peaks[peaks.size() - 2], t2 = peaks.back();
  // Both peaks in the second half: two maxima of a start-up transient are not a period.
  if (t1 < 0.5 * (t.front() + t.back())) return s;
  lo = INFINITY, hi = -INFINITY;
  for (std::size_t i = 0; i < y.size(); ++i)
    if (t[i] >= t1 - 1e-12 && t[i] <= t2 + 1e-12) lo = std::min(lo, y[i]), hi = std::max(hi, y[i]);
  s.found = true;
  s.mean = 0.5 * (hi + lo);
  s.amplitude = 0.5 * (hi - lo);
  s.frequency = 1.0 / (t2 - t1);
  return s;
}

Maximum maximum(const std::vector<double>& t, const std::vector<double>& y) {
  Maximum m{-INFINITY, 0.0};
  for (std::size_t i = 0; i < y.size(); ++i)
    if (y[i] > m.value) m = {y[i], t[i]};
  return m;
}

nlohmann::json compared(double value, const nlohmann::json& reference) {
  nlohmann::json q = {{"value", value}};
  if (reference.is_number()) {
    const double r = reference.get<double>();
    q["reference"] = {{"value", r}};
    q["error"] = {{"absolute", value - r}, {"relative", r != 0.0 ? (value - r) / std::abs(r) : value - r}};
  }
  return q;
}

}  // namespace fsilab::fluid
