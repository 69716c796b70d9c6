// The parts of the unified continuum on their own, on 1 and 2 ranks, under affine motions
// whose exact answers P1 reproduces:
// * the solid state: an accepted step with Ū = A X gives F = I + k A in every solid cell,
//   which agrees with the mesh moved by the same Ū, and the volume change is det F - 1;
// * the material probe: the displacement of a material point after the mesh has moved far
//   enough for the point's current position to lie in another cell is the motion's, because
//   the point is held in its reference cell;
// * the phase kernels: an elastic cell at rest is in balance and its weight is rho g |K_0|,
//   an iterate that inverts the cell is refused, and only the fluid's residual is fluid load.
#include "core/assembler.hpp"
#include "unified/elastic_solid_kernel.hpp"
#include "unified/fluid_kernel.hpp"
#include "unified/material_probe.hpp"
#include "unified/solid_state.hpp"
#include "unified/solid_stress.hpp"

#include "support/distributed_square.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace fsilab;

namespace {

/// Ū = A X + b at every node of a ghosted (u, p) vector of `space`, from the reference X.
la::Vector affine_velocity(const FunctionSpace& space, const std::vector<double>& X, const Eigen::Matrix2d& A,
                           const Eigen::Vector2d& b) {
  la::Vector w(space.overlap_map());
  auto values = w.getDataNonConst(0);
  for (int n = 0; n < space.num_nodes(); ++n) {
    const int v = space.node_vertex(n);
    const Eigen::Vector2d u = A * Eigen::Vector2d(X[2 * v], X[2 * v + 1]) + b;
    values[n * 3] = u[0], values[n * 3 + 1] = u[1];
  }
  return w;
}

/// Moves every vertex by k (A X + b).
void move(Mesh& mesh, const std::vector<double>& X, const Eigen::Matrix2d& A, const Eigen::Vector2d& b, double k) {
  for (int v = 0; v < mesh.num_vertices(); ++v) {
    const Eigen::Vector2d x = Eigen::Vector2d(X[2 * v], X[2 * v + 1]);
    const Eigen::Vector2d y = x + k * (A * x + b);
    mesh.x[2 * v] = y[0], mesh.x[2 * v + 1] = y[1];
  }
}

}  // namespace

TEST(UnifiedParts, AnAcceptedAffineStepGivesTheExactDeformationGradient) {
  Mesh mesh = test::distributed_square(0.25);
  const std::vector<double> X = mesh.x;
  const FunctionSpace space(mesh, 1, 3);
  const Assembler assembler(space);
  const double k = 0.1, mu = 2.0;
  Eigen::Matrix2d A;
  A << 0.3, 0.8, -0.2, 0.1;
  unified::SolidState state(mesh, std::vector<char>(mesh.num_cells(), 1), true, mu);
  state.accept(assembler, affine_velocity(space, X, A, {0.5, -0.4}), k);
  move(mesh, X, A, {0.5, -0.4}, k);

  const Eigen::Matrix2d F = Eigen::Matrix2d::Identity() + k * A;
  const Eigen::Matrix2d tau = unified::advance_rate_stress<2>(
      Eigen::Matrix2d::Zero(), unified::step_velocity_gradient<2>(Eigen::Matrix2d::Identity(), F, k), mu, k);
  for (int c = 0; c < mesh.num_cells(); ++c) {
    EXPECT_LT((state.F(c).topLeftCorner<2, 2>() - F).cwiseAbs().maxCoeff(), 1e-14) << c;
    EXPECT_LT((state.tau(c).topLeftCorner<2, 2>() - tau).cwiseAbs().maxCoeff(), 1e-13) << c;
  }
  EXPECT_LT(state.geometry_drift(), 1e-14);
  const unified::SolidVolumeChange volume = state.volume_change();
  EXPECT_NEAR(volume.total, F.determinant() - 1.0, 1e-14);
  EXPECT_NEAR(volume.max_cell, std::abs(F.determinant() - 1.0), 1e-14);

  // A saved state comes back as it was.
  const unified::SolidState::Saved saved = state.save();
  state.accept(assembler, affine_velocity(space, X, A, {0, 0}), k);
  state.restore(saved);
  EXPECT_LT((state.F(0).topLeftCorner<2, 2>() - F).cwiseAbs().maxCoeff(), 1e-14);
}

