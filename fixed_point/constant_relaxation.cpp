#include "fixed_point/constant_relaxation.hpp"

#include <fmt/format.h>

#include <stdexcept>

namespace fsilab::fixed_point {

ConstantRelaxation::ConstantRelaxation(const ConstantRelaxationSettings& settings) : settings_(settings) {
  if (!(settings.omega > 0.0))
    throw std::invalid_argument(fmt::format("constant relaxation: omega must be > 0, got {}", settings.omega));
}

nlohmann::json ConstantRelaxation::settings() const { return {{"omega", settings_.omega}}; }

AccelerationInfo ConstantRelaxation::accelerate(Vector& x, const Vector& x_tilde) {
  const double omega = settings_.omega;
  x.local() += omega * (x_tilde.local() - x.local());
  AccelerationInfo info;
  info.omega = omega;
  return info;
}

}  // namespace fsilab::fixed_point
