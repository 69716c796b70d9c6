// The unified continuum solver on small problems, on 1 and 2 ranks:
// * with every cell given the fluid phase (the solid region made fluid), it is the fluid
//   solver: the same cells, boundary data and Newton iteration, solved for increments
//   instead of iterates — the two agree to solver round-off, forces included;
// * a solid block under a prescribed homogeneous simple shear, x = (I + t A) X with A
//   nilpotent: the exact motion has zero acceleration and a uniform stress, so the solver
//   must reproduce it; its stress state F equals I + t A and the mesh's own gradient, and the
//   neo-Hookean Cauchy stress of that F equals the paper's rate form (7) integrated along the
//   same motion (both exact for a constant nilpotent velocity gradient).
#include "core/gmsh_io.hpp"
#include "core/partition.hpp"
#include "fluid/navier_stokes.hpp"
#include "solid/material.hpp"
#include "unified/solid_stress.hpp"
#include "unified/unified_continuum.hpp"

#include "support/distributed_square.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace fsilab;

namespace {

Mesh square(double h) { return test::distributed_square(h); }
Teuchos::ParameterList direct() { return test::direct_solver(); }

double max_abs(const std::vector<double>& v, MPI_Comm comm) {
  double local = 0.0, global = 0.0;
  for (double x : v) local = std::max(local, std::abs(x));
  MPI_Allreduce(&local, &global, 1, MPI_DOUBLE, MPI_MAX, comm);
  return global;
}

}  // namespace

TEST(UnifiedContinuum, AllFluidPhaseIsTheFluidSolver) {
  Mesh mesh_f = square(0.1), mesh_u = square(0.1);
  fluid::FluidParameters p;
  p.rho = 1.0;
  p.mu = 0.01;
  p.nonlinear.tolerance = 1e-11;
  // Channel flow: a ramped parabola in on the left, walls top and bottom, free outflow right.
  const fluid::VelocityCondition inflow{{mesh_f.names.facet_tag("left")}, [](const std::array<double, 3>& x, double t) {
                                          return std::array<double, 3>{4 * x[1] * (1 - x[1]) * std::min(1.0, t), 0, 0};
                                        }};
  const fluid::VelocityCondition walls{{mesh_f.names.facet_tag("bottom"), mesh_f.names.facet_tag("top")},
                                       [](const std::array<double, 3>&, double) {
                                         return std::array<double, 3>{0, 0, 0};
                                       }};
  fluid::NavierStokes ns(mesh_f, p, direct());
  ns.add_velocity_condition(inflow);
  ns.add_velocity_condition(walls);
  unified::UnifiedSettings settings;
  settings.tolerance = 1e-11;
  const std::vector<int> fixed = {mesh_u.names.facet_tag("left"), mesh_u.names.facet_tag("right"),
                                  mesh_u.names.facet_tag("bottom"), mesh_u.names.facet_tag("top")};
  unified::UnifiedContinuum uc(mesh_u, std::vector<char>(mesh_u.num_cells(), 0), p,
                               {solid::make_material("stvk", 1.0, 1.0), 1.0, {}}, settings, fixed, direct());
  uc.add_velocity_condition(inflow);
  uc.add_velocity_condition(walls);

  const double k = 0.1;
  for (int n = 1; n <= 5; ++n) {
    ns.step(n * k, k);
    uc.step(n * k, k);
  }
  std::vector<double> diff;
  auto a = ns.solution().getData(0);
  auto b = uc.solution().getData(0);
  for (int i = 0; i < ns.space().num_owned_dofs(); ++i) diff.push_back(a[i] - b[i]);
  const double scale = ns.solution().normInf();
  EXPECT_GT(scale, 0.5);
  EXPECT_LT(max_abs(diff, MPI_COMM_WORLD), 1e-8 * scale);
  const auto fa = ns.force_on({mesh_f.names.facet_tag("bottom")});
  const auto fb = uc.force_on({mesh_u.names.facet_tag("bottom")});
  std::printf("  wall force: fluid solver (%.10e, %.10e), unified (%.10e, %.10e)\n", fa[0], fa[1], fb[0], fb[1]);
  EXPECT_GT(std::abs(fa[0]), 1e-3);
  EXPECT_NEAR(fa[0], fb[0], 1e-8 * std::abs(fa[0]));
  EXPECT_NEAR(fa[1], fb[1], 1e-8 * std::abs(fa[0]));
  // No solid cell: the mesh must not have moved.
  EXPECT_EQ(mesh_u.x, mesh_f.x);
}

