// Quadrature exactness and the Lagrange shape functions on the reference simplex.
#include "core/lagrange.hpp"
#include "core/quadrature.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace fsilab;

namespace {

double factorial(int n) { return n <= 1 ? 1.0 : n * factorial(n - 1); }

// Exact integral of x^a y^b z^c over the reference simplex: a! b! c! / (a+b+c+d)!.
double monomial_integral(int dim, int a, int b, int c) {
  return factorial(a) * factorial(b) * factorial(c) / factorial(a + b + c + dim);
}

}  // namespace

TEST(Quadrature, ExactForEveryMonomialUpToItsDegree) {
  for (int dim : {2, 3})
    for (int degree = 0; degree <= 8; ++degree) {
      const auto& rule = simplex_quadrature(dim, degree);
      for (int a = 0; a <= degree; ++a)
        for (int b = 0; a + b <= degree; ++b)
          for (int c = 0; a + b + c <= degree; ++c) {
            if (dim == 2 && c > 0) continue;
            double sum = 0.0;
            for (int q = 0; q < rule.size(); ++q)
              sum += rule.weights[q] * std::pow(rule.points[q][0], a) * std::pow(rule.points[q][1], b) *
                     std::pow(rule.points[q][2], c);
            EXPECT_NEAR(sum, monomial_integral(dim, a, b, c), 1e-14)
                << "dim " << dim << " degree " << degree << " monomial " << a << b << c;
          }
    }
}

TEST(Quadrature, GaussLegendreIntegratesDegree2nMinus1) {
  std::vector<double> x, w;
  gauss_legendre_01(5, x, w);
  for (int p = 0; p <= 9; ++p) {
    double sum = 0.0;
    for (int i = 0; i < 5; ++i) sum += w[i] * std::pow(x[i], p);
    EXPECT_NEAR(sum, 1.0 / (p + 1), 1e-15);
  }
}

TEST(Lagrange, NodalBasisIsKroneckerAndPartitionOfUnity) {
  for (int dim : {2, 3})
    for (int degree : {1, 2}) {
      const int n = lagrange_nodes_per_cell(dim, degree);
      // reference node positions: vertices, then edge midpoints
      std::vector<std::array<double, 3>> nodes(dim + 1, {0, 0, 0});
      for (int k = 0; k < dim; ++k) nodes[k + 1][k] = 1.0;
      if (degree == 2)
        for (int e = 0; e < (dim == 2 ? 3 : 6); ++e) {
          std::array<double, 3> m{};
          for (int k = 0; k < 3; ++k)
            m[k] = 0.5 * (nodes[reference_edges(dim)[e][0]][k] + nodes[reference_edges(dim)[e][1]][k]);
          nodes.push_back(m);
        }
      ASSERT_EQ(static_cast<int>(nodes.size()), n);
      std::vector<double> phi(n), grad(n * dim);
      for (int j = 0; j < n; ++j) {
        lagrange_basis(dim, degree, nodes[j], phi.data(), grad.data());
        for (int i = 0; i < n; ++i) EXPECT_NEAR(phi[i], i == j ? 1.0 : 0.0, 1e-14);
      }
      // at an interior point: values sum to 1 and gradients to 0
      lagrange_basis(dim, degree, {0.2, 0.3, dim == 3 ? 0.1 : 0.0}, phi.data(), grad.data());
      double sum = 0.0;
      for (double p : phi) sum += p;
      EXPECT_NEAR(sum, 1.0, 1e-14);
      for (int k = 0; k < dim; ++k) {
        double g = 0.0;
        for (int i = 0; i < n; ++i) g += grad[i * dim + k];
        EXPECT_NEAR(g, 0.0, 1e-13);
      }
    }
}

TEST(Lagrange, GradientsMatchFiniteDifferences) {
  for (int dim : {2, 3})
    for (int degree : {1, 2}) {
      const int n = lagrange_nodes_per_cell(dim, degree);
      const std::array<double, 3> x = {0.21, 0.33, dim == 3 ? 0.17 : 0.0};
      std::vector<double> phi(n), grad(n * dim), plus(n), minus(n);
      lagrange_basis(dim, degree, x, phi.data(), grad.data());
      const double h = 1e-6;
      for (int k = 0; k < dim; ++k) {
        auto xp = x, xm = x;
        xp[k] += h;
        xm[k] -= h;
        lagrange_basis(dim, degree, xp, plus.data(), nullptr);
        lagrange_basis(dim, degree, xm, minus.data(), nullptr);
        for (int i = 0; i < n; ++i) EXPECT_NEAR(grad[i * dim + k], (plus[i] - minus[i]) / (2 * h), 1e-8);
      }
    }
}
