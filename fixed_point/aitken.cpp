#include "fixed_point/aitken.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

namespace fsilab::fixed_point {

AitkenRelaxation::AitkenRelaxation(const AitkenSettings& settings) : settings_(settings) {
  if (!(settings.omega_max > 0.0))
    throw std::invalid_argument(fmt::format("aitken: omega_max must be > 0, got {}", settings.omega_max));
  if (!(settings.initial_omega > 0.0) || settings.initial_omega > settings.omega_max)
    throw std::invalid_argument(fmt::format("aitken: initial_omega must be in (0, omega_max = {}], got {}",
                                            settings.omega_max, settings.initial_omega));
  if (!(settings.stall_omega >= 0.0))
    throw std::invalid_argument(fmt::format("aitken: stall_omega must be >= 0, got {}", settings.stall_omega));
}

nlohmann::json AitkenRelaxation::settings() const {
  return {{"initial_omega", settings_.initial_omega},
          {"omega_max", settings_.omega_max},
          {"first_omega", settings_.first_omega == FirstOmega::initial ? "initial" : "previous"},
          {"stall_omega", settings_.stall_omega}};
}

double AitkenRelaxation::capped(double omega, AccelerationInfo& info) const {
  if (std::abs(omega) <= settings_.omega_max) return omega;
  const double cap = std::copysign(settings_.omega_max, omega);
  info.notes.push_back(fmt::format("omega = {:.6g} capped to {:.6g}", omega, cap));
  return cap;
}

void AitkenRelaxation::begin_step(const Vector&) { iteration_ = 0; }

AccelerationInfo AitkenRelaxation::accelerate(Vector& x, const Vector& x_tilde) {
  AccelerationInfo info;
  Vector r = x_tilde - x;
  if (iteration_ == 0) {
    if (settings_.first_omega == FirstOmega::previous && have_previous_step_) {
      info.notes.push_back(fmt::format("first omega of the step: the previous step's last, {:.6g}", omega_));
      omega_ = capped(omega_, info);
    } else {
      omega_ = settings_.initial_omega;
      info.notes.push_back(fmt::format("first omega of the step: initial_omega = {:.6g}", omega_));
    }
  } else {
    // Küttler & Wall (2008) eq. (44), with previous_residual_ = r_k and r = r_{k+1}.
    const Vector dr = r - previous_residual_;
    const double dr_dr = dot(dr, dr);
    if (dr_dr > 0.0) omega_ = capped(-omega_ * dot(previous_residual_, dr) / dr_dr, info);
    else info.notes.push_back("r_{k+1} = r_k: omega kept");
  }
  x += omega_ * r;
  previous_residual_ = std::move(r);
  ++iteration_;
  have_previous_step_ = true;
  info.omega = omega_;
  return info;
}

std::string AitkenRelaxation::stall_reason() const {
  if (iteration_ > 0 && std::abs(omega_) < settings_.stall_omega)
    return fmt::format("Aitken omega collapsed towards 0: |omega| = {:.3e} < stall_omega = {:.1e}", std::abs(omega_),
                       settings_.stall_omega);
  return {};
}

CarriedState AitkenRelaxation::carried_state() const {
  CarriedState state;
  state.values["omega"] = have_previous_step_ ? nlohmann::json(omega_) : nlohmann::json(nullptr);
  return state;
}

void AitkenRelaxation::restore(const CarriedState& state) {
  const auto it = state.values.find("omega");
  if (it == state.values.end() || !state.vectors.empty())
    throw std::invalid_argument("aitken: the state to restore must hold exactly {\"omega\": ...}");
  have_previous_step_ = it->is_number();
  omega_ = have_previous_step_ ? it->get<double>() : 0.0;
}

void AitkenRelaxation::reset() {
  have_previous_step_ = false;
  omega_ = 0.0;
  iteration_ = 0;
}

}  // namespace fsilab::fixed_point
