#pragma once
/// A quantity of interest against its reference, in the summary.json form of DESIGN §5, so
/// that every solver reports errors the same way and the compare tables read any of them.

#include <nlohmann/json.hpp>

#include <vector>

namespace fsilab {

/// (value - reference) / |reference|, or the plain difference for a zero reference.
double relative_error(double value, double reference);

/// {"value", "reference": {"value"}, "error": {"absolute", "relative"}} for a steady value;
/// without a numeric reference just {"value"}.
nlohmann::json compared_value(double value, const nlohmann::json& reference);

/// {"mean", "amplitude", "frequency", "reference": {...}, "error": {key: relative}} for a
/// periodic one; the reference is an object with any of the three keys (or null).
nlohmann::json compared_periodic(double mean, double amplitude, double frequency, const nlohmann::json& reference);

/// A quantity recorded over a run, y(t), reported by what its reference is: a number (a
/// steady benchmark: the final value against it), [mean, amplitude, frequency] (a periodic
/// one: the last full period's statistics, or the final value with "periodic": false when no
/// full period was found — which says the run was too short), or nothing (periodic if a full
/// period is found, else the final value).
nlohmann::json series_quantity(const std::vector<double>& t, const std::vector<double>& y,
                               const nlohmann::json& reference);

}  // namespace fsilab
