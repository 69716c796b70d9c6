// The paper's von Mises stress, eq. (16) (solid/von_mises.hpp), on the stress states whose
// values are known by hand: uniaxial tension sigma gives sqrt(2/3) sigma (engineering: sigma),
// pure shear tau gives sqrt(2) tau (engineering: sqrt(3) tau), any hydrostatic state 0, and
// it is invariant under rotation and under adding a pressure. In plane strain the
// incompressible neo-Hookean's out-of-plane extra stress is 0: a 2D simple shear must give
// the 3D value of the same deformation.
#include "solid/von_mises.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace fsilab::solid;

namespace {
constexpr double kTol = 1e-12;
}

TEST(VonMises, Uniaxial) {
  Tensor2<3> s = Tensor2<3>::Zero();
  s(0, 0) = 7.0;
  EXPECT_NEAR(von_mises_stress(s), std::sqrt(2.0 / 3.0) * 7.0, kTol);
  EXPECT_NEAR(von_mises_equivalent(von_mises_stress(s)), 7.0, kTol);
}

TEST(VonMises, PureShear) {
  Tensor2<3> s = Tensor2<3>::Zero();
  s(0, 1) = s(1, 0) = 3.0;
  EXPECT_NEAR(von_mises_stress(s), std::sqrt(2.0) * 3.0, kTol);
  EXPECT_NEAR(von_mises_equivalent(von_mises_stress(s)), std::sqrt(3.0) * 3.0, kTol);
}

TEST(VonMises, HydrostaticHasNone) {
  EXPECT_NEAR(von_mises_stress(Tensor2<3>(-5.0 * Tensor2<3>::Identity())), 0.0, kTol);
  EXPECT_NEAR(von_mises_stress(Tensor2<2>(4.0 * Tensor2<2>::Identity()), 4.0), 0.0, kTol);
}

TEST(VonMises, InvariantUnderRotationAndPressure) {
  Tensor2<3> s;
  s << 2.0, 0.5, -1.0, 0.5, -3.0, 0.25, -1.0, 0.25, 1.5;
  const Tensor2<3> R = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  const double v = von_mises_stress(s);
  EXPECT_NEAR(von_mises_stress(Tensor2<3>(R * s * R.transpose())), v, kTol * 10);
  EXPECT_NEAR(von_mises_stress(Tensor2<3>(s - 11.0 * Tensor2<3>::Identity())), v, kTol * 10);
}

TEST(VonMises, PlaneStrainIncompressibleNeoHookean) {
  // Simple shear F = [[1, g], [0, 1]] of an incompressible neo-Hookean solid: the extra
  // stress mu (B - I) in 3D has B_zz = 1, so the 3D tensor is the 2D one with sigma_zz = 0
  // (plus any pressure, which drops out). By hand: B - I = [[g^2, g, 0], [g, 0, 0], [0, 0, 0]],
  // tr = g^2, deviator diag(2/3, -1/3, -1/3) g^2 and the off-diagonal g: tau_v^2 =
  // mu^2 (2/3 g^4 + 2 g^2).
  const double mu = 2.5, g = 0.3, p = 17.0;
  Tensor2<2> F;
  F << 1.0, g, 0.0, 1.0;
  const Tensor2<2> extra = mu * (F * F.transpose() - Tensor2<2>::Identity());
  const double expected = mu * std::sqrt(2.0 / 3.0 * std::pow(g, 4) + 2.0 * g * g);
  EXPECT_NEAR(von_mises_stress(extra, 0.0), expected, kTol);
  EXPECT_NEAR(von_mises_stress(Tensor2<2>(extra - p * Tensor2<2>::Identity()), -p), expected, kTol);
}
