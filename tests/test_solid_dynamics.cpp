// The time schemes on an undamped free vibration: a cantilever (1 x 0.2, clamped on the left,
// St. Venant–Kirchhoff, P2) released from the undeformed state with a bending velocity field
// and no load. The energy 1/2 v.M v + W(u) of the exact solution is constant:
//  * newmark (trapezoidal) and midpoint must keep it, to the tolerances stated below, in the
//    quasi-linear regime (tip amplitude ~3e-4 of the length) where the trapezoidal rule is exactly
//    conservative up to the O(amplitude) nonlinearity, and stay bounded at large amplitude;
//  * generalized-alpha with rho_inf = 0.5 must dissipate (energy never rises, and falls);
//  * every scheme must converge at second order in dt.
#include "core/gmsh_io.hpp"
#include "core/partition.hpp"
#include "solid/dynamics.hpp"

#include <Teuchos_ParameterList.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

using namespace fsilab;
using namespace fsilab::solid;

namespace {

struct Beam {
  Mesh mesh;
  std::unique_ptr<SolidOperator> op;
  std::vector<int> clamped;
};

Beam make_beam() {
  Beam b;
  GlobalMesh global;
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  if (rank == 0) global = unit_box_mesh(2, 0.1, 0, {0, 0, 0}, {1.0, 0.2, 0});
  b.mesh = distribute(global, MPI_COMM_WORLD);
  b.op = std::make_unique<SolidOperator>(b.mesh, 2, make_material("stvk", 1.0, 1.5), 1.0);
  b.clamped = b.op->boundary_dofs({b.mesh.names.facet_tag("left")});
  return b;
}

LinearSolver direct() {
  Teuchos::ParameterList p;
  p.set("type", "direct");
  return LinearSolver(p);
}

struct History {
  std::vector<double> energy;
  double tip_uy = 0.0;
};

/// `steps` steps of dt without load, from u = 0, v_y = speed X^2 (smooth, zero at the clamp).
History vibrate(Beam& b, const TimeScheme& scheme, double speed, double dt, int steps) {
  LinearSolver solver = direct();
  NewtonSettings newton;
  newton.relative_tolerance = 1e-12;
  la::Vector u0(b.op->space().owned_map()), v0(b.op->space().owned_map());
  b.op->space().interpolate(v0,
                            [&](const std::array<double, 3>& X, int k) { return k == 1 ? speed * X[0] * X[0] : 0.0; });
  Dynamics dyn(*b.op, scheme, b.clamped, solver, newton);
  dyn.initialize(u0, v0);
  History h;
  h.energy.push_back(dyn.total_energy());
  for (int n = 0; n < steps; ++n) {
    dyn.step(dt);
    h.energy.push_back(dyn.total_energy());
  }
  // The tip's vertical displacement: the owned dof of the node nearest (1, 0.1), reduced.
  double local = 0.0, best = 1e9;
  auto uv = dyn.displacement().getData(0);
  for (int n = 0; n < b.op->space().num_owned_nodes(); ++n) {
    const auto X = b.op->space().node_coordinates(n);
    const double d = std::hypot(X[0] - 1.0, X[1] - 0.1);
    if (d < best) best = d, local = uv[n * 2 + 1];
  }
  struct {
    double d;
    int rank;
  } in{best, b.mesh.rank()}, out{};
  MPI_Allreduce(&in, &out, 1, MPI_DOUBLE_INT, MPI_MINLOC, MPI_COMM_WORLD);
  MPI_Bcast(&local, 1, MPI_DOUBLE, out.rank, MPI_COMM_WORLD);
  h.tip_uy = local;
  return h;
}

double max_relative_drift(const History& h) {
  double drift = 0.0;
  for (double e : h.energy) drift = std::max(drift, std::abs(e - h.energy[0]) / h.energy[0]);
  return drift;
}

// The first bending period of this beam is about 19 s: 40 steps of 1.0 cover two periods.
constexpr double dt = 1.0;
constexpr int steps = 40;

}  // namespace

TEST(SolidDynamics, ConservingSchemesKeepTheEnergy) {
  Beam b = make_beam();
  for (const TimeScheme& s : {TimeScheme::newmark(), TimeScheme::midpoint()}) {
    const double small = max_relative_drift(vibrate(b, s, 1e-4, dt, steps));
    // Tip amplitude ~0.06 (large rotations), one period with dt = 0.25: neither scheme
    // conserves a nonlinear energy exactly (and both are known to go unstable on stiff
    // nonlinear problems at large dt: with dt = 1 here the midpoint rule's Newton fails).
    const double large = max_relative_drift(vibrate(b, s, 0.02, 0.25, 80));
    std::printf("  %s: max |E - E0| / E0 = %.2e (tip amplitude ~3e-4), %.2e (tip amplitude ~0.06)\n", s.name.c_str(),
                small, large);
    EXPECT_LT(small, 1e-6);  // quasi-linear: conserved up to the O(amplitude) nonlinearity
    EXPECT_LT(large, 1e-2);
  }
}

TEST(SolidDynamics, GeneralizedAlphaDissipates) {
  Beam b = make_beam();
  const History h = vibrate(b, TimeScheme::generalized_alpha(0.5), 1e-4, dt, steps);
  // The physical energy is not the scheme's algorithmic energy, so it may tick up within a
  // period; it must never exceed its start by more than that ripple, and must fall.
  double highest = 0.0;
  for (double e : h.energy) highest = std::max(highest, e / h.energy[0]);
  std::printf("  generalized-alpha(0.5): E_end / E0 = %.4f, max E / E0 = %.6f\n", h.energy.back() / h.energy[0],
              highest);
  EXPECT_LT(highest, 1.0 + 1e-3);
  EXPECT_LT(h.energy.back(), 0.99 * h.energy[0]);
}

TEST(SolidDynamics, SecondOrderInTime) {
  // The order of a scheme shows only where dt resolves every mode: on the beam mesh the
  // modes with omega dt > 1 dominate the error and pull the observed order to ~1.4 for all
  // three schemes alike. So: a unit square of a few P1 cells (omega_max dt < 1 for
  // dt <= 0.025), clamped on the left, in a large nonlinear free vibration (tip ~0.3).
  GlobalMesh global;
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  if (rank == 0) global = unit_box_mesh(2, 1.0, 0);
  Beam b;
  b.mesh = distribute(global, MPI_COMM_WORLD);
  b.op = std::make_unique<SolidOperator>(b.mesh, 1, make_material("stvk", 1.0, 1.5), 1.0);
  b.clamped = b.op->boundary_dofs({b.mesh.names.facet_tag("left")});
  for (const TimeScheme& s : {TimeScheme::newmark(), TimeScheme::midpoint(), TimeScheme::generalized_alpha(0.8)}) {
    // u at T = 1 for dt = 0.025 / 2^k: the differences of successive runs shrink by 4.
    std::vector<double> tip;
    for (int k = 0; k < 4; ++k) tip.push_back(vibrate(b, s, 0.5, 0.025 / (1 << k), 40 << k).tip_uy);
    const double order = std::log2(std::abs(tip[1] - tip[2]) / std::abs(tip[2] - tip[3]));
    std::printf("  %s: u_tip(T) = %.9f %.9f %.9f %.9f, observed order %.2f\n", s.name.c_str(), tip[0], tip[1], tip[2],
                tip[3], order);
    EXPECT_NEAR(order, 2.0, 0.15);
  }
}
