#pragma once
/// The solid stress of the unified continuum as a state carried per cell (paper §3.3).
///
/// Two paths, integrated with the midpoint rule of the cG(1)cG(0) step, given the velocity
/// gradient L = grad U of the step (at the midpoint, on the mesh that moves with the solid):
///
///  (a) rate form, paper eq. (7): the upper-convected rate of the solid stress,
///        D_t tau = 2 mu eps(U) + L tau + tau L^T,
///      which is exactly the rate of the neo-Hookean stress mu (B - I), B = F F^T;
///  (b) deformation gradient: D_t F = L F, integrated by the Cayley (midpoint) map
///        (I - k L / 2) F^n = (I + k L / 2) F^{n-1},
///      after which any hyperelastic law gives the Cauchy stress sigma = P(F) F^T / J — the way
///      to carry the benchmark's St. Venant–Kirchhoff law, which has no simple rate form.
///
/// Both are second order in k; for a motion with constant nilpotent L (simple shear) both
/// are exact. The midpoint rule keeps (b) free of drift in det F for isochoric motions only up
/// to O(k^2); the unified solver's pressure takes the volumetric part.

#include "solid/material.hpp"

#include <Eigen/Dense>

#include <variant>

namespace fsilab::unified {

template <int D>
using Tensor2 = Eigen::Matrix<double, D, D>;

/// The operator tau -> L tau + tau L^T as a D^2 x D^2 matrix on vec(tau) (row-major,
/// index i * D + j): the convected part of the rate form.
template <int D>
Eigen::Matrix<double, D * D, D * D> convected_operator(const Tensor2<D>& L) {
  constexpr int N = D * D;
  Eigen::Matrix<double, N, N> op = Eigen::Matrix<double, N, N>::Zero();
  for (int i = 0; i < D; ++i)
    for (int j = 0; j < D; ++j)
      for (int m = 0; m < D; ++m) {
        op(i * D + j, m * D + j) += L(i, m);  // (L t)_ij = L_im t_mj
        op(i * D + j, i * D + m) += L(j, m);  // (t L^T)_ij = t_im L_jm
      }
  return op;
}

template <int D>
Eigen::Matrix<double, D * D, 1> flatten(const Tensor2<D>& t) {
  Eigen::Matrix<double, D * D, 1> v;
  for (int i = 0; i < D; ++i)
    for (int j = 0; j < D; ++j) v[i * D + j] = t(i, j);
  return v;
}
template <int D>
Tensor2<D> unflatten(const Eigen::Matrix<double, D * D, 1>& v) {
  Tensor2<D> t;
  for (int i = 0; i < D; ++i)
    for (int j = 0; j < D; ++j) t(i, j) = v[i * D + j];
  return t;
}

/// One midpoint step of the rate form (7): solves
///   (tau_n - tau_o)/k = 2 mu sym(L) + L tau_m + tau_m L^T,  tau_m = (tau_n + tau_o)/2,
/// a linear system in tau_n (D^2 unknowns), (I - k/2 op(L)) vec tau_n = vec rhs. The
/// factorization is kept: the Newton tangent of the rate form (rate_form_cell.hpp) solves
/// with the same matrix.
template <int D>
struct RateStressStep {
  static constexpr int N = D * D;
  Eigen::PartialPivLU<Eigen::Matrix<double, N, N>> lu;
  Tensor2<D> tau_new;

  RateStressStep(const Tensor2<D>& tau_old, const Tensor2<D>& L, double mu, double k)
      : lu(Eigen::Matrix<double, N, N>(Eigen::Matrix<double, N, N>::Identity() - 0.5 * k * convected_operator<D>(L))) {
    const Tensor2<D> rhs = tau_old + k * (mu * (L + L.transpose()) + 0.5 * (L * tau_old + tau_old * L.transpose()));
    tau_new = unflatten<D>(lu.solve(flatten<D>(rhs)));
  }
};

template <int D>
Tensor2<D> advance_rate_stress(const Tensor2<D>& tau_old, const Tensor2<D>& L, double mu, double k) {
  return RateStressStep<D>(tau_old, L, mu, k).tau_new;
}

/// One Cayley (midpoint) step of D_t F = L F.
template <int D>
Tensor2<D> advance_deformation_gradient(const Tensor2<D>& F_old, const Tensor2<D>& L, double k) {
  const Tensor2<D> I = Tensor2<D>::Identity();
  return (I - 0.5 * k * L).partialPivLu().solve((I + 0.5 * k * L) * F_old);
}

/// Cauchy stress sigma = P(F) F^T / det F of a hyperelastic law.
template <int D>
Tensor2<D> cauchy_stress(const solid::Material& law, const Tensor2<D>& F) {
  const Tensor2<D> P = std::visit([&](const auto& m) { return m.template stress<D>(F); }, law);
  return P * F.transpose() / F.determinant();
}

}  // namespace fsilab::unified
