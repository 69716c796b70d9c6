#include "solid/oscillation.hpp"

#include <algorithm>
#include <cmath>

namespace fsilab::solid {

namespace {

/// Extreme value near index i, from the parabola through i-1, i, i+1.
double refined_extreme(const std::vector<double>& y, std::size_t i) {
  if (i == 0 || i + 1 >= y.size()) return y[i];
  const double curvature = y[i + 1] - 2.0 * y[i] + y[i - 1];
  if (curvature == 0.0) return y[i];
  const double slope = y[i + 1] - y[i - 1];
  return y[i] - slope * slope / (8.0 * curvature);
}

}  // namespace

Oscillation last_period(const std::vector<double>& t, const std::vector<double>& y) {
  Oscillation o;
  const std::size_t n = std::min(t.size(), y.size());
  if (n < 4) return o;
  // Mid level and band from the second half of the signal (past the start-up).
  const auto half = y.begin() + static_cast<std::ptrdiff_t>(n / 2);
  const auto [lo, hi] = std::minmax_element(half, y.begin() + static_cast<std::ptrdiff_t>(n));
  const double level = 0.5 * (*lo + *hi), band = 0.25 * (*hi - *lo);
  if (!(band > 0.0)) return o;

  std::vector<double> crossings;
  bool below = false;
  std::size_t last_below = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (y[i] < level - band) {
      below = true;
      last_below = i;
    } else if (below && y[i] > level + band) {
      // The last crossing of the level between the low point and here.
      for (std::size_t j = i; j > last_below; --j)
        if (y[j - 1] < level && y[j] >= level) {
          crossings.push_back(t[j - 1] + (level - y[j - 1]) / (y[j] - y[j - 1]) * (t[j] - t[j - 1]));
          break;
        }
      below = false;
    }
  }
  if (crossings.size() < 2) return o;
  o.period_begin = crossings[crossings.size() - 2];
  o.period_end = crossings.back();
  o.periods = static_cast<int>(crossings.size()) - 1;
  std::size_t i_max = n, i_min = n;
  for (std::size_t i = 0; i < n; ++i) {
    if (t[i] < o.period_begin || t[i] > o.period_end) continue;
    if (i_max == n || y[i] > y[i_max]) i_max = i;
    if (i_min == n || y[i] < y[i_min]) i_min = i;
  }
  const double y_max = refined_extreme(y, i_max), y_min = refined_extreme(y, i_min);
  o.found = true;
  o.mean = 0.5 * (y_max + y_min);
  o.amplitude = 0.5 * (y_max - y_min);
  o.frequency = 1.0 / (o.period_end - o.period_begin);
  return o;
}

}  // namespace fsilab::solid
