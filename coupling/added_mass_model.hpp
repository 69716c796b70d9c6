#pragma once
/// The added-mass model problem of Dirichlet–Neumann coupling (Causin, Gerbeau & Nobile,
/// CMAME 194, 2005), small enough to compute by hand and to run under every strategy.
///
/// A 2D channel [0, L] × [0, R] of inviscid incompressible fluid (density ρ_f) whose wall
/// y = R is a generalized string (Formaggia et al. 2001): mass m_s = ρ_s h_s per unit area,
/// a spring a = E h_s / ((1 − ν²) R²) (the hoop stiffness of the tube it stands for) and a
/// tension b = G h_s, fixed at both ends. The inlet pressure p_in(t) drives it; the outlet is
/// at zero pressure; the axis y = 0 is a symmetry line.
///
/// In the wall's sine modes w(x, t) = Σ_i w_i(t) sin(iπx/L) everything is diagonal. The
/// potential flow that an accelerating wall mode drives has the wall pressure
///   p_i = −m_a,i ẅ_i,  m_a,i = ρ_f L / (iπ tanh(iπR/L)),
/// the *added mass* of mode i: the fluid cannot store energy, only inertia. The rigid-wall
/// pressure p_in (1 − x/L) loads mode i with f_i = 2 p_in / (iπ). Each mode is then
///   m_s ẅ_i + k_i w_i = −m_a,i ẅ_i + f_i,   k_i = a + b (iπ/L)²,
/// integrated by the trapezoidal Newmark rule (β = 1/4, γ = 1/2: energy-conserving).
///
/// One Dirichlet–Neumann pass H: the fluid sees the wall at x = w^{n+1} (so ẅ from Newmark),
/// the solid answers the fluid's pressure. H is affine with the diagonal slope
///   dH_i/dx_i = −σ_i,   σ_i = m_a,i / (m_s + β k_i dt²),
/// so the undamped iteration converges iff σ_1 < 1 (mode 1 has the largest added mass), and
/// the critical density ratio below which it fails is, for dt → 0,
///   ρ_s/ρ_f = L / (π h_s tanh(πR/L)).
/// A small dt makes it worse: the stiffness term β k dt² fades. Constant relaxation ω
/// contracts mode i by |1 − ω (1 + σ_i)|: best ω* = 2 / (2 + σ_1 + σ_N) with the rate
/// (σ_1 − σ_N) / (2 + σ_1 + σ_N). The monolithic step solves (m_s + m_a,i) ẅ + k_i w = f_i at
/// once and is unconditionally stable.

#include <Eigen/Core>

#include <nlohmann/json.hpp>

namespace fsilab::coupling {

struct AddedMassModelParameters {
  double length = 0.05, height = 0.005, wall_thickness = 1e-3;  // m
  double fluid_density = 1000.0, density_ratio = 1.2;           // ρ_s = ratio · ρ_f
  double youngs_modulus = 3e5, poisson_ratio = 0.3;             // Pa, -
  int modes = 32;
  // The inlet pulse: p_in ramps up over `ramp`, holds `pressure` until `duration`, ramps down.
  double pressure = 1333.2, duration = 3e-3, ramp = 1e-4;  // Pa, s, s

  /// Reads the case's `model` section (every key present: the schema filled the defaults).
  static AddedMassModelParameters from_json(const nlohmann::json& model);
};

/// What the model predicts for a time step dt, before anything runs.
struct AddedMassPrediction {
  double sigma_max = 0.0, sigma_min = 0.0;         ///< σ_1 and σ_N: the slopes of H
  double critical_density_ratio = 0.0;             ///< σ_1 = 1 at this dt
  double critical_density_ratio_dt0 = 0.0;         ///< the same for dt → 0
  double optimal_omega = 0.0, optimal_rate = 0.0;  ///< constant relaxation at its best
  /// Spectral radius of one explicit step (one pass per step from the predictor of the given
  /// order), the largest over the modes: above 1 the explicit scheme grows without bound.
  double explicit_amplification = 0.0;

  nlohmann::json to_json() const;
};

/// The modal wall and its fluid, stepped one time step at a time. State: (w, v, a) per mode
/// at t_n.
class AddedMassModel {
 public:
  AddedMassModel(const AddedMassModelParameters& parameters, double dt);

  int modes() const { return static_cast<int>(added_mass_.size()); }
  double time() const { return t_; }
  const Eigen::VectorXd& displacement() const { return w_; }

  /// One Dirichlet–Neumann pass for the step t_n → t_n + dt: the wall at x (modal
  /// displacements at t_{n+1}) loads the fluid, the wall answers the fluid's pressure.
  Eigen::VectorXd pass(const Eigen::VectorXd& x) const;
  /// The monolithic step: fluid and wall solved together.
  Eigen::VectorXd monolithic_step() const;
  /// Accepts w^{n+1} and moves to t_{n+1}.
  void advance(const Eigen::VectorXd& w_next);

  /// The wall displacement at x = L/2.
  double midpoint_displacement() const;
  /// ½ Σ (m_s + m_a,i) v_i² + ½ Σ k_i w_i² (per unit depth, over the modes' norm L/2): what
  /// the monolithic trapezoidal step conserves once the inlet pulse is over.
  double energy() const;

  AddedMassPrediction predict(int predictor_order) const;

 private:
  double inlet_pressure(double t) const;
  Eigen::VectorXd predicted_displacement() const;  ///< u* of Newmark
  Eigen::VectorXd load(double t) const;

  AddedMassModelParameters p_;
  double dt_, beta_ = 0.25, gamma_ = 0.5;
  double wall_mass_;
  Eigen::VectorXd added_mass_, stiffness_;
  Eigen::VectorXd w_, v_, a_;
  double t_ = 0.0;
};

}  // namespace fsilab::coupling
