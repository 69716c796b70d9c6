#pragma once
/// The von Mises stress of the valve paper, eq. (16): the Frobenius norm of the deviatoric
/// part of the Cauchy stress,
///
///   tau_v^2 = sum_ij (tau_ij - delta_ij tr(tau) / 3)^2.
///
/// This is sqrt(2/3) times the engineering von Mises stress sqrt(3/2 s : s) (which is sigma
/// in uniaxial tension and sqrt(3) tau in pure shear); the paper's form is the one reported,
/// the engineering one is given beside it for comparison with the literature. A hydrostatic
/// stress has none: the pressure drops out, so the incompressible solid's unknown pressure
/// needs not be known, only the extra stress.
///
/// Plane strain (D = 2): the trace and the sum run over three dimensions, with the
/// out-of-plane stress sigma_zz passed in. For the unified continuum's incompressible
/// neo-Hookean leaflets, sigma = -p I + mu (B - I) with B = F F^T, and the out-of-plane stretch
/// is 1, so B_zz = 1 and sigma_zz = -p: pass the extra stress mu (B - I) and sigma_zz = 0
/// (or the whole Cauchy stress and -p; the deviator is the same).

#include "solid/tensor.hpp"

#include <cmath>

namespace fsilab::solid {

/// tau_v of eq. (16) of a 3D stress.
inline double von_mises_stress(const Tensor2<3>& sigma) {
  const Tensor2<3> s = sigma - sigma.trace() / 3.0 * Tensor2<3>::Identity();
  return s.norm();  // Eigen's norm() of a matrix is the Frobenius norm
}

/// tau_v of eq. (16) of a plane-strain stress: the in-plane tensor and sigma_zz.
inline double von_mises_stress(const Tensor2<2>& sigma, double sigma_zz) {
  Tensor2<3> full = Tensor2<3>::Zero();
  full.topLeftCorner<2, 2>() = sigma;
  full(2, 2) = sigma_zz;
  return von_mises_stress(full);
}

/// The engineering von Mises (equivalent) stress sqrt(3/2) tau_v.
inline double von_mises_equivalent(double tau_v) { return std::sqrt(1.5) * tau_v; }

}  // namespace fsilab::solid
