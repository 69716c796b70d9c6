#include "coupling/added_mass_model.hpp"

#include "coupling/predictor.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>

namespace fsilab::coupling {

namespace {

constexpr double pi = 3.14159265358979323846;

}  // namespace

AddedMassModelParameters AddedMassModelParameters::from_json(const nlohmann::json& model) {
  AddedMassModelParameters p;
  p.length = model.at("length");
  p.height = model.at("height");
  p.wall_thickness = model.at("wall_thickness");
  p.fluid_density = model.at("fluid_density");
  p.density_ratio = model.at("density_ratio");
  p.youngs_modulus = model.at("youngs_modulus");
  p.poisson_ratio = model.at("poisson_ratio");
  p.modes = model.at("modes");
  p.pressure = model.at("pressure");
  p.duration = model.at("duration");
  p.ramp = model.at("ramp");
  return p;
}

nlohmann::json AddedMassPrediction::to_json() const {
  return {{"sigma_max", sigma_max},
          {"sigma_min", sigma_min},
          {"critical_density_ratio", critical_density_ratio},
          {"critical_density_ratio_dt0", critical_density_ratio_dt0},
          {"optimal_omega", optimal_omega},
          {"optimal_rate", optimal_rate},
          {"explicit_amplification", explicit_amplification}};
}

AddedMassModel::AddedMassModel(const AddedMassModelParameters& parameters, double dt)
    : p_(parameters), dt_(dt), wall_mass_(p_.density_ratio * p_.fluid_density * p_.wall_thickness) {
  const double E = p_.youngs_modulus, nu = p_.poisson_ratio, h = p_.wall_thickness;
  const double spring = E * h / ((1.0 - nu * nu) * p_.height * p_.height);
  const double tension = E / (2.0 * (1.0 + nu)) * h;
  added_mass_.resize(p_.modes);
  stiffness_.resize(p_.modes);
  for (int i = 0; i < p_.modes; ++i) {
    const double kx = (i + 1) * pi / p_.length;  // wavenumber of mode i + 1
    added_mass_[i] = p_.fluid_density / (kx * std::tanh(kx * p_.height));
    stiffness_[i] = spring + tension * kx * kx;
  }
  w_ = v_ = a_ = Eigen::VectorXd::Zero(p_.modes);  // at rest: the pulse starts from zero
}

double AddedMassModel::inlet_pressure(double t) const {
  if (t <= 0.0 || t >= p_.duration + p_.ramp) return 0.0;
  if (t < p_.ramp) return p_.pressure * t / p_.ramp;
  if (t > p_.duration) return p_.pressure * (p_.duration + p_.ramp - t) / p_.ramp;
  return p_.pressure;
}

Eigen::VectorXd AddedMassModel::load(double t) const {
  Eigen::VectorXd f(modes());
  for (int i = 0; i < modes(); ++i) f[i] = 2.0 * inlet_pressure(t) / ((i + 1) * pi);
  return f;
}

Eigen::VectorXd AddedMassModel::predicted_displacement() const {
  return w_ + dt_ * v_ + dt_ * dt_ * (0.5 - beta_) * a_;
}

Eigen::VectorXd AddedMassModel::pass(const Eigen::VectorXd& x) const {
  const double c = 1.0 / (beta_ * dt_ * dt_);
  const Eigen::VectorXd u_star = predicted_displacement();
  // The fluid: the wall moves to x, so it accelerates by c (x − u*), and the fluid pushes back.
  const Eigen::VectorXd pressure = load(t_ + dt_) - added_mass_.cwiseProduct(c * (x - u_star));
  // The wall: m_s ẅ + k w = pressure with ẅ = c (w − u*).
  return ((pressure + wall_mass_ * c * u_star).array() / (wall_mass_ * c + stiffness_.array())).matrix();
}

Eigen::VectorXd AddedMassModel::monolithic_step() const {
  const double c = 1.0 / (beta_ * dt_ * dt_);
  const Eigen::ArrayXd mass = wall_mass_ + added_mass_.array();
  const Eigen::ArrayXd rhs = load(t_ + dt_).array() + mass * c * predicted_displacement().array();
  return (rhs / (mass * c + stiffness_.array())).matrix();
}

void AddedMassModel::advance(const Eigen::VectorXd& w_next) {
  const Eigen::VectorXd a_next = (w_next - predicted_displacement()) / (beta_ * dt_ * dt_);
  v_ += dt_ * ((1.0 - gamma_) * a_ + gamma_ * a_next);
  a_ = a_next;
  w_ = w_next;
  t_ += dt_;
}

double AddedMassModel::midpoint_displacement() const {
  double w = 0.0;
  for (int i = 0; i < modes(); ++i) w += w_[i] * std::sin((i + 1) * pi / 2.0);
  return w;
}

double AddedMassModel::energy() const {
  const double norm = p_.length / 2.0;  // ∫ sin² over the wall
  const Eigen::ArrayXd mass = wall_mass_ + added_mass_.array();
  return 0.5 * norm * ((mass * v_.array().square()).sum() + (stiffness_.array() * w_.array().square()).sum());
}

AddedMassPrediction AddedMassModel::predict(int predictor_order) const {
  AddedMassPrediction out;
  const double beta_k_dt2 = beta_ * stiffness_[0] * dt_ * dt_;
  const Eigen::ArrayXd sigma = added_mass_.array() / (wall_mass_ + beta_ * stiffness_.array() * dt_ * dt_);
  out.sigma_max = sigma.maxCoeff();
  out.sigma_min = sigma.minCoeff();
  // σ_1 = 1 ⇔ ρ_s h_s + β k_1 dt² = m_a,1 (k_1 holds no ρ_s).
  const double rho_h = p_.fluid_density * p_.wall_thickness;
  out.critical_density_ratio = std::max(0.0, (added_mass_[0] - beta_k_dt2) / rho_h);
  out.critical_density_ratio_dt0 = added_mass_[0] / rho_h;
  out.optimal_omega = 2.0 / (2.0 + out.sigma_max + out.sigma_min);
  out.optimal_rate = (out.sigma_max - out.sigma_min) / (2.0 + out.sigma_max + out.sigma_min);

  // One explicit step of one mode without load is linear in s = (w, v, a, w_{n−1}, w_{n−2}):
  // predictor x0 from the last displacements, one pass, Newmark update, shift. Its matrix's
  // spectral radius, mode by mode.
  const double c = 1.0 / (beta_ * dt_ * dt_);
  const std::array<double, 3> lagrange = extrapolation_weights(predictor_order);  // the run's own predictor
  for (int i = 0; i < modes(); ++i) {
    Eigen::Matrix<double, 5, 5> step;
    for (int j = 0; j < 5; ++j) {
      Eigen::Matrix<double, 5, 1> s = Eigen::Matrix<double, 5, 1>::Zero();
      s[j] = 1.0;
      const double u_star = s[0] + dt_ * s[1] + dt_ * dt_ * (0.5 - beta_) * s[2];
      const double x0 = lagrange[0] * s[0] + lagrange[1] * s[3] + lagrange[2] * s[4];
      const double pressure = -added_mass_[i] * c * (x0 - u_star);
      const double w = (pressure + wall_mass_ * c * u_star) / (wall_mass_ * c + stiffness_[i]);
      const double a = c * (w - u_star);
      Eigen::Matrix<double, 5, 1> next;
      next << w, s[1] + dt_ * ((1.0 - gamma_) * s[2] + gamma_ * a), a, s[0], s[3];
      step.col(j) = next;
    }
    const double radius = step.eigenvalues().cwiseAbs().maxCoeff();
    out.explicit_amplification = std::max(out.explicit_amplification, radius);
  }
  return out;
}

}  // namespace fsilab::coupling
