#pragma once
/// The pressure of an incompressible solid cell of the unified continuum
/// (`unified.solid_incompressible`; DESIGN §3.4, the paper's leaflets).
///
/// The solid then shares the continuum's pressure and its constraint, as the fluid does:
/// its stress is a deviatoric law minus p I (solid_cell.hpp carries the deviatoric part, this
/// kernel the rest). On the reference cell K_0, with F̄ = (F^{n-1} + F^n)/2 the midpoint of the
/// step and cof F̄ = J̄ F̄^{-T}:
///   momentum    r_i += -|K_0| p̄ cof(F̄) grad_X phi_i            (first Piola -p J F^{-T}),
///   continuity  r_q  = (q, cof(F̄) : grad_X Ū)_K0                 (J tr(F^{-1} grad_X u) = div u = 0)
///                    + delta1 (grad q, grad (P^n - P^{n-1}))_K̄   (pressure stabilization),
/// with p̄ the cell mean of P^n (the fluid's pressure is P^n too, constant over the step).
/// The midpoint is where the step's velocity acts: in 2D det(F^{n-1} + s k grad_X Ū) is
/// quadratic in s, so k cof(F̄) : grad_X Ū = det F^n - det F^{n-1} exactly: summed over the
/// pressure rows of a body that holds its rows alone, the constraint keeps its volume to the
/// solver's tolerance (in 3D up to k^3 det(grad_X Ū)/4 a cell); each cell's det F only weakly
/// (one constraint per vertex).
///
/// delta1 is the fluid's (gls_cell.hpp) with zero convective velocity — the mesh moves with
/// the material, U - M = 0 — and the elastic stiffness of the step as the viscosity:
///   delta1 = kappa1 / rho_s (k^-2 + (kappa_nu nu_s h^-2)^2)^(-1/2),  nu_s = k mu_s / (2 rho_s),
/// since over a step the stress grows by k/2 mu_s grad Ū (the tangent's elastic term), h the
/// reference cell's diameter, and kappa_nu = 12: Franca & Frey's diffusive limit
/// tau = m_k h^2 / (4 nu) with m_k = 1/3 for linear elements. The viscous limit matters: the
/// bare kappa1 k / rho_s outweighs the Schur complement of a stiff solid by (k c_s / h)^2 (5e5
/// in FSI1 at dt 0.25) and the constraint is then lost to the stabilization; with it
/// delta1 -> kappa1 h^2 / (12 mu_eff), mu_eff = k mu_s / 2, the Brezzi–Pitkäranta scale of the
/// step. A smaller delta1 keeps each cell's volume better and the pressure less smooth; on the
/// coarse FSI1 meshes (levels 0-1) the flag's deflection depends on it by percents. Its GLS
/// residual keeps only grad p, as the fluid's drops the time derivative and diffusion (a P1
/// cell's stress is constant, so div tau_dev vanishes in it). At a vertex on the interface the
/// fluid cells' far larger delta1 shares the pressure row, so the solid's cells there keep
/// their volume less well than the solid's inside.
/// Unlike the fluid it acts on the pressure's increment over the step: the fluid's form
/// delta1 (grad q, grad P^n) would let the volume creep at the rate delta1 Lap(P) for as long
/// as a load stands (the deviatoric law has no volumetric stiffness to stop it), the
/// increment's form moves it by k delta1 Lap(P^n - P^0) in all, O(h^2) for a smooth pressure.
/// Both forms sum to zero over the pressure rows, so the total volume is kept either way (on
/// the loaded block of tests/test_unified_incompressible_mpi.cpp, 12 steps, the median cell's
/// |det F - 1| is 6e-3 with the increment, 2e-2 with P^n).
///
/// The Newton tangent is exact: it differentiates cof F̄ and J̄ C̄^{-1} (the pull-back of the
/// stabilization's metric) through F̄ = F^{n-1} + k/2 grad_X Ū.

#include "unified/solid_cell.hpp"

#include <Eigen/Dense>

#include <cmath>

namespace fsilab::unified {

/// The midpoint geometry of the step and its derivatives in F̄.
template <int D>
struct MidpointGeometry {
  using Tensor = Eigen::Matrix<double, D, D>;
  Tensor F_inv, H, cof, C_inv;  ///< F̄^{-1}, F̄^{-T}, J̄ F̄^{-T}, F̄^{-1} F̄^{-T}
  double J = 1.0;

