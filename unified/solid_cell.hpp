#pragma once
/// The momentum balance of a solid cell of the unified continuum, in the velocity unknown of
/// the cG(1)cG(0) step.
///
/// In a solid cell the mesh moves with the material (M = U), so the cell's vertices are
/// material points and its deformation gradient is the constant F of a P1 map. F is the cell's
/// stress state (DESIGN §3.4 path (b)): with Ū the midpoint velocity the vertices move by
/// x^n = x^{n-1} + k Ū, which is the exact integral of D_t F = (grad U) F over the step,
///   F^n = F^{n-1} + k grad_X Ū,
/// so the state never drifts from the geometry. Any law of solid/material.hpp then gives
/// the first Piola stress; the momentum balance is written on the reference cell (the mass
/// rho_s |K_0| is conserved exactly), with the stress of the step the trapezoidal mean
/// P̄ = (P(F^{n-1}) + P(F^n)) / 2 — the same trapezoidal rule the velocity is integrated with,
/// so that a linear elastic cell conserves energy:
///   r_i = rho_s (U^n - U^{n-1})/k (phi_i)_K0 + |K_0| P̄ grad_X phi_i,
/// and its Newton tangent in Ū,  2 rho_s/k M_0 + k/2 |K_0| grad_X phi_i : A(F^n) : grad_X phi_j.
///
/// In the steady solve (`steady`) the same cell is the static balance |K_0| P(F^n) grad_X phi_i
/// = weight: no inertia, the stress the new one, and Ū read as the displacement of the solve
/// over k (x^n = x^{n-1} + k Ū); its tangent k |K_0| grad_X phi_i : A(F^n) : grad_X phi_j.
///
/// The volumetric response is the law's own (the Turek–Hron St. Venant–Kirchhoff with
/// nu_s = 0.4 is modelled as it is); the continuum's pressure belongs to the fluid. With an
/// incompressible solid the law passed here is a deviatoric one and solid_pressure.hpp adds
/// the pressure and the constraint.

#include "core/assembler.hpp"
#include "solid/material.hpp"

#include <Eigen/Dense>

#include <variant>

namespace fsilab::unified {

template <int D>
struct SolidCellData {
  Eigen::Matrix<double, D + 1, D> G0;        ///< P1 gradients on the reference (undeformed) cell
  double volume0 = 0.0;                      ///< |K_0|
  Eigen::Matrix<double, D, D> F_old;         ///< F^{n-1}
  Eigen::Matrix<double, D + 1, D> w, u_old;  ///< Ū and U^{n-1} at the vertices
};

/// F^n of the iterate.
template <int D>
Eigen::Matrix<double, D, D> solid_cell_F(const SolidCellData<D>& cell, double k) {
  return cell.F_old + k * cell.w.transpose() * cell.G0;  // (grad_X w)_aJ = sum_i w_ia G0_iJ
}

/// The stress of a solid cell over the step: the first Piola stress at both ends and the
/// derivative of the new one in F^n (D^2 x D^2, index solid::flat). A hyperelastic law gives
/// it from F alone (path (b)); the rate form (7) from its carried stress (rate_form_cell.hpp).
template <int D>
struct SolidStressResponse {
  Eigen::Matrix<double, D, D> P_old, P_new;
  Eigen::Matrix<double, D * D, D * D> A;  ///< dP(F^n) / dF^n
};

/// Path (b): the law evaluated at F^{n-1} and at the iterate's F^n.
template <int D>
SolidStressResponse<D> hyperelastic_response(const SolidCellData<D>& cell, const solid::Material& law, double k) {
  const Eigen::Matrix<double, D, D> F = solid_cell_F(cell, k);
  return std::visit(
      [&](const auto& m) {
        return SolidStressResponse<D>{m.template stress<D>(cell.F_old), m.template stress<D>(F),
                                      m.template tangent<D>(F)};
      },
      law);
}

/// Adds the Newton tangent to Ae and minus the residual to be, in the (D+1)-component layout
/// of the continuum (dof = vertex * (D+1) + component; the pressure rows are left alone).
/// `gravity`: body force per unit mass (D values), may be zero. The caller has checked that
/// the iterate does not invert the cell.
template <int D>
void add_solid_cell(const SolidCellData<D>& cell, const SolidStressResponse<D>& response, double rho, double k,
                    const Eigen::Matrix<double, D, 1>& gravity, ElementMatrix<(D + 1) * (D + 1)>& Ae,
                    ElementVector<(D + 1) * (D + 1)>& be, bool steady = false) {
  constexpr int Nodes = D + 1, C = D + 1;
  const auto& A = response.A;
  const double new_weight = steady ? 1.0 : 0.5;  // of P(F^n) in the step's stress
  const Eigen::Matrix<double, D, D> P_mean = new_weight * response.P_new + (1.0 - new_weight) * response.P_old;
  const auto& G0 = cell.G0;
  const double V0 = cell.volume0;
  // The P1 mass matrix of a simplex: |K| (1 + delta_ij) / ((D+1)(D+2)).
  const double m_diag = 2.0 * V0 / ((D + 1) * (D + 2)), m_off = V0 / ((D + 1) * (D + 2));
  const double inertia = steady ? 0.0 : 2.0 * rho / k;  // rho (U^n - U^{n-1})/k = 2 rho/k (Ū - U^{n-1})
  const Eigen::Matrix<double, Nodes, D> dw = cell.w - cell.u_old;
  const Eigen::Matrix<double, 1, D> dw_sum = dw.colwise().sum();
  const Eigen::Matrix<double, Nodes, D> stress_force = V0 * G0 * P_mean.transpose();  // row i: P̄ grad_X phi_i

  for (int i = 0; i < Nodes; ++i) {
    for (int a = 0; a < D; ++a) {
      const double inertial = inertia * (m_off * dw_sum[a] + (m_diag - m_off) * dw(i, a));
      const double weight = rho * gravity[a] * V0 / Nodes;
      be[i * C + a] -= inertial + stress_force(i, a) - weight;
    }
    for (int j = 0; j < Nodes; ++j) {
      const double m = inertia * (i == j ? m_diag : m_off);
      for (int a = 0; a < D; ++a) {
        Ae(i * C + a, j * C + a) += m;
        for (int b = 0; b < D; ++b) {
          double s = 0.0;
          for (int J = 0; J < D; ++J)
            for (int L = 0; L < D; ++L) s += G0(i, J) * A(solid::flat<D>(a, J), solid::flat<D>(b, L)) * G0(j, L);
          Ae(i * C + a, j * C + b) += new_weight * k * V0 * s;
        }
      }
    }
  }
}

/// Path (b) in one call. Returns false (and adds nothing) if the iterate inverts the cell,
/// det F^n <= 0, which the caller reports for all ranks at once.
template <int D>
bool add_solid_cell(const SolidCellData<D>& cell, const solid::Material& law, double rho, double k,
                    const Eigen::Matrix<double, D, 1>& gravity, ElementMatrix<(D + 1) * (D + 1)>& Ae,
                    ElementVector<(D + 1) * (D + 1)>& be) {
  if (solid_cell_F(cell, k).determinant() <= 0.0) return false;
  add_solid_cell<D>(cell, hyperelastic_response<D>(cell, law, k), rho, k, gravity, Ae, be);
  return true;
}

}  // namespace fsilab::unified
