#pragma once
/// Quantities of interest from a time series, by the Turek–Hron conventions
/// (benchmarks/reference/README.md): over the last full period, mean = (max + min)/2,
/// amplitude = (max - min)/2, frequency = 1/period; and the maximum over the run.

#include <nlohmann/json.hpp>

#include <vector>

namespace fsilab::fluid {

struct PeriodicStats {
  bool found = false;  ///< false when fewer than two maxima lie in the series
  double mean = 0.0, amplitude = 0.0, frequency = 0.0;
};

/// The last full period between the two last local maxima (located by a parabola through
/// each discrete maximum and its neighbours, so that the period is not quantized to steps).
/// Not found when fewer than two maxima above the midline lie in the series' second half.
PeriodicStats last_period(const std::vector<double>& t, const std::vector<double>& y);

struct Maximum {
  double value = 0.0, time = 0.0;
};
Maximum maximum(const std::vector<double>& t, const std::vector<double>& y);

/// {"value", "reference": {"value"}, "error": {"absolute", "relative"}} for a steady value;
/// without a reference (null) just {"value"}.
nlohmann::json compared(double value, const nlohmann::json& reference);

}  // namespace fsilab::fluid
