// The unified solver's solid stress state: the rate form (paper eq. 7) and the deformation
// gradient form agree with each other and with the exact stress of a prescribed motion, at
// second order in the time step, and exactly for simple shear.
#include "unified/solid_stress.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace fsilab;
using Tensor = Eigen::Matrix2d;

namespace {

// A prescribed motion: a stretch that rotates, F(t) = R(w t) diag(1 + a t, 1 / (1 + a t)),
// isochoric (det F = 1) so that mu (B - I) is the neo-Hookean Cauchy stress exactly.
const double w = 2.0, a = 0.8;
Tensor F_exact(double t) {
  Tensor R;
  R << std::cos(w * t), -std::sin(w * t), std::sin(w * t), std::cos(w * t);
  return R * Eigen::Vector2d(1 + a * t, 1 / (1 + a * t)).asDiagonal();
}
Tensor L_exact(double t) {  // L = dF/dt F^{-1}
  const double h = 1e-6;
  return (F_exact(t + h) - F_exact(t - h)) / (2 * h) * F_exact(t).inverse();
}

struct Errors {
  double rate, gradient, between;
};

Errors integrate(int steps, double mu, const solid::Material& law) {
  const double T = 1.0, k = T / steps;
  Tensor tau = Tensor::Zero(), F = Tensor::Identity();
  for (int n = 0; n < steps; ++n) {
    const Tensor L = L_exact((n + 0.5) * k);
    tau = unified::advance_rate_stress<2>(tau, L, mu, k);
    F = unified::advance_deformation_gradient<2>(F, L, k);
  }
  const Tensor Fe = F_exact(T);
  const Tensor exact = mu * (Fe * Fe.transpose() - Tensor::Identity());
  const Tensor from_F = unified::cauchy_stress<2>(law, F);
  return {(tau - exact).norm() / exact.norm(), (from_F - exact).norm() / exact.norm(),
          (tau - from_F).norm() / exact.norm()};
}

}  // namespace

TEST(UnifiedStress, RateAndDeformationGradientFormsConvergeAtSecondOrder) {
  const double mu = 2.0;
  // lambda ln J vanishes for this isochoric motion up to the O(k^2) drift of det F
  const solid::Material law = solid::NeoHookean{mu, 5.0};
  const Errors coarse = integrate(40, mu, law), fine = integrate(80, mu, law);
  EXPECT_NEAR(std::log2(coarse.rate / fine.rate), 2.0, 0.15);
  EXPECT_NEAR(std::log2(coarse.gradient / fine.gradient), 2.0, 0.15);
  EXPECT_LT(fine.rate, 1e-3);
  EXPECT_LT(fine.between, 1e-3);
}

TEST(UnifiedStress, SimpleShearIsExactInBothForms) {
  const double mu = 1.5, gamma = 0.7, k = 0.1;
  Tensor L;
  L << 0, gamma, 0, 0;
  Tensor tau = Tensor::Zero(), F = Tensor::Identity();
  for (int n = 0; n < 10; ++n) {
    tau = unified::advance_rate_stress<2>(tau, L, mu, k);
    F = unified::advance_deformation_gradient<2>(F, L, k);
  }
  Tensor B;  // exact at t = 1: F = [[1, gamma], [0, 1]]
  B << 1 + gamma * gamma, gamma, gamma, 1;
  EXPECT_LT((tau - mu * (B - Tensor::Identity())).norm(), 1e-13);
  EXPECT_LT((F * F.transpose() - B).norm(), 1e-13);
  EXPECT_LT((unified::cauchy_stress<2>(solid::NeoHookean{mu, 3.0}, F) - mu * (B - Tensor::Identity())).norm(), 1e-12);
}

TEST(UnifiedStress, RigidRotationLeavesAStressFreeStateStressFree) {
  Tensor L;
  L << 0, -3.0, 3.0, 0;  // spin only
  Tensor tau = Tensor::Zero(), F = Tensor::Identity();
  for (int n = 0; n < 50; ++n) {
    tau = unified::advance_rate_stress<2>(tau, L, 1.0, 0.05);
    F = unified::advance_deformation_gradient<2>(F, L, 0.05);
  }
  EXPECT_LT(tau.norm(), 1e-13);
  EXPECT_NEAR(F.determinant(), 1.0, 1e-13);  // the Cayley map of a skew L is a rotation
  EXPECT_LT(unified::cauchy_stress<2>(solid::StVenantKirchhoff{1.0, 2.0}, F).norm(), 1e-12);
}
