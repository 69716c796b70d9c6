#include "solid/solid_case.hpp"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <stdexcept>

namespace fsilab::solid {

namespace {

using nlohmann::json;

/// A reference entry: a number, or a map of numbers (mean / amplitude / frequency).
json reference_entry(const YAML::Node& node) {
  if (node.IsScalar()) return node.as<double>();
  json out = json::object();
  for (const auto& item : node) out[item.first.as<std::string>()] = item.second.as<double>();
  return out;
}

}  // namespace

SolidCase read_solid_case(const json& settings) {
  const json& s = settings.at("solid");
  const int dim = settings.at("geometry").at("dim");
  SolidCase c;
  c.degree = settings.at("fem").at("degree");
  const double mu = s.at("mu");
  const double lambda = s.contains("lambda") ? s.at("lambda").get<double>() : lame_lambda(mu, s.at("nu"));
  c.material = make_material(s.at("law"), mu, lambda);
  c.density = s.at("rho");
  if (s.contains("gravity")) {
    c.gravity = s.at("gravity").get<std::vector<double>>();
    if (static_cast<int>(c.gravity.size()) != dim)
      throw std::runtime_error(
          fmt::format("solid.gravity: expected {} components (geometry.dim), found {}", dim, c.gravity.size()));
  }
  c.clamped = s.at("clamped").get<std::vector<std::string>>();
  c.load_steps = s.at("load_steps");
  const std::string scheme = s.at("scheme");
  if (scheme != "static") {
    if (!settings.contains("time"))
      throw std::runtime_error("solid.scheme is '" + scheme + "': the case needs a time section (time.dt, time.end)");
    c.scheme = TimeScheme::by_name(scheme, s.value("rho_infinity", 1.0));
    c.dt = settings.at("time").at("dt");
    c.end_time = settings.at("time").at("end");
    c.max_steps = settings.at("time").value("steps", 0L);
  }
  c.newton.relative_tolerance = s.at("newton").at("tolerance");
  c.newton.absolute_tolerance = s.at("newton").at("absolute_tolerance");
  c.newton.max_iterations = s.at("newton").at("max_iterations");
  if (s.contains("probe")) {
    c.probe = s.at("probe").get<std::vector<double>>();
    if (static_cast<int>(c.probe.size()) != dim)
      throw std::runtime_error(
          fmt::format("solid.probe: expected {} coordinates (geometry.dim), found {}", dim, c.probe.size()));
  }
  if (s.contains("reference")) {
    const std::string file = s.at("reference").at("file"), key = s.at("reference").at("case");
    const YAML::Node root = YAML::LoadFile(file);
    if (!root[key]) throw std::runtime_error("solid.reference.case: no entry '" + key + "' in " + file);
    for (const auto& item : root[key]) c.reference[item.first.as<std::string>()] = reference_entry(item.second);
    c.reference_source = file + ": " + key;
  }
  return c;
}

}  // namespace fsilab::solid