TEST(UnifiedContinuum, SolidBlockUnderSimpleShearCarriesTheLawsStress) {
  Mesh mesh = square(0.125);
  const double gamma = 0.8, mu = 2.0, lambda = 3.0, rho = 5.0, k = 0.05;
  Eigen::Matrix2d A;
  A << 0.0, gamma, 0.0, 0.0;  // u = gamma X_2 e_1: simple shear, A^2 = 0
  // The boundary data are given by the current position x; the shear moves no point in x_2,
  // so the material point's X_2 (all the velocity A X needs) is the current x_2.
  const fluid::VelocityCondition shear{{mesh.names.facet_tag("left"), mesh.names.facet_tag("right"),
                                        mesh.names.facet_tag("bottom"), mesh.names.facet_tag("top")},
                                       [gamma](const std::array<double, 3>& x, double) {
                                         return std::array<double, 3>{gamma * x[1], 0, 0};
                                       }};
  const solid::Material law = solid::make_material("neo-hookean", mu, lambda);
  unified::UnifiedSettings settings;
  settings.tolerance = 1e-12;
  unified::UnifiedContinuum uc(mesh, std::vector<char>(mesh.num_cells(), 1), fluid::FluidParameters{}, {law, rho, {}},
                               settings, {}, direct());
  uc.add_velocity_condition(shear);
  // Start from the exact velocity, so the step tests the balance rather than a start-up transient.
  {
    auto u = uc.solution().getDataNonConst(0);
    for (int n = 0; n < uc.space().num_owned_nodes(); ++n) u[n * 3] = gamma * uc.space().node_coordinates(n)[1];
  }
  Eigen::Matrix2d tau = Eigen::Matrix2d::Zero();
  const int steps = 10;
  for (int n = 1; n <= steps; ++n) {
    uc.step(n * k, k);
    tau = unified::advance_rate_stress<2>(tau, A, mu, k);  // L = A (I + tA)^{-1} = A
  }
  const double t = steps * k;
  const Eigen::Matrix2d F_exact = Eigen::Matrix2d::Identity() + t * A;
  std::vector<double> f_error, stress_error, velocity_error;
  for (int c = 0; c < mesh.num_cells(); ++c) {
    const Eigen::Matrix2d F = uc.deformation_gradients()[c].topLeftCorner<2, 2>();
    f_error.push_back((F - F_exact).cwiseAbs().maxCoeff());
    const Eigen::Matrix2d sigma = unified::cauchy_stress<2>(law, F);
    stress_error.push_back((sigma - tau).cwiseAbs().maxCoeff() / (mu * gamma * t));
  }
  auto u = uc.solution().getData(0);
  for (int n = 0; n < uc.space().num_owned_nodes(); ++n) {
    const auto x = uc.space().node_coordinates(n);
    velocity_error.push_back(u[n * 3] - gamma * x[1]);
    velocity_error.push_back(u[n * 3 + 1]);
  }
  const double ef = max_abs(f_error, MPI_COMM_WORLD), es = max_abs(stress_error, MPI_COMM_WORLD),
               ev = max_abs(velocity_error, MPI_COMM_WORLD);
  std::printf("  |F - (I + tA)| %.2e, |sigma(F) - tau_rate| / (mu gamma t) %.2e, velocity %.2e, drift %.2e\n", ef, es,
              ev, uc.stress_state_drift());
  EXPECT_LT(ef, 1e-10);
  EXPECT_LT(es, 1e-10);
  EXPECT_LT(ev, 1e-9);
  EXPECT_LT(uc.stress_state_drift(), 1e-10);
}

