#include "core/quantity.hpp"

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

}  // namespace fsilab
