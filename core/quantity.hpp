#pragma once
/// A quantity of interest against its reference, in the summary.json form of DESIGN §5, so
/// that every solver reports errors the same way and the compare tables read any of them.

#include <nlohmann/json.hpp>

namespace fsilab {

/// (value - reference) / |reference|, or the plain difference for a zero reference.
double relative_error(double value, double reference);

/// {"value", "reference": {"value"}, "error": {"absolute", "relative"}} for a steady value;
/// without a numeric reference just {"value"}.
nlohmann::json compared_value(double value, const nlohmann::json& reference);

/// {"mean", "amplitude", "frequency", "reference": {...}, "error": {key: relative}} for a
/// periodic one; the reference is an object with any of the three keys (or null).
nlohmann::json compared_periodic(double mean, double amplitude, double frequency, const nlohmann::json& reference);

}  // namespace fsilab