TEST(UnifiedContinuum, SplitIterationReachesTheCoupledSolution) {
  // The channel flow of the first test, with all cells fluid, by both iterations.
  fluid::FluidParameters p;
  p.rho = 1.0;
  p.mu = 0.01;
  std::vector<la::Vector> results;
  std::vector<int> iterations;
  for (bool split : {false, true}) {
    Mesh mesh = square(0.1);
    const fluid::VelocityCondition inflow{
        {mesh.names.facet_tag("left")}, [](const std::array<double, 3>& x, double t) {
          return std::array<double, 3>{4 * x[1] * (1 - x[1]) * std::min(1.0, t), 0, 0};
        }};
    const fluid::VelocityCondition walls{{mesh.names.facet_tag("bottom"), mesh.names.facet_tag("top")},
                                         [](const std::array<double, 3>&, double) {
                                           return std::array<double, 3>{0, 0, 0};
                                         }};
    unified::UnifiedSettings settings;
    settings.tolerance = 1e-10;
    settings.max_iterations = 200;
    settings.max_cut_backs = 0;
    settings.split = split;
    const std::vector<int> fixed = {mesh.names.facet_tag("left"), mesh.names.facet_tag("right"),
                                    mesh.names.facet_tag("bottom"), mesh.names.facet_tag("top")};
    unified::UnifiedContinuum uc(mesh, std::vector<char>(mesh.num_cells(), 0), p,
                                 {solid::make_material("stvk", 1.0, 1.0), 1.0, {}}, settings, fixed, direct());
    uc.add_velocity_condition(inflow);
    uc.add_velocity_condition(walls);
    uc.set_outflow({mesh.names.facet_tag("right")});
    int its = 0;
    for (int n = 1; n <= 3; ++n) its += uc.step(n * 0.1, 0.1).iterations;
    results.emplace_back(uc.solution(), Teuchos::Copy);
    iterations.push_back(its);
  }
  results[1].update(-1.0, results[0], 1.0);
  const double difference = results[1].normInf() / results[0].normInf();
  std::printf("  coupled %d iterations, split %d; relative difference %.2e\n", iterations[0], iterations[1],
              difference);
  EXPECT_LT(difference, 1e-7);
  EXPECT_GT(iterations[1], iterations[0]);
}

// The step's first iterate is the last velocity: a stiff block clamped on its sides and set
// moving inwards fast enough that one step at that speed would turn its cells inside out. The
// block's stiffness stops it within the step (its period is far below the step), so the
// step's solution hardly moves it: the step must be solved from rest, with no cut-back, and
// counted. A slow start is left alone.
TEST(UnifiedContinuum, AStartThatInvertsACellIsBegunAgainFromRest) {
  const double k = 0.1;
  for (const double speed : {20.0, 2.0}) {  // k * speed: 2 turns the cells over, 0.2 does not
    Mesh mesh = square(0.125);
    const fluid::VelocityCondition clamp{{mesh.names.facet_tag("left"), mesh.names.facet_tag("right"),
                                          mesh.names.facet_tag("bottom"), mesh.names.facet_tag("top")},
                                         [](const std::array<double, 3>&, double) {
                                           return std::array<double, 3>{0, 0, 0};
                                         }};
    unified::UnifiedSettings settings;
    settings.tolerance = 1e-10;
    settings.max_cut_backs = 0;
    unified::UnifiedContinuum uc(mesh, std::vector<char>(mesh.num_cells(), 1), fluid::FluidParameters{},
                                 {solid::make_material("neo-hookean", 1e6, 1e6), 1.0, {}}, settings, {}, direct());
    uc.add_velocity_condition(clamp);
    {
      auto u = uc.solution().getDataNonConst(0);
      for (int n = 0; n < uc.space().num_owned_nodes(); ++n)
        u[n * 3] = -speed * (uc.space().node_coordinates(n)[0] - 0.5);
    }
    const std::vector<double> X = mesh.x;
    const unified::UnifiedStepResult r = uc.step(k, k);
    std::vector<double> moved(X.size());
    for (std::size_t i = 0; i < X.size(); ++i) moved[i] = mesh.x[i] - X[i];
    double smallest = 1.0;
    for (int c = 0; c < mesh.num_cells(); ++c) smallest = std::min(smallest, mesh.cell_volume(c));
    std::printf("  k * speed %.1f: begun from rest %d time(s), %d iterations, largest move %.2e\n", k * speed,
                r.rest_starts, r.iterations, max_abs(moved, MPI_COMM_WORLD));
    EXPECT_EQ(r.rest_starts, k * speed > 1.0 ? 1 : 0);
    EXPECT_EQ(r.cut_backs, 0);
    EXPECT_GT(smallest, 0.0);
    EXPECT_LT(max_abs(moved, MPI_COMM_WORLD), 1e-3 * k * speed);
  }
}
