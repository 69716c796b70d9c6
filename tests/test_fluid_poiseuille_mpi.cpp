// A pressure-driven channel (plane Poiseuille flow) through the traction condition -p n of
// fluid/navier_stokes.hpp: a channel of height H and length L, no-slip walls, p = dp on the
// inlet, do-nothing (p = 0) on the outlet, steady. The exact flow is u = dp/(2 mu L) y (H - y),
// with the flow rate Q = dp H^3 / (12 mu L) per unit depth.
//
// The exact flow satisfies the natural condition of each viscous form only where its
// tangential traction vanishes: with the laplacian form (mu du/dn - p n = -p_in n) it does at
// inlet and outlet, with the symmetric form (sigma n = -p_in n) it does not (sigma_xy = mu
// du/dy there), so that run fixes the tangential velocity u_y = 0 on inlet and outlet, the
// usual companion of a normal-traction inlet. The half channel with a symmetry line at the
// centre (fluid.symmetry) carries half the flow.
//
// P1 cannot represent the parabola, so the flow rate converges as h^2. Measured on these
// unstructured meshes: +3.13 % at h = H/8 and +0.90 % at H/16 (ratio 3.5) with the laplacian
// form, +0.81 % with the symmetric form and +0.95 % for the half channel at h = H/16. Bounds:
// 4.5 % at H/8, 1.5 % at H/16, an error ratio above 2.8, and inlet and outlet rates equal to
// 0.1 % (the GLS pressure stabilization perturbs the discrete divergence only slightly).
#include "core/gmsh_io.hpp"
#include "core/partition.hpp"
#include "fluid/boundary_conditions.hpp"
#include "fluid/navier_stokes.hpp"

#include "support/distributed_square.hpp"
#include "support/world.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

using namespace fsilab;
using namespace fsilab::fluid;

namespace {

constexpr double H = 1.0, L = 4.0, mu = 1.0, rho = 1.0, dp = 8.0;
constexpr double Q_exact = dp * H * H * H / (12.0 * mu * L);  // 1/6

Mesh channel(double height, double h) {
  GlobalMesh global;
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  if (rank == 0) global = unit_box_mesh(2, h, 0, {0, 0, 0}, {L, height, 0});
  return distribute(global, MPI_COMM_WORLD);
}

Teuchos::ParameterList direct() { return test::direct_solver(); }

FluidParameters parameters(ViscousForm form) {
  FluidParameters p;
  p.rho = rho;
  p.mu = mu;
  p.viscous_form = form;
  p.stabilization.kappa_nu = 4.0;  // viscosity dominates (cell Peclet ~ 0.03)
  p.nonlinear.tolerance = 1e-10;
  p.traction.boundaries = {"left"};
  p.traction.pressure = dp;
  p.outflow = {"right"};
  return p;
}

struct Rates {
  double inlet, outlet;
};

Rates solve(Mesh& mesh, const FluidParameters& p, bool fix_tangential_ends) {
  NavierStokes ns(mesh, p, direct());
  ns.add_velocity_condition(no_slip_condition(mesh, p.no_slip));
  for (const std::string& g : p.symmetry)
    ns.add_velocity_condition(no_slip_condition(mesh, {g}), {symmetry_axis(mesh, g)});
  if (fix_tangential_ends) ns.add_velocity_condition(no_slip_condition(mesh, {"left", "right"}), {1});
  ns.add_traction_condition(traction_condition(mesh, p.traction));
  const StepResult r = ns.solve_steady();
  EXPECT_GT(r.iterations, 0);
  return {ns.flow_rate(facet_tags(mesh, {"left"})), ns.flow_rate(facet_tags(mesh, {"right"}))};
}

/// The relative error of the flow rate.
double expect_flow_rate(const Rates& q, double exact, double tolerance, const std::string& what) {
  const double error = q.outlet / exact - 1.0;
  std::printf("  %s: Q inlet %.6f, outlet %.6f, exact %.6f (error %.3f %%)\n", what.c_str(), -q.inlet, q.outlet, exact,
              100.0 * error);
  EXPECT_NEAR(q.outlet, exact, tolerance * exact) << what;
  EXPECT_NEAR(-q.inlet, q.outlet, 1e-3 * exact) << what << ": mass is conserved";
  return error;
}

}  // namespace

TEST(FluidPoiseuille, StepWaveformHoldsThenRampsDown) {
  TractionSettings t;
  t.pressure = 100.0;
  t.shape = PulseShape::step;
  t.duration = 3e-3;
  t.ramp = 1e-4;
  EXPECT_DOUBLE_EQ(t.value(0.0), 100.0);
  EXPECT_DOUBLE_EQ(t.value(3e-3), 100.0);
  EXPECT_NEAR(t.value(3.05e-3), 50.0, 1e-9);
  EXPECT_DOUBLE_EQ(t.value(3.1e-3), 0.0);
  EXPECT_DOUBLE_EQ(t.value(1.0), 0.0);
  t.ramp = 0.0;  // a jump
  EXPECT_DOUBLE_EQ(t.value(3e-3), 100.0);
  EXPECT_DOUBLE_EQ(t.value(3.0001e-3), 0.0);
}

