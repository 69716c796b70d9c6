#pragma once
/// Compressible neo-Hookean (the Ciarlet–Simo form, polyconvex and well behaved in
/// compression, unlike St. Venant–Kirchhoff):
///
///   W = mu/2 (tr C - 3) - mu ln J + lambda/2 (ln J)^2
///   P = mu (F - H) + lambda ln J H,  with H = F^{-T}
///   dP_aJ/dF_bL = mu delta_ab delta_JL + (mu - lambda ln J) H_aL H_bJ + lambda H_aJ H_bL
///
/// In plane strain tr C = tr C_2D + 1, so "tr C - 3" is "tr C_2D - 2": the formulas hold with
/// D in place of 3. Linearised at F = I it is Hooke's law with the same mu and lambda.

#include "solid/tensor.hpp"

#include <cmath>

namespace fsilab::solid {

struct NeoHookean {
  double mu = 0.0;
  double lambda = 0.0;

  template <int D>
  double energy(const Tensor2<D>& F) const {
    const double log_J = std::log(F.determinant());
    return 0.5 * mu * ((F.transpose() * F).trace() - D) - mu * log_J + 0.5 * lambda * log_J * log_J;
  }

  template <int D>
  Tensor2<D> stress(const Tensor2<D>& F) const {
    const Tensor2<D> H = F.inverse().transpose();
    return mu * (F - H) + lambda * std::log(F.determinant()) * H;
  }

  template <int D>
  Tangent<D> tangent(const Tensor2<D>& F) const {
    const Tensor2<D> H = F.inverse().transpose();
    const double c = mu - lambda * std::log(F.determinant());
    Tangent<D> A;
    for (int a = 0; a < D; ++a)
      for (int J = 0; J < D; ++J)
        for (int b = 0; b < D; ++b)
          for (int L = 0; L < D; ++L)
            A(flat<D>(a, J), flat<D>(b, L)) =
                (a == b && J == L ? mu : 0.0) + c * H(a, L) * H(b, J) + lambda * H(a, J) * H(b, L);
    return A;
  }
};

}  // namespace fsilab::solid
