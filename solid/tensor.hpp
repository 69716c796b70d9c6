#pragma once
/// Small fixed-size tensors of finite-strain mechanics, in `D` = 2 (plane strain) or 3
/// dimensions.
///
/// A second-order tensor is an Eigen D x D matrix. The material tangent A = dP/dF is stored
/// as a D^2 x D^2 matrix with A(a*D + J, b*D + L) = dP_aJ / dF_bL, so that a change dF
/// flattened row-major (index b*D + L) maps to dP by one matrix-vector product.
///
/// Plane strain needs no special treatment: with F_33 = 1 and P_3J unused, the 3D laws below
/// reduce to the same formulas with the trace and the identity taken in 2D, except where a
/// law names the 3D dimension explicitly (the isochoric split of the incompressible law).

#include <Eigen/Dense>

namespace fsilab::solid {

template <int D>
using Tensor2 = Eigen::Matrix<double, D, D>;
template <int D>
using Tangent = Eigen::Matrix<double, D * D, D * D>;

/// Index of component (a, J) of a second-order tensor in the flattened (row-major) form.
template <int D>
constexpr int flat(int a, int J) {
  return a * D + J;
}

}  // namespace fsilab::solid
