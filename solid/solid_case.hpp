#pragma once
/// The solid's settings read from a resolved case (the `solid:` section of
/// core/case_schema_solid.cpp), and the reference values it points to.

#include "solid/material.hpp"
#include "solid/newton.hpp"
#include "solid/time_scheme.hpp"

#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <vector>

namespace fsilab::solid {

struct SolidCase {
  int degree = 2;
  Material material;
  double density = 1000.0;
  std::vector<double> gravity;       ///< empty: none
  std::vector<std::string> clamped;  ///< facet group names
  int load_steps = 1;
  std::optional<TimeScheme> scheme;  ///< none: static
  double dt = 0.0, end_time = 0.0;
  long max_steps = 0;  ///< time.steps (0: no cap)
  NewtonSettings newton;
  std::vector<double> probe;                            ///< point A (reference coordinates), empty: none
  nlohmann::json reference = nlohmann::json::object();  ///< {"ux_A": -7.187e-3, "uy_A": {mean, amplitude, frequency}}
  std::string reference_source;                         ///< "file.yaml: CSM1"
};

/// Throws std::runtime_error naming the key for what the schema cannot check (the gravity
/// or probe length against the dimension, a time scheme without a time section, a reference
/// case missing from its file).
SolidCase read_solid_case(const nlohmann::json& settings);

}  // namespace fsilab::solid
