#pragma once
/// The P1–P1 GLS cG(1)cG(0) cell kernel of the incompressible Navier–Stokes equations on a
/// moving mesh (navier_stokes.hpp states the scheme). It is shared by the fluid solver and by
/// the unified continuum, whose fluid cells are exactly these cells, so that the two strategies
/// discretize the fluid alike (DESIGN §2).
///
/// Unknowns per vertex: (Ū_1..Ū_D, P), Ū the midpoint velocity. The kernel adds the Newton (or
/// Picard) linearization at the iterate w = Ū: A(w) and b(w) with A(w) w - b(w) the nonlinear
/// residual of the cell.

#include "core/assembler.hpp"
#include "core/lagrange.hpp"
#include "fluid/fluid_parameters.hpp"

#include <Eigen/Dense>

#include <cmath>
#include <vector>

namespace fsilab::fluid {

/// One cell's geometry and nodal data, rows = vertices.
template <int D>
struct FluidCellData {
  Eigen::Matrix<double, D + 1, D> G;            ///< P1 gradients on the current configuration
  double abs_det = 0.0;                         ///< |det J| of the reference-to-cell map
  double h = 0.0;                               ///< longest edge
  Eigen::Matrix<double, D + 1, D> w, u_old, m;  ///< iterate Ū, previous U^{n-1}, mesh velocity M
  /// Iterate pressure P. Only the Newton matrix reads it (the streamline test function's
  /// derivative multiplies the momentum residual); the residual A(w) w - b(w) never does.
  Eigen::Matrix<double, D + 1, 1> p = Eigen::Matrix<double, D + 1, 1>::Zero();
};

/// Cell data from the cell's affine map and longest edge, its vertices, its dofs (the
/// Assembler's vertex-major (Ū, P) numbering) and the nodal values of the iterate, of U^{n-1}
/// and of the mesh velocity (dim values per vertex). Both solvers gather through this, so that
/// neither can leave out a field the kernel reads.
template <int D>
FluidCellData<D> fluid_cell_data(const AffineMap<D>& map, double h, const int* vertices, const int* dofs,
                                 const double* w, const double* u_old, const std::vector<double>& mesh_velocity) {
  constexpr int C = D + 1;
  FluidCellData<D> cell;
  cell.G = p1_gradients<D>(map.J_inv_T);
  cell.abs_det = std::abs(map.det);
  cell.h = h;
  for (int i = 0; i <= D; ++i) {
    for (int a = 0; a < D; ++a) {
      cell.w(i, a) = w[dofs[i * C + a]];
      cell.u_old(i, a) = u_old[dofs[i * C + a]];
      cell.m(i, a) = mesh_velocity[static_cast<std::size_t>(vertices[i]) * D + a];
    }
    cell.p[i] = w[dofs[i * C + D]];
  }
  return cell;
}

/// The iterate's values at the cell's dofs, in the kernel's order: A(w) w - b(w) is the
/// cell's residual with them.
template <int D>
ElementVector<(D + 1) * (D + 1)> cell_iterate(const double* w, const int* dofs) {
  ElementVector<(D + 1) * (D + 1)> we;
  for (int i = 0; i < (D + 1) * (D + 1); ++i) we[i] = w[dofs[i]];
  return we;
}

/// What the kernel needs beyond the cell: material, time step and options.
struct GlsCoefficients {
  double rho = 1.0, mu = 1e-3;
  Stabilization stabilization;
  bool symmetric = true;  ///< viscous term (2 mu eps(u), eps(v)) rather than (mu grad u, grad v)
  bool newton = true;
  bool steady = false;
  double k = 0.0;        ///< time step (ignored when steady)
  double k_delta = 0.0;  ///< the step delta1 is computed with (k, or steady_k when steady)
};

inline GlsCoefficients gls_coefficients(const FluidParameters& p, double k, bool steady) {
  GlsCoefficients c;
  c.rho = p.rho;
  c.mu = p.mu;
  c.stabilization = p.stabilization;
  c.symmetric = p.viscous_form == ViscousForm::symmetric;
  c.newton = p.nonlinear.newton;
  c.steady = steady;
  c.k = k;
  c.k_delta = steady ? p.steady_k : k;
  return c;
}

/// The terms of a GLS cell that are constant over it: viscosity (its symmetric part when
/// `symmetric`) and the grad-div stabilization delta2 (div u, div v).
template <int D>
void add_gls_cell_constant_terms(const Eigen::Matrix<double, D + 1, D>& G,
                                 const Eigen::Matrix<double, D + 1, D + 1>& GG, double volume, double mu, double delta2,
                                 bool symmetric, ElementMatrix<(D + 1) * (D + 1)>& Ae) {
  constexpr int Nodes = D + 1, C = D + 1;
  for (int i = 0; i < Nodes; ++i)
    for (int j = 0; j < Nodes; ++j)
      for (int a = 0; a < D; ++a) {
        Ae(i * C + a, j * C + a) += volume * mu * GG(i, j);
        for (int e = 0; e < D; ++e)
          Ae(i * C + a, j * C + e) +=
              volume * ((symmetric ? mu * G(j, a) * G(i, e) : 0.0) + delta2 * G(i, a) * G(j, e));
      }
}

/// Adds the cell's linearized operator to Ae and right-hand side to be (both of size
/// (D+1)^2, dof = vertex * (D+1) + component). `tab`: P1 values at a degree-2 rule.
template <int D>
void add_gls_cell(const FluidCellData<D>& cell, const GlsCoefficients& co, const ReferenceTabulation& tab,
                  ElementMatrix<(D + 1) * (D + 1)>& Ae, ElementVector<(D + 1) * (D + 1)>& be) {
  constexpr int Nodes = D + 1, C = D + 1;
  const double rho = co.rho, mu = co.mu;
  const double mass = co.steady ? 0.0 : 2.0 * rho / co.k;  // rho (U^n - U^{n-1})/k = 2 rho/k (Ū - U^{n-1})
  const auto& G = cell.G;
  const auto& w = cell.w;
  double volume = cell.abs_det;
  for (int d = 2; d <= D; ++d) volume /= d;

  // Stabilization parameters from the cell means (eq. 14): from U^{n-1} when marching in
  // time, as the paper does (explicit in delta); from the iterate in the steady mode.
  const Eigen::Matrix<double, 1, D> u_delta = (co.steady ? w : cell.u_old).colwise().mean();
  const Eigen::Matrix<double, 1, D> beta_delta = u_delta - cell.m.colwise().mean();
  const double h = cell.h;
  const double viscous = co.stabilization.kappa_nu * mu / (rho * h * h);
  const double delta1 =
      co.stabilization.kappa1 / rho /
      std::sqrt(1.0 / (co.k_delta * co.k_delta) + beta_delta.squaredNorm() / (h * h) + viscous * viscous);
  const double delta2 = co.stabilization.kappa2 * rho * h * u_delta.norm();
  const Eigen::Matrix<double, D, D> grad_w = w.transpose() * G;  // (grad w)_ab = d w_a / d x_b
  const Eigen::Matrix<double, D, 1> grad_p = G.transpose() * cell.p;

  const Eigen::Matrix<double, Nodes, Nodes> GG = G * G.transpose();
  add_gls_cell_constant_terms<D>(G, GG, volume, mu, delta2, co.symmetric, Ae);

  for (int q = 0; q < tab.rule->size(); ++q) {
    const double wq = tab.rule->weights[q] * cell.abs_det;
    Eigen::Matrix<double, Nodes, 1> phi;
    for (int i = 0; i < Nodes; ++i) phi[i] = tab.value(q, i);
    const Eigen::Matrix<double, 1, D> w_q = phi.transpose() * w;
    const Eigen::Matrix<double, 1, D> beta = w_q - phi.transpose() * cell.m;  // Ū - M
    const Eigen::Matrix<double, 1, D> u_old_q = phi.transpose() * cell.u_old;
    const Eigen::Matrix<double, Nodes, 1> bG = G * beta.transpose();      // beta . grad phi_i
    const Eigen::Matrix<double, D, 1> conv_w = grad_w * w_q.transpose();  // (w . grad) w
    // The GLS momentum residual rho (beta . grad) w + grad p, which the streamline test
    // function delta1 rho beta . grad v multiplies; its derivative in beta is a Newton term.
    const Eigen::Matrix<double, D, 1> gls_residual = rho * grad_w * beta.transpose() + grad_p;
    const Eigen::Matrix<double, Nodes, 1> wG = G * w_q.transpose();  // w . grad phi_i
    for (int i = 0; i < Nodes; ++i) {
      for (int a = 0; a < D; ++a) {
        be[i * C + a] += wq * mass * phi[i] * u_old_q[a];
        if (co.newton)
          be[i * C + a] +=
              wq * (rho * conv_w[a] * (phi[i] + delta1 * rho * bG[i]) + delta1 * rho * wG[i] * gls_residual[a]);
      }
      if (co.newton) be[i * C + D] += wq * delta1 * rho * G.row(i).dot(conv_w);
      for (int j = 0; j < Nodes; ++j) {
        // Momentum rows: mass, Picard convection, GLS convection-convection, pressure.
        const double uu = mass * phi[i] * phi[j] + rho * phi[i] * bG[j] + delta1 * rho * rho * bG[i] * bG[j];
        for (int a = 0; a < D; ++a) {
          Ae(i * C + a, j * C + a) += wq * uu;
          Ae(i * C + a, j * C + D) += wq * (-phi[j] * G(i, a) + delta1 * rho * bG[i] * G(j, a));
          // Continuity row: div Ū, and the PSPG part of the GLS term.
          Ae(i * C + D, j * C + a) += wq * (phi[i] * G(j, a) + delta1 * rho * G(i, a) * bG[j]);
        }
        Ae(i * C + D, j * C + D) += wq * delta1 * GG(i, j);
        if (co.newton) {
          // (delta_u . grad) w in the Galerkin term and in the GLS residual, and
          // (delta_u . grad) v in the streamline test function.
          for (int a = 0; a < D; ++a)
            for (int e = 0; e < D; ++e)
              Ae(i * C + a, j * C + e) +=
                  wq * rho * phi[j] *
                  (grad_w(a, e) * (phi[i] + delta1 * rho * bG[i]) + delta1 * G(i, e) * gls_residual[a]);
          for (int e = 0; e < D; ++e)
            Ae(i * C + D, j * C + e) += wq * delta1 * rho * phi[j] * G.row(i).dot(grad_w.col(e));
        }
      }
    }
  }
}

}  // namespace fsilab::fluid
