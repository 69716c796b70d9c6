// The hyperelastic laws checked against their own definitions: no stress in the reference
// state, P = dW/dF and A = dP/dF by central differences whose error must fall at the
// observed order 2 (a wrong derivative stalls at O(1)), and Hooke's law at F = I.
#include "solid/material.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

using namespace fsilab::solid;

namespace {

constexpr double mu = 0.5e6, lambda = 2.0e6;  // the Turek–Hron CSM1 flag

std::vector<Material> laws() {
  return {make_material("stvk", mu, lambda), make_material("neo-hookean", mu, lambda),
          make_material("incompressible-neo-hookean", mu, lambda)};
}

template <int D>
Tensor2<D> sample_deformation(unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> r(-0.3, 0.3);
  Tensor2<D> F = Tensor2<D>::Identity();
  for (int i = 0; i < D; ++i)
    for (int j = 0; j < D; ++j) F(i, j) += r(rng);
  return F;  // |perturbation| <= 0.3 per entry keeps det F > 0 for these seeds (checked)
}

/// Max-norm error of a central difference with step eps, for eps and eps/2, ..., and the
/// observed order log2(e(eps)/e(eps/2)) of the last pair.
struct Convergence {
  double finest_error, order;
};

template <int D>
Convergence check_stress(const Material& m, const Tensor2<D>& F) {
  std::vector<double> errors;
  for (double eps = 1e-3; eps > 3e-5; eps /= 2) {
    double error = 0.0;
    std::visit(
        [&](const auto& law) {
          const Tensor2<D> P = law.template stress<D>(F);
          for (int a = 0; a < D; ++a)
            for (int J = 0; J < D; ++J) {
              Tensor2<D> Fp = F, Fm = F;
              Fp(a, J) += eps;
              Fm(a, J) -= eps;
              const double fd = (law.template energy<D>(Fp) - law.template energy<D>(Fm)) / (2 * eps);
              error = std::max(error, std::abs(fd - P(a, J)) / (mu + lambda));
            }
        },
        m);
    errors.push_back(error);
  }
  const std::size_t n = errors.size();
  return {errors[n - 1], std::log2(errors[n - 2] / errors[n - 1])};
}

template <int D>
Convergence check_tangent(const Material& m, const Tensor2<D>& F) {
  std::vector<double> errors;
  for (double eps = 1e-3; eps > 3e-5; eps /= 2) {
    double error = 0.0;
    std::visit(
        [&](const auto& law) {
          const Tangent<D> A = law.template tangent<D>(F);
          for (int b = 0; b < D; ++b)
            for (int L = 0; L < D; ++L) {
              Tensor2<D> Fp = F, Fm = F;
              Fp(b, L) += eps;
              Fm(b, L) -= eps;
              const Tensor2<D> dP = (law.template stress<D>(Fp) - law.template stress<D>(Fm)) / (2 * eps);
              for (int a = 0; a < D; ++a)
                for (int J = 0; J < D; ++J)
                  error = std::max(error, std::abs(dP(a, J) - A(flat<D>(a, J), flat<D>(b, L))) / (mu + lambda));
            }
        },
        m);
    errors.push_back(error);
  }
  const std::size_t n = errors.size();
  return {errors[n - 1], std::log2(errors[n - 2] / errors[n - 1])};
}

template <int D>
void check_law(const Material& m) {
  SCOPED_TRACE(material_name(m) + " in " + std::to_string(D) + "D");
  std::visit(
      [&](const auto& law) {
        const Tensor2<D> I = Tensor2<D>::Identity();
        EXPECT_LT(law.template stress<D>(I).norm(), 1e-9 * mu);
        EXPECT_NEAR(law.template energy<D>(I), 0.0, 1e-9 * mu);
        // Linearisation at the reference state: Hooke's law with the same mu and lambda (the
        // penalty law's lambda_eff = kappa - 2 mu / 3 is lambda by construction of make_material).
        const Tangent<D> A = law.template tangent<D>(I);
        for (int a = 0; a < D; ++a)
          for (int J = 0; J < D; ++J)
            for (int b = 0; b < D; ++b)
              for (int L = 0; L < D; ++L) {
                const double hooke = mu * ((a == b && J == L) + (a == L && J == b)) + lambda * (a == J && b == L);
                EXPECT_NEAR(A(flat<D>(a, J), flat<D>(b, L)), hooke, 1e-9 * mu);
              }
      },
      m);
  for (unsigned seed : {1u, 2u, 3u}) {
    const Tensor2<D> F = sample_deformation<D>(seed);
    ASSERT_GT(F.determinant(), 0.2);
    const Convergence s = check_stress<D>(m, F), t = check_tangent<D>(m, F);
    std::printf("  %s %dD seed %u: P vs dW/dF error %.2e (order %.2f), A vs dP/dF error %.2e (order %.2f)\n",
                material_name(m).c_str(), D, seed, s.finest_error, s.order, t.finest_error, t.order);
    // Order 2 of the central difference, until round-off (~1e-10 relative here) takes over.
    EXPECT_LT(s.finest_error, 1e-7);
    EXPECT_LT(t.finest_error, 1e-7);
    if (s.finest_error > 1e-10) {
      EXPECT_NEAR(s.order, 2.0, 0.2);
    }
    if (t.finest_error > 1e-10) {
      EXPECT_NEAR(t.order, 2.0, 0.2);
    }
  }
}

}  // namespace

TEST(SolidMaterials, DerivativesIn2D) {
  for (const Material& m : laws()) check_law<2>(m);
}

TEST(SolidMaterials, DerivativesIn3D) {
  for (const Material& m : laws()) check_law<3>(m);
}

TEST(SolidMaterials, PenaltyLawIsIncompressibleLimit) {
  // Linearised, the penalty law is Hooke's law with lambda_eff = kappa - 2 mu / 3.
  const auto law = std::get<NearlyIncompressibleNeoHookean>(make_material("incompressible-neo-hookean", mu, lambda));
  const Tangent<3> A = law.tangent<3>(Tensor2<3>::Identity());
  EXPECT_NEAR(A(flat<3>(0, 0), flat<3>(1, 1)), lambda, 1e-9 * mu);
  EXPECT_NEAR(A(flat<3>(0, 1), flat<3>(0, 1)), mu, 1e-9 * mu);
  EXPECT_THROW(make_material("hooke", mu, lambda), std::invalid_argument);
}
