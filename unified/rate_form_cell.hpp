#pragma once
/// Path (a) of the solid stress in a unified cell: the paper's rate equation (7),
///   D_t tau = 2 mu eps(U) + L tau + tau L^T,
/// with tau carried per cell as a state, advanced by the midpoint rule of the step
/// (solid_stress.hpp: advance_rate_stress), and entering the momentum balance as the first
/// Piola stress P = tau F^{-T}.
///
/// We read tau as the Kirchhoff stress J sigma: the upper-convected rate of mu (B - I) is
/// exactly (7), so tau = mu (B - I) for as long as the integration is exact, and P = mu (F -
/// F^{-T}) is then the neo-Hookean law without a volumetric part. For the paper's
/// incompressible solid (J = 1) Kirchhoff and Cauchy stress coincide; this path is offered
/// only with unified.solid_incompressible, where the continuum's pressure supplies the
/// volumetric response the rate form leaves out.
///
/// The step's velocity gradient is the one of the Cayley map that carries F^{n-1} to the
/// iterate's F^n (both known from the mesh, which moves with the material):
///   (F^n - F^{n-1}) / k = L (F^n + F^{n-1}) / 2,   L = grad_X Ū F̄^{-1},
/// so the rate form sees the same motion as the deformation gradient. Integrated this way
/// tau drifts from mu (F F^T - I) by O(k^2) over a run (the midpoint rule on B is not the
/// Cayley map on F); UnifiedContinuum::rate_stress_drift() measures it.

#include "unified/solid_cell.hpp"
#include "unified/solid_stress.hpp"

#include <Eigen/Dense>

namespace fsilab::unified {

/// L of the Cayley step from F_old to F_new.
template <int D>
Tensor2<D> step_velocity_gradient(const Tensor2<D>& F_old, const Tensor2<D>& F_new, double k) {
  return (F_new - F_old) / k * (0.5 * (F_new + F_old)).inverse();
}

/// The cell's stress response with tau carried: P^{n-1} = tau^{n-1} F^{-T}, P^n = tau^n F^{-T}
/// with tau^n of the iterate, and the exact derivative of P^n in F^n (through L and through
/// F^{-T}), so that Newton keeps its rate. The caller has checked det F^n > 0.
template <int D>
SolidStressResponse<D> rate_form_response(const SolidCellData<D>& cell, const Tensor2<D>& tau_old, double mu,
                                          double k) {
  const Tensor2<D> I = Tensor2<D>::Identity();
  const Tensor2<D> F_new = solid_cell_F(cell, k);
  const Tensor2<D> Fm_inv = (0.5 * (F_new + cell.F_old)).inverse();
  const Tensor2<D> L = (F_new - cell.F_old) / k * Fm_inv;  // step_velocity_gradient, F̄^{-1} kept
  const RateStressStep<D> step(tau_old, L, mu, k);
  const Tensor2<D>& tau_new = step.tau_new;
  const Tensor2<D> H = F_new.inverse().transpose();
  const Tensor2<D> S = tau_old + tau_new;
  const Tensor2<D> left = I - 0.5 * k * L;

  SolidStressResponse<D> r;
  r.P_old = tau_old * cell.F_old.inverse().transpose();
  r.P_new = tau_new * H;
  for (int b = 0; b < D; ++b)
    for (int c = 0; c < D; ++c) {
      Tensor2<D> E = Tensor2<D>::Zero();  // dF^n = E, so d(grad_X Ū) = E / k
      E(b, c) = 1.0;
      // dL = (I - k/2 L) d(grad_X Ū) F̄^{-1}; (I - k/2 op(L)) dtau = k (mu (dL + dL^T) + op(dL) S / 2).
      const Tensor2<D> dL = left * (E / k) * Fm_inv;
      const Tensor2<D> dtau = unflatten<D>(
          step.lu.solve(flatten<D>(k * (mu * (dL + dL.transpose()) + 0.5 * (dL * S + S * dL.transpose())))));
      const Tensor2<D> dP = dtau * H - tau_new * H * E.transpose() * H;
      for (int a = 0; a < D; ++a)
        for (int J = 0; J < D; ++J) r.A(solid::flat<D>(a, J), solid::flat<D>(b, c)) = dP(a, J);
    }
  return r;
}

}  // namespace fsilab::unified
