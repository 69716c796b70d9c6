// The GLS cell kernel's two promises on which the solvers rely: A(w) w - b(w) is the nonlinear
// residual whether or not the Newton terms are added (so a residual-only assembly may leave
// them out), and with them A(w) is the exact derivative of that residual (so Newton converges
// quadratically and a chord iteration contracts). A random cell, velocities and mesh velocity
// in 2D and 3D; the stabilization weights come from U^{n-1} when marching, so the residual is
// a polynomial in w and a central difference is exact up to round-off.

#include "fluid/gls_cell.hpp"

#include <gtest/gtest.h>

#include <random>

namespace fsilab::fluid {
namespace {

template <int D>
struct RandomCell {
  static constexpr int N = (D + 1) * (D + 1);
  FluidCellData<D> cell;
  ElementVector<N> w;  // (Ū, P) per vertex, the kernel's dof order
  GlsCoefficients co;

  explicit RandomCell(unsigned seed) {
    std::mt19937 gen(seed);
    std::uniform_real_distribution<double> jitter(-0.2, 0.2), value(-1.0, 1.0);
    // A reference simplex scaled to a 1 cm cell and perturbed, as on the benchmark meshes.
    std::array<std::array<double, 3>, D + 1> x{};
    for (int i = 0; i < D; ++i) x[i + 1][i] = 1.0;
    for (auto& p : x)
      for (int k = 0; k < D; ++k) p[k] = 0.01 * (p[k] + jitter(gen));
    const AffineMap<D> map([&](int i) { return x[i].data(); });
    cell.G = p1_gradients<D>(map.J_inv_T);
    cell.abs_det = std::abs(map.det);
    cell.h = 0.015;
    for (int i = 0; i <= D; ++i)
      for (int a = 0; a < D; ++a) {
        cell.w(i, a) = value(gen);
        cell.u_old(i, a) = value(gen);
        cell.m(i, a) = 0.1 * value(gen);
      }
    for (int i = 0; i <= D; ++i) {
      for (int a = 0; a < D; ++a) w[i * (D + 1) + a] = cell.w(i, a);
      w[i * (D + 1) + D] = cell.p[i] = 100.0 * value(gen);
    }
    co.rho = 1000.0;
    co.mu = 1.0;
    co.k = co.k_delta = 0.001;
    co.stabilization = {1.0, 0.1, 4.0};
  }

  void set(const ElementVector<N>& values) {
    w = values;
    for (int i = 0; i <= D; ++i) {
      for (int a = 0; a < D; ++a) cell.w(i, a) = w[i * (D + 1) + a];
      cell.p[i] = w[i * (D + 1) + D];
    }
  }
  /// A(w) and A(w) w - b(w), with or without the Newton terms.
  std::pair<ElementMatrix<N>, ElementVector<N>> linearization(bool newton) const {
    const ReferenceTabulation tab(D, 1, 2);
    GlsCoefficients c = co;
    c.newton = newton;
    ElementMatrix<N> A = ElementMatrix<N>::Zero();
    ElementVector<N> b = ElementVector<N>::Zero();
    add_gls_cell<D>(cell, c, tab, A, b);
    return {A, A * w - b};
  }
};

template <int D>
void expect_newton_terms_cancel_in_the_residual() {
  for (unsigned seed = 1; seed <= 5; ++seed) {
    const RandomCell<D> cell(seed);
    const auto newton = cell.linearization(true).second, picard = cell.linearization(false).second;
    EXPECT_LT((newton - picard).norm(), 1e-12 * picard.norm()) << "D = " << D << ", seed " << seed;
  }
}

template <int D>
void expect_newton_matrix_is_the_residual_derivative() {
  constexpr int N = RandomCell<D>::N;
  for (unsigned seed = 1; seed <= 5; ++seed) {
    RandomCell<D> cell(seed);
    const auto w0 = cell.w;
    const ElementMatrix<N> A = cell.linearization(true).first;
    ElementMatrix<N> derivative;
    for (int j = 0; j < N; ++j) {
      const double step = 1e-6 * std::max(1.0, std::abs(w0[j]));
      ElementVector<N> w = w0;
      w[j] += step;
      cell.set(w);
      const ElementVector<N> plus = cell.linearization(false).second;
      w[j] = w0[j] - step;
      cell.set(w);
      const ElementVector<N> minus = cell.linearization(false).second;
      derivative.col(j) = (plus - minus) / (2.0 * step);
    }
    cell.set(w0);
    EXPECT_LT((derivative - A).norm(), 1e-7 * A.norm()) << "D = " << D << ", seed " << seed;
    // And the Picard matrix is not that derivative: the test can tell them apart.
    EXPECT_GT((derivative - cell.linearization(false).first).norm(), 1e-4 * A.norm());
  }
}

TEST(GlsCell, NewtonTermsCancelInTheResidual) {
  expect_newton_terms_cancel_in_the_residual<2>();
  expect_newton_terms_cancel_in_the_residual<3>();
}

TEST(GlsCell, NewtonMatrixIsTheDerivativeOfTheResidual) {
  expect_newton_matrix_is_the_residual_derivative<2>();
  expect_newton_matrix_is_the_residual_derivative<3>();
}

}  // namespace
}  // namespace fsilab::fluid