TEST(UnifiedParts, TheMaterialProbeFollowsTheMaterialPoint) {
  Mesh mesh = test::distributed_square(0.125);
  const std::vector<double> X = mesh.x;
  const unified::MaterialProbe probe(mesh, X, {0.37, 0.52, 0.0});
  Eigen::Matrix2d B;
  B << 0.1, 0.2, -0.05, 0.15;
  for (const double s : {1.0, 2.0}) {  // the second motion takes the point two cells away
    const Eigen::Vector2d b(0.15 * s, -0.1 * s);
    move(mesh, X, s * B, b, 1.0);
    const std::array<double, 3> u = probe.displacement();
    const Eigen::Vector2d exact = s * B * Eigen::Vector2d(0.37, 0.52) + b;
    EXPECT_NEAR(u[0], exact[0], 1e-14);
    EXPECT_NEAR(u[1], exact[1], 1e-14);
  }
  EXPECT_THROW(unified::MaterialProbe(mesh, X, {1.5, 0.5, 0.0}).displacement(), std::runtime_error);
}

TEST(UnifiedParts, EachPhaseKernelAssemblesItsOwnCell) {
  Mesh mesh = test::distributed_square(0.25);
  constexpr int N = unified::PhaseKernel<2>::N;
  const unified::SolidState state(mesh, std::vector<char>(mesh.num_cells(), 1), false, 2.0);
  unified::ElasticSolidParameters solid;
  solid.law = solid::make_material("neo-hookean", 2.0, 3.0);
  solid.rho = 5.0;
  solid.shear_modulus = 2.0;
  solid.gravity = {0.0, -2.0};
  const double k = 0.1;
  const unified::ElasticSolidKernel<2> elastic(solid, state, k);
  const int dofs[N] = {0, 1, 2, 3, 4, 5, 6, 7, 8};
  double rest[N] = {};
  ElementMatrix<N> Ae = ElementMatrix<N>::Zero();
  ElementVector<N> minus_r = ElementVector<N>::Zero();
  ASSERT_TRUE(elastic.add_cell({0, mesh.cell_vertices(0), dofs, rest, rest}, Ae, minus_r));
  const double V0 = 0.5 / std::abs(state.reference_inverse(0).determinant());
  double weight = 0.0, horizontal = 0.0;
  for (int i = 0; i < 3; ++i) horizontal += minus_r[i * 3], weight += minus_r[i * 3 + 1];
  EXPECT_NEAR(horizontal, 0.0, 1e-14);
  EXPECT_NEAR(weight, solid.rho * -2.0 * V0, 1e-14);
  EXPECT_GT(Ae(0, 0), 0.0);  // the mass 2 rho / k M_0 at least
  EXPECT_FALSE(elastic.carries_fluid_load());

  // Ū that folds the cell over in the step: F = I + k grad_X Ū = diag(-1, 1).
  double fold[N] = {};
  const double* v0 = mesh.vertex(mesh.cell_vertices(0)[0]);
  for (int i = 0; i < 3; ++i) {
    const double* v = mesh.vertex(mesh.cell_vertices(0)[i]);
    fold[i * 3] = -20.0 * (v[0] - v0[0]);
  }
  EXPECT_FALSE(elastic.add_cell({0, mesh.cell_vertices(0), dofs, fold, rest}, Ae, minus_r));

  const std::vector<double> mesh_velocity(mesh.x.size(), 0.0);
  const unified::FluidKernel<2> fluid(mesh, fluid::FluidParameters{}, mesh_velocity, k, true);
  EXPECT_TRUE(fluid.carries_fluid_load());
  Ae.setZero(), minus_r.setZero();
  EXPECT_TRUE(fluid.add_cell({0, mesh.cell_vertices(0), dofs, rest, rest}, Ae, minus_r));
  EXPECT_LT(minus_r.cwiseAbs().maxCoeff(), 1e-14);  // a fluid at rest is in balance
}
