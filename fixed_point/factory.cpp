#include "fixed_point/factory.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <stdexcept>

#include "fixed_point/aitken.hpp"
#include "fixed_point/anderson_kinsol.hpp"
#include "fixed_point/constant_relaxation.hpp"
#include "fixed_point/explicit_coupling.hpp"
#include "fixed_point/iqn_ils.hpp"

namespace fsilab::fixed_point {

namespace {

/// Reads the keys of one settings object into a struct, each with a default; unknown keys
/// and wrong types throw with the owner's name.
class Reader {
 public:
  Reader(std::string owner, const nlohmann::json& settings, std::vector<std::string> keys)
      : owner_(std::move(owner)), settings_(settings) {
    if (settings.is_null()) return;
    if (!settings.is_object())
      throw std::invalid_argument(fmt::format("{}: settings must be an object, got {}", owner_, settings.dump()));
    for (const auto& [key, value] : settings.items())
      if (std::find(keys.begin(), keys.end(), key) == keys.end())
        throw std::invalid_argument(
            fmt::format("{}: unknown key '{}'; allowed: {}", owner_, key,
                        keys.empty() ? std::string("none") : fmt::format("{}", fmt::join(keys, ", "))));
  }

  void number(const char* key, double& value) const {
    if (const auto* v = find(key)) {
      if (!v->is_number()) fail(key, "a number", *v);
      value = v->get<double>();
    }
  }
  void integer(const char* key, int& value) const {
    if (const auto* v = find(key)) {
      if (!v->is_number_integer()) fail(key, "an integer", *v);
      value = v->get<int>();
    }
  }
  void string(const char* key, std::string& value, const std::vector<std::string>& allowed) const {
    if (const auto* v = find(key)) {
      if (!v->is_string() || std::find(allowed.begin(), allowed.end(), v->get<std::string>()) == allowed.end())
        fail(key, fmt::format("one of \"{}\"", fmt::join(allowed, "\", \"")), *v);
      value = v->get<std::string>();
    }
  }

 private:
  const nlohmann::json* find(const char* key) const {
    if (!settings_.is_object()) return nullptr;
    const auto it = settings_.find(key);
    return it == settings_.end() ? nullptr : &*it;
  }
  [[noreturn]] void fail(const char* key, const std::string& expected, const nlohmann::json& got) const {
    throw std::invalid_argument(fmt::format("{}: '{}' must be {}, got {}", owner_, key, expected, got.dump()));
  }

  std::string owner_;
  const nlohmann::json& settings_;
};

}  // namespace

const std::vector<std::string>& scheme_names() {
  static const std::vector<std::string> names{"explicit", "constant", "aitken", "iqn-ils", "anderson"};
  return names;
}

std::unique_ptr<Acceleration> make_acceleration(const std::string& name, const nlohmann::json& json) {
  const std::string owner = fmt::format("coupling scheme '{}'", name);
  if (name == "explicit") {
    Reader read(owner, json, {});
    return std::make_unique<ExplicitCoupling>();
  }
  if (name == "constant") {
    ConstantRelaxationSettings s;
    Reader read(owner, json, {"omega"});
    read.number("omega", s.omega);
    return std::make_unique<ConstantRelaxation>(s);  // checks the ranges
  }
  if (name == "aitken") {
    AitkenSettings s;
    Reader read(owner, json, {"initial_omega", "omega_max", "first_omega", "stall_omega"});
    read.number("initial_omega", s.initial_omega);
    read.number("omega_max", s.omega_max);
    std::string first = "initial";
    read.string("first_omega", first, {"initial", "previous"});
    s.first_omega = first == "initial" ? FirstOmega::initial : FirstOmega::previous;
    read.number("stall_omega", s.stall_omega);
    return std::make_unique<AitkenRelaxation>(s);  // checks the ranges
  }
  if (name == "iqn-ils") {
    IqnIlsSettings s;
    Reader read(owner, json, {"initial_relaxation", "max_columns", "reused_steps", "filter_tolerance"});
    read.number("initial_relaxation", s.initial_relaxation);
    read.integer("max_columns", s.max_columns);
    read.integer("reused_steps", s.reused_steps);
    read.number("filter_tolerance", s.filter_tolerance);
    return std::make_unique<IqnIls>(s);  // checks the ranges
  }
  if (name == "anderson") {
    AndersonSettings s;
    Reader read(owner, json, {"m", "damping", "delay"});
    read.integer("m", s.m);
    read.number("damping", s.damping);
    read.integer("delay", s.delay);
    return std::make_unique<AndersonKinsol>(s);  // checks the ranges
  }
  throw std::invalid_argument(
      fmt::format("unknown coupling scheme '{}'; known: {}", name, fmt::join(scheme_names(), ", ")));
}

ConvergenceCriteria criteria_from_json(const nlohmann::json& json) {
  ConvergenceCriteria c;
  Reader read("coupling convergence", json,
              {"relative_tolerance", "absolute_tolerance", "max_iterations", "divergence_factor", "stall_window"});
  read.number("relative_tolerance", c.relative_tolerance);
  read.number("absolute_tolerance", c.absolute_tolerance);
  read.integer("max_iterations", c.max_iterations);
  read.number("divergence_factor", c.divergence_factor);
  read.integer("stall_window", c.stall_window);
  validate(c);
  return c;
}

}  // namespace fsilab::fixed_point
