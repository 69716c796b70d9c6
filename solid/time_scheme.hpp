#pragma once
/// The generalized-alpha family for M a + f_int(u) = f_ext (Chung & Hulbert 1993), with
/// Newmark's update of u and v:
///
///   u_{n+1} = u_n + dt v_n + dt^2 ((1/2 - beta) a_n + beta a_{n+1})
///   v_{n+1} = v_n + dt ((1 - gamma) a_n + gamma a_{n+1})
///   M a_{n+1-alpha_m} + f_int(u_{n+1-alpha_f}) = f_ext,  x_{n+1-alpha} = (1-alpha) x_{n+1} + alpha x_n
///
/// Members, all second order:
///   newmark    alpha_m = alpha_f = 0, beta 1/4, gamma 1/2: the trapezoidal rule; conserves
///              the energy 1/2 v.M v + 1/2 u.K u exactly in the linear case;
///   midpoint   alpha_m = alpha_f = 1/2 (generalized-alpha at rho_inf = 1): forces at the
///              midpoint, no numerical dissipation at any frequency;
///   generalized-alpha(rho_inf)  alpha_m = (2 rho - 1)/(rho + 1), alpha_f = rho/(rho + 1),
///              beta = (1 - alpha_m + alpha_f)^2 / 4, gamma = 1/2 - alpha_m + alpha_f: damps the
///              highest frequencies to the spectral radius rho_inf, the low ones hardly at all.

#include <stdexcept>
#include <string>

namespace fsilab::solid {

struct TimeScheme {
  std::string name;
  double alpha_m = 0.0, alpha_f = 0.0, beta = 0.25, gamma = 0.5;

  static TimeScheme newmark() { return {"newmark", 0.0, 0.0, 0.25, 0.5}; }
  static TimeScheme midpoint() { return {"midpoint", 0.5, 0.5, 0.25, 0.5}; }
  static TimeScheme generalized_alpha(double rho_infinity) {
    if (!(rho_infinity >= 0.0 && rho_infinity <= 1.0))
      throw std::invalid_argument("generalized-alpha: rho_infinity must be in [0, 1]");
    const double am = (2.0 * rho_infinity - 1.0) / (rho_infinity + 1.0), af = rho_infinity / (rho_infinity + 1.0);
    return {"generalized-alpha", am, af, 0.25 * (1.0 - am + af) * (1.0 - am + af), 0.5 - am + af};
  }
  /// By case-file name ("newmark", "midpoint", "generalized-alpha").
  static TimeScheme by_name(const std::string& name, double rho_infinity = 1.0) {
    if (name == "newmark") return newmark();
    if (name == "midpoint") return midpoint();
    if (name == "generalized-alpha") return generalized_alpha(rho_infinity);
    throw std::invalid_argument("unknown time scheme '" + name + "': expected newmark, midpoint or generalized-alpha");
  }
};

}  // namespace fsilab::solid
