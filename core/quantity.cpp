#include "core/quantity.hpp"

#include "core/time_series.hpp"

#include <cmath>

namespace fsilab {

using nlohmann::json;

double relative_error(double value, double reference) {
  return reference != 0.0 ? (value - reference) / std::abs(reference) : value - reference;
}

json compared_value(double value, const json& reference) {
  json q = {{"value", value}};
  if (reference.is_number()) {
    const double r = reference.get<double>();
    q["reference"] = {{"value", r}};
    q["error"] = {{"absolute", value - r}, {"relative", relative_error(value, r)}};
  }
  return q;
}

json compared_periodic(double mean, double amplitude, double frequency, const json& reference) {
  json q = {{"mean", mean}, {"amplitude", amplitude}, {"frequency", frequency}};
  if (reference.is_object()) {
    json error = json::object();
    for (const auto& [key, r] : reference.items())
      if (q.contains(key)) error[key] = relative_error(q.at(key).get<double>(), r.get<double>());
    q["reference"] = reference;
    q["error"] = error;  // relative, per entry
  }
  return q;
}

json series_quantity(const std::vector<double>& t, const std::vector<double>& y, const json& reference) {
  if (y.empty()) return json::object();
  if (reference.is_number()) return compared_value(y.back(), reference);
  const bool periodic_reference = reference.is_array() && reference.size() == 3;
  const PeriodicStats s = last_period(t, y);
  if (s.found) {
    json ref = periodic_reference
                   ? json{{"mean", reference[0]}, {"amplitude", reference[1]}, {"frequency", reference[2]}}
                   : json();
    json q = compared_periodic(s.mean, s.amplitude, s.frequency, ref);
    q["periods"] = s.periods;
    q["final"] = y.back();
    return q;
  }
  json q = compared_value(y.back(), json());
  if (periodic_reference) q["periodic"] = false;
  return q;
}

}  // namespace fsilab