TEST(FluidPoiseuille, LaplacianFormGivesTheAnalyticFlowRateAtSecondOrder) {
  FluidParameters p = parameters(ViscousForm::laplacian);
  p.no_slip = {"bottom", "top"};
  double errors[2];
  for (int level = 0; level < 2; ++level) {
    const int n = 8 << level;
    Mesh mesh = channel(H, H / n);
    errors[level] = expect_flow_rate(solve(mesh, p, false), Q_exact, level == 0 ? 0.045 : 0.015,
                                     "laplacian, h = H/" + std::to_string(n));
  }
  std::printf("  error ratio %.2f\n", errors[0] / errors[1]);
  EXPECT_GT(errors[0] / errors[1], 2.8);  // h^2 would be 4 on nested meshes; these are not
}

TEST(FluidPoiseuille, SymmetricFormWithTangentialEndsGivesTheAnalyticFlowRate) {
  Mesh mesh = channel(H, H / 16);
  FluidParameters p = parameters(ViscousForm::symmetric);
  p.no_slip = {"bottom", "top"};
  expect_flow_rate(solve(mesh, p, true), Q_exact, 0.015, "symmetric, h = H/16");
}

TEST(FluidPoiseuille, HalfChannelWithASymmetryLineCarriesHalfTheFlow) {
  Mesh mesh = channel(H / 2, H / 16);
  FluidParameters p = parameters(ViscousForm::laplacian);
  p.no_slip = {"top"};
  p.symmetry = {"bottom"};
  expect_flow_rate(solve(mesh, p, false), 0.5 * Q_exact, 0.015, "half channel, h = H/16");
}

TEST(FluidPoiseuille, SymmetryNeedsAStraightAxisParallelGroup) {
  // The unit square as two triangles; "bottom" is the line y = 0, "bent" (right and top sides)
  // turns a corner.
  GlobalMesh global;
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  if (rank == 0) {
    global.x = {0, 0, 1, 0, 1, 1, 0, 1};
    global.cells = {0, 1, 2, 0, 2, 3};
    global.cell_marker = {1, 1};
    global.facets = {1, 2, 2, 3, 0, 1};
    global.facet_marker = {1, 1, 2};
    global.names.cell_groups = {{"domain", 1}};
    global.names.facet_groups = {{"bent", 1}, {"bottom", 2}};
  }
  Mesh mesh = distribute(global, MPI_COMM_WORLD);
  EXPECT_EQ(symmetry_axis(mesh, "bottom"), 1);
  EXPECT_THROW(symmetry_axis(mesh, "bent"), std::runtime_error);
}

TEST(FluidPoiseuille, ReusedFactorizationReachesNewtonsStartUpFlow) {
  // The channel starting from rest under the pressure drop, 10 steps of 0.02: with the
  // factorization kept while the iteration contracts (nonlinear.refactor_contraction), each
  // step reaches Newton's state to the iteration's tolerance with a fraction of its
  // factorizations (measured: 2 factorizations in 97 iterations, against Newton's 50 in 50; states
  // 4e-12 apart).
  std::vector<la::Vector> states;
  std::vector<int> factorizations, iterations;
  for (double contraction : {0.0, 0.25}) {
    Mesh mesh = channel(H, H / 8);
    FluidParameters p = parameters(ViscousForm::laplacian);
    p.nonlinear.refactor_contraction = contraction;
    NavierStokes ns(mesh, p, direct());
    ns.add_velocity_condition(no_slip_condition(mesh, p.no_slip));
    ns.add_traction_condition(traction_condition(mesh, p.traction));
    int f = 0, its = 0;
    for (int n = 1; n <= 10; ++n) {
      const StepResult r = ns.step(0.02 * n, 0.02);
      f += r.factorizations;
      its += r.iterations;
    }
    states.emplace_back(ns.solution(), Teuchos::Copy);
    factorizations.push_back(f);
    iterations.push_back(its);
  }
  states[1].update(-1.0, states[0], 1.0);
  const double difference = states[1].normInf() / states[0].normInf();
  if (test::world_rank() == 0)
    std::printf(
        "  Newton: %d iterations, %d factorizations; reuse: %d iterations, %d factorizations; "
        "difference %.2e\n",
        iterations[0], factorizations[0], iterations[1], factorizations[1], difference);
  EXPECT_EQ(factorizations[0], iterations[0]);
  EXPECT_LT(2 * factorizations[1], iterations[1]);
  EXPECT_LT(difference, 1e-8);
}
