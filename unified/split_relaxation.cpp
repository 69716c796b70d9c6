#include "unified/split_relaxation.hpp"

#include "fixed_point/factory.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace fsilab::unified {

namespace {

/// The scheme's settings from the one factor the case gives. The Aitken cap is 1: the swept
/// system's eigenvalues are at least 1, so a longer step than the sweep's never helps.
nlohmann::json scheme_settings(const SplitRelaxationSettings& s) {
  if (s.scheme == "constant") return {{"omega", s.omega}};
  if (s.scheme == "aitken") return {{"initial_omega", s.omega}, {"omega_max", 1.0}};
  if (s.scheme == "iqn-ils") return {{"initial_relaxation", s.omega}};
  throw std::invalid_argument(
      fmt::format("unified: split relaxation '{}' is not none, constant, aitken or iqn-ils", s.scheme));
}

}  // namespace

SplitRelaxation::SplitRelaxation(const SplitRelaxationSettings& settings, int dim, double rho, MPI_Comm comm)
    : dim_(dim), rho_(rho), comm_(comm) {
  if (!(settings.omega > 0.0 && settings.omega <= 1.0))
    throw std::invalid_argument(
        fmt::format("unified: the split relaxation factor must be in (0, 1], got {}", settings.omega));
  if (settings.scheme != "none") scheme_ = fixed_point::make_acceleration(settings.scheme, scheme_settings(settings));
}

SplitRelaxation::~SplitRelaxation() = default;

void SplitRelaxation::begin_step(const la::Vector& w0) {
  const int nc = dim_ + 1;
  auto w = w0.getData(0);
  double local[3] = {0, 0, 0}, global[3];
  for (std::size_t i = 0; i < w0.getLocalLength(); ++i) {
    const bool pressure = static_cast<int>(i) % nc == dim_;
    local[pressure ? 1 : 0] += w[i] * w[i];
    local[2] += pressure ? 1.0 : 0.0;
  }
  MPI_Allreduce(local, global, 3, MPI_DOUBLE, MPI_SUM, comm_);
  const double nodes = std::max(global[2], 1.0);
  const double u_rms = std::sqrt(global[0] / (dim_ * nodes)), p_rms = std::sqrt(global[1] / nodes);
  velocity_scale_ = u_rms > 0.0 ? u_rms : 1.0;
  pressure_scale_ = std::max(p_rms, rho_ * velocity_scale_ * velocity_scale_);
  if (!(pressure_scale_ > 0.0)) pressure_scale_ = 1.0;
  if (scheme_) scheme_->begin_step(fixed_point::Vector(comm_, static_cast<Eigen::Index>(w0.getLocalLength())));
}

void SplitRelaxation::update(la::Vector& w, const la::Vector& dw) {
  if (!scheme_) {
    w.update(1.0, dw, 1.0);
    return;
  }
  const int nc = dim_ + 1;
  const auto n = static_cast<Eigen::Index>(w.getLocalLength());
  fixed_point::Vector x(comm_, n), x_tilde(comm_, n);
  auto wv = w.getDataNonConst(0);
  auto dv = dw.getData(0);
  auto scale = [&](Eigen::Index i) { return static_cast<int>(i) % nc == dim_ ? pressure_scale_ : velocity_scale_; };
  for (Eigen::Index i = 0; i < n; ++i) {
    x.local()[i] = wv[i] / scale(i);
    x_tilde.local()[i] = (wv[i] + dv[i]) / scale(i);
  }
  scheme_->accelerate(x, x_tilde);
  for (Eigen::Index i = 0; i < n; ++i) wv[i] = x.local()[i] * scale(i);
}

}  // namespace fsilab::unified
