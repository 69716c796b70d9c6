#pragma once
/// Builds a fixed-point scheme from its strategy name and a JSON object of settings (a case
/// file's coupling section): the one place where text becomes settings structs, so the
/// schemes never parse. Keys (defaults in brackets; see each scheme's header):
///   explicit   (none)
///   constant   omega [0.5]
///   aitken     initial_omega [0.5], omega_max [10], first_omega "initial"|"previous"
///              ["initial"], stall_omega [1e-8]
///   iqn-ils    initial_relaxation [0.1], max_columns [100], reused_steps [0],
///              filter_tolerance [1e-3]
///   anderson   m [5], damping [1], delay [0]
/// and, for the stopping rules of every scheme (convergence.hpp), criteria_from_json:
///   relative_tolerance [1e-6], absolute_tolerance [1e-12], max_iterations [100],
///   divergence_factor [1e4], stall_window [10].
/// An unknown name or key, a wrong type or a value out of range throws std::invalid_argument
/// naming the scheme, the key and what is allowed.

#include <memory>
#include <string>
#include <vector>

#include "fixed_point/acceleration.hpp"

namespace fsilab::fixed_point {

/// "explicit", "constant", "aitken", "iqn-ils", "anderson".
const std::vector<std::string>& scheme_names();

std::unique_ptr<Acceleration> make_acceleration(const std::string& name,
                                                const nlohmann::json& settings = nlohmann::json::object());

ConvergenceCriteria criteria_from_json(const nlohmann::json& settings);

}  // namespace fsilab::fixed_point
