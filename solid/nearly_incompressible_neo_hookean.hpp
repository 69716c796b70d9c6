#pragma once
/// Neo-Hookean with an isochoric/volumetric split and a volumetric penalty: the valve
/// leaflets' (nearly) incompressible law in a displacement-only form.
///
///   W = mu/2 (J^{-2/3} I1 - 3) + kappa/2 (J - 1)^2,   I1 = tr C (3D: plane strain adds C_33 = 1)
///   P = mu J^{-2/3} (F - I1/3 H) + kappa (J - 1) J H,  H = F^{-T}
///
/// The exponents are the 3D ones even in plane strain (the out-of-plane stretch is 1, so
/// J and I1 are the 3D invariants). A large kappa makes low-order displacement elements lock
/// (volumetric locking): use P2, and keep kappa / mu moderate (nu <= ~0.49); a mixed u-p
/// formulation is what a truly incompressible solid needs.

#include "solid/tensor.hpp"

#include <cmath>

namespace fsilab::solid {

struct NearlyIncompressibleNeoHookean {
  double mu = 0.0;
  double kappa = 0.0;  ///< bulk modulus of the penalty [Pa]

  template <int D>
  static double first_invariant(const Tensor2<D>& F) {
    return (F.transpose() * F).trace() + (D == 2 ? 1.0 : 0.0);
  }

  template <int D>
  double energy(const Tensor2<D>& F) const {
    const double J = F.determinant();
    return 0.5 * mu * (std::pow(J, -2.0 / 3.0) * first_invariant<D>(F) - 3.0) + 0.5 * kappa * (J - 1.0) * (J - 1.0);
  }

  template <int D>
  Tensor2<D> stress(const Tensor2<D>& F) const {
    const double J = F.determinant();
    const Tensor2<D> H = F.inverse().transpose();
    return mu * std::pow(J, -2.0 / 3.0) * (F - first_invariant<D>(F) / 3.0 * H) + kappa * (J - 1.0) * J * H;
  }

  /// dP/dF: the isochoric part differentiated through J^{-2/3}, I1 and H; the volumetric part
  /// U(J) = kappa/2 (J-1)^2 gives (U'' J^2 + U' J) H (x) H - U' J H_aL H_bJ.
  template <int D>
  Tangent<D> tangent(const Tensor2<D>& F) const {
    const double J = F.determinant();
    const Tensor2<D> H = F.inverse().transpose();
    const double c = mu * std::pow(J, -2.0 / 3.0), I1 = first_invariant<D>(F);
    const double U1 = kappa * (J - 1.0), U2 = kappa;
    const double vol_outer = U2 * J * J + U1 * J, vol_swap = -U1 * J;
    Tangent<D> A;
    for (int a = 0; a < D; ++a)
      for (int K = 0; K < D; ++K)
        for (int b = 0; b < D; ++b)
          for (int L = 0; L < D; ++L)
            A(flat<D>(a, K), flat<D>(b, L)) =
                c * ((a == b && K == L ? 1.0 : 0.0) - 2.0 / 3.0 * (F(a, K) * H(b, L) + H(a, K) * F(b, L)) +
                     2.0 / 9.0 * I1 * H(a, K) * H(b, L) + I1 / 3.0 * H(a, L) * H(b, K)) +
                vol_outer * H(a, K) * H(b, L) + vol_swap * H(a, L) * H(b, K);
    return A;
  }
};

}  // namespace fsilab::solid