  explicit MidpointGeometry(const Tensor& F_bar)
      : F_inv(F_bar.inverse()), H(F_inv.transpose()), C_inv(F_inv * F_inv.transpose()), J(F_bar.determinant()) {
    cof = J * H;
  }
  /// d(cof F)_{aI} / dF_{bL} = J (H_aI H_bL - H_aL H_bI).
  double d_cof(int a, int I, int b, int L) const { return J * (H(a, I) * H(b, L) - H(a, L) * H(b, I)); }
  /// d(J C^{-1})_{IK} / dF_{bL} = J (F^{-1}_Lb C^{-1}_IK - F^{-1}_Ib C^{-1}_LK - C^{-1}_IL F^{-1}_Kb).
  double d_metric(int I, int K, int b, int L) const {
    return J * (F_inv(L, b) * C_inv(I, K) - F_inv(I, b) * C_inv(L, K) - C_inv(I, L) * F_inv(K, b));
  }
};

/// delta1 of a solid cell (see above): shear modulus mu, reference diameter h.
inline double solid_delta1(double kappa1, double rho, double mu, double h, double k) {
  constexpr double kappa_nu = 12.0;
  const double viscous = kappa_nu * k * mu / (2.0 * rho * h * h);
  return kappa1 / rho / std::sqrt(1.0 / (k * k) + viscous * viscous);
}

/// Adds the pressure terms of an incompressible solid cell: the tangent to Ae and minus the
/// residual to be, in the continuum's layout (dof = vertex * (D+1) + component). `p`, `p_old`:
/// P^n (the iterate) and P^{n-1} at the vertices. The caller has checked det F^n > 0.
template <int D>
void add_solid_pressure(const SolidCellData<D>& cell, const Eigen::Matrix<double, D + 1, 1>& p,
                        const Eigen::Matrix<double, D + 1, 1>& p_old, double k, double delta1,
                        ElementMatrix<(D + 1) * (D + 1)>& Ae, ElementVector<(D + 1) * (D + 1)>& be) {
  constexpr int Nodes = D + 1, C = D + 1;
  using Tensor = Eigen::Matrix<double, D, D>;
  const auto& G0 = cell.G0;
  const double V0 = cell.volume0, h = 0.5 * k;    // dF̄/d(grad_X Ū) = k/2
  const Tensor grad_w = cell.w.transpose() * G0;  // grad_X Ū
  const MidpointGeometry<D> g(cell.F_old + h * grad_w);
  const Tensor metric = g.J * g.C_inv;
  const double p_mean = p.mean();
  const Eigen::Matrix<double, D, 1> grad_dp = G0.transpose() * (p - p_old);  // grad_X (P^n - P^{n-1})
  const Eigen::Matrix<double, Nodes, D> cof_G = G0 * g.cof.transpose();      // row i: cof grad_X phi_i
  const double divergence = g.cof.cwiseProduct(grad_w).sum();                // J tr(F̄^{-1} grad_X Ū)

  // The continuity row's derivatives through F̄, per (b, L): of cof : grad_X Ū, and of the
  // stabilization's metric against grad_X dp (for each test vertex i).
  Tensor d_divergence = Tensor::Zero();
  Eigen::Matrix<double, Nodes, D* D> d_stab = Eigen::Matrix<double, Nodes, D * D>::Zero();
  for (int b = 0; b < D; ++b)
    for (int L = 0; L < D; ++L)
      for (int I = 0; I < D; ++I)
        for (int K = 0; K < D; ++K) {
          d_divergence(b, L) += grad_w(I, K) * g.d_cof(I, K, b, L);
          const double m = g.d_metric(I, K, b, L) * grad_dp[K];
          for (int i = 0; i < Nodes; ++i) d_stab(i, b * D + L) += G0(i, I) * m;
        }

  for (int i = 0; i < Nodes; ++i) {
    const double stab = delta1 * V0 * G0.row(i).dot(metric * grad_dp);
    for (int a = 0; a < D; ++a) be[i * C + a] += V0 * p_mean * cof_G(i, a);
    be[i * C + D] -= V0 / Nodes * divergence + stab;
    for (int j = 0; j < Nodes; ++j) {
      Ae(i * C + D, j * C + D) += delta1 * V0 * G0.row(i).dot(metric * G0.row(j).transpose());
      for (int b = 0; b < D; ++b) {
        Ae(i * C + b, j * C + D) -= V0 / Nodes * cof_G(i, b);
        double geometric = 0.0, stab_geometric = 0.0;
        for (int L = 0; L < D; ++L) {
          geometric += d_divergence(b, L) * G0(j, L);
          stab_geometric += d_stab(i, b * D + L) * G0(j, L);
        }
        Ae(i * C + D, j * C + b) += V0 / Nodes * (cof_G(j, b) + h * geometric) + delta1 * V0 * h * stab_geometric;
        for (int a = 0; a < D; ++a) {
          double s = 0.0;
          for (int I = 0; I < D; ++I)
            for (int L = 0; L < D; ++L) s += G0(i, I) * g.d_cof(a, I, b, L) * G0(j, L);
          Ae(i * C + a, j * C + b) -= V0 * p_mean * h * s;
        }
      }
    }
  }
}

}  // namespace fsilab::unified
