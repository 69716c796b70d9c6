#pragma once
/// St. Venant–Kirchhoff: the Turek–Hron benchmark's law. Linear in the Green–Lagrange strain
/// E = (F^T F - I) / 2, hence valid for large rotations but only moderate strains (it softens
/// without bound in compression, which the benchmark never reaches).
///
///   W = mu E:E + lambda/2 (tr E)^2,  S = lambda tr(E) I + 2 mu E,  P = F S
///   dP_aJ/dF_bL = delta_ab S_JL + lambda F_aJ F_bL + mu ((F F^T)_ab delta_JL + F_aL F_bJ)

#include "solid/tensor.hpp"

namespace fsilab::solid {

struct StVenantKirchhoff {
  double mu = 0.0;      ///< shear modulus [Pa]
  double lambda = 0.0;  ///< first Lamé parameter [Pa]

  template <int D>
  static Tensor2<D> green_lagrange(const Tensor2<D>& F) {
    return 0.5 * (F.transpose() * F - Tensor2<D>::Identity());
  }
  template <int D>
  Tensor2<D> second_piola(const Tensor2<D>& F) const {
    const Tensor2<D> E = green_lagrange(F);
    return lambda * E.trace() * Tensor2<D>::Identity() + 2.0 * mu * E;
  }

  template <int D>
  double energy(const Tensor2<D>& F) const {
    const Tensor2<D> E = green_lagrange(F);
    return mu * E.squaredNorm() + 0.5 * lambda * E.trace() * E.trace();
  }

  /// First Piola–Kirchhoff stress.
  template <int D>
  Tensor2<D> stress(const Tensor2<D>& F) const {
    return F * second_piola(F);
  }

  template <int D>
  Tangent<D> tangent(const Tensor2<D>& F) const {
    const Tensor2<D> S = second_piola(F);
    const Tensor2<D> FFt = F * F.transpose();
    Tangent<D> A;
    for (int a = 0; a < D; ++a)
      for (int J = 0; J < D; ++J)
        for (int b = 0; b < D; ++b)
          for (int L = 0; L < D; ++L)
            A(flat<D>(a, J), flat<D>(b, L)) = (a == b ? S(J, L) : 0.0) + lambda * F(a, J) * F(b, L) +
                                              mu * ((J == L ? FFt(a, b) : 0.0) + F(a, L) * F(b, J));
    return A;
  }
};

}  // namespace fsilab::solid
