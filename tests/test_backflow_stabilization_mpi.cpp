// The backflow stabilization of a do-nothing outlet (fluid/backflow_stabilization.hpp) on the
// unit square's right side (outward normal +x), on 1 and 2 ranks:
// * flow leaving through the outlet is untouched: no cell gets a coefficient;
// * a uniform backflow u gets the traction beta rho (u.n)_- u: the coefficients sum to
//   beta rho |u.n| |outlet|, so the energy it removes, sum c_j |u_j|^2, is beta rho |u.n| |u|^2
//   |outlet| — 2 beta times the kinetic energy the backflow carries in;
// * where only part of the outlet has backflow, only the facets there are stabilized.
#include "fluid/backflow_stabilization.hpp"

#include "support/distributed_square.hpp"
#include "support/world.hpp"

#include <gtest/gtest.h>

#include <array>
#include <functional>
#include <vector>

using namespace fsilab;
using test::sum_over;

namespace {

constexpr double beta = 0.5, rho = 1060.0;

struct Sums {
  double coefficient = 0.0;  ///< sum of every c_j
  double energy = 0.0;       ///< sum of c_j |u_j|^2
  double highest_y = 0.0;    ///< the highest vertex y with c_j > 0
};

/// The coefficients of every cell for the velocity field u(x), (u, p) interleaved per vertex.
Sums stabilize(const Mesh& mesh, const std::function<std::array<double, 2>(const double*)>& u) {
  const fluid::BackflowStabilization backflow(mesh, {mesh.names.facet_tag("right")}, beta * rho);
  Sums s;
  for (int c = 0; c < mesh.num_cells(); ++c) {
    std::array<int, 9> dofs{};
    std::array<double, 9> w{};
    for (int j = 0; j < 3; ++j) {
      const double* x = mesh.vertex(mesh.cell_vertices(c)[j]);
      const auto uj = u(x);
      for (int e = 0; e < 3; ++e) dofs[j * 3 + e] = j * 3 + e;
      w[j * 3] = uj[0], w[j * 3 + 1] = uj[1];
    }
    std::array<double, 4> cj{};
    if (!backflow.coefficients(mesh, c, dofs.data(), w.data(), cj)) continue;
    for (int j = 0; j < 3; ++j) {
      EXPECT_GE(cj[j], 0.0);
      s.coefficient += cj[j];
      s.energy += cj[j] * (w[j * 3] * w[j * 3] + w[j * 3 + 1] * w[j * 3 + 1]);
      if (cj[j] > 0.0) {
        const double y = mesh.vertex(mesh.cell_vertices(c)[j])[1];
        s.highest_y = std::max(s.highest_y, y);
      }
    }
  }
  s.coefficient = sum_over(s.coefficient), s.energy = sum_over(s.energy);
  return s;
}

}  // namespace

TEST(BackflowStabilization, OutflowIsUntouched) {
  const Mesh mesh = test::distributed_square(0.1);
  const Sums s = stabilize(mesh, [](const double*) { return std::array<double, 2>{1.0, 0.3}; });
  EXPECT_EQ(s.coefficient, 0.0);
}

TEST(BackflowStabilization, UniformBackflowRemovesTwiceBetaItsEnergyInflow) {
  const Mesh mesh = test::distributed_square(0.1);
  const std::array<double, 2> u{-0.8, 0.6};  // u.n = -0.8, |u|^2 = 1
  const Sums s = stabilize(mesh, [&](const double*) { return u; });
  EXPECT_NEAR(s.coefficient, beta * rho * 0.8 * 1.0, 1e-9);
  EXPECT_NEAR(s.energy, 2.0 * beta * (0.5 * rho * 0.8 * 1.0 * 1.0), 1e-9);
}

TEST(BackflowStabilization, OnlyTheFacetsWithBackflow) {
  const Mesh mesh = test::distributed_square(0.1);
  // Backflow below y = 0.5, outflow above it.
  const Sums s = stabilize(mesh, [](const double* x) { return std::array<double, 2>{x[1] - 0.5, 0.0}; });
  EXPECT_GT(s.coefficient, 0.0);
  // The lumped integral of beta rho |u.n| over the lower half, exact on facets that lie wholly
  // in it: beta rho int_0^0.5 (0.5 - y) dy = beta rho / 8, up to the facet at y = 0.5.
  EXPECT_NEAR(s.coefficient, beta * rho / 8.0, beta * rho * 0.1 * 0.1);
  EXPECT_LE(s.highest_y, 0.5 + 1e-12);  // this rank's stabilized vertices
}
