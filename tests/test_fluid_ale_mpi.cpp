// ALE on a moving mesh, on 1 and 2 ranks:
// * geometric conservation: a uniform flow stays uniform, to round-off, while the linear
//   smoother moves the mesh non-trivially (the top wall waves, the interior follows);
// * the mesh velocity is the discrete rate of the vertex positions: sum of k M = x - X;
// * the smoother keeps the mesh valid and its quality is reported; an inverted cell stops
//   the run with a message naming it.
#include "core/gmsh_io.hpp"
#include "core/partition.hpp"
#include "core/run_record.hpp"
#include "fluid/mesh_motion.hpp"
#include "fluid/mesh_quality.hpp"
#include "fluid/navier_stokes.hpp"

#include "support/distributed_square.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace fsilab;
using namespace fsilab::fluid;

namespace {

Mesh square(double h) { return test::distributed_square(h); }
Teuchos::ParameterList direct() { return test::direct_solver(); }

// The top wall moves up and down as a sine bump of amplitude `a`; the other sides stay.
LinearSmoother waving_top(Mesh& mesh, double a) {
  const int top = mesh.names.facet_tag("top");
  std::vector<int> fixed;
  for (const auto& [name, tag] : mesh.names.facet_groups)
    if (tag != top) fixed.push_back(tag);
  BoundaryMotion wave{{top}, [a](const std::array<double, 3>& X, double t) {
                        return std::array<double, 3>{0.0, a * std::sin(M_PI * X[0]) * std::sin(2 * M_PI * t), 0.0};
                      }};
  return LinearSmoother(mesh, {wave}, fixed, direct());
}

}  // namespace

TEST(FluidAle, UniformFlowStaysUniformOnAMovingMesh) {
  Mesh mesh = square(0.1);
  const std::array<double, 3> c = {1.0, 0.5, 0.0};
  FluidParameters p;
  p.rho = 1.0;
  p.mu = 0.01;
  p.nonlinear.tolerance = 1e-12;
  NavierStokes ns(mesh, p, direct());
  std::vector<int> all;
  for (const auto& [name, tag] : mesh.names.facet_groups) all.push_back(tag);
  ns.add_velocity_condition({all, [c](const std::array<double, 3>&, double) { return c; }});
  ns.pin_pressure({0, 0, 0}, 0.0);
  ns.solution().putScalar(0.0);
  {
    auto u = ns.solution().getDataNonConst(0);
    for (int n = 0; n < ns.space().num_owned_nodes(); ++n) u[n * 3] = c[0], u[n * 3 + 1] = c[1];
  }
  LinearSmoother smoother = waving_top(mesh, 0.15);
  const double k = 0.05;
  double max_speed = 0.0;
  for (int n = 1; n <= 10; ++n) {
    smoother.move_to(n * k, k, ns.mesh_velocity());
    for (double m : ns.mesh_velocity()) max_speed = std::max(max_speed, std::abs(m));
    ns.step(n * k, k);
  }
  EXPECT_GT(max_speed, 0.5);  // the motion is not trivial: |M| comparable to |U|
  double error = 0.0;
  auto u = ns.solution().getData(0);
  for (int n = 0; n < ns.space().num_owned_nodes(); ++n)
    for (int a = 0; a < 3; ++a) error = std::max(error, std::abs(u[n * 3 + a] - (a < 2 ? c[a] : 0.0)));
  double global = 0.0;
  MPI_Allreduce(&error, &global, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
  EXPECT_LT(global, 1e-12);
}

TEST(FluidAle, MeshVelocityIntegratesToTheDisplacement) {
  Mesh mesh = square(0.1);
  const std::vector<double> X = mesh.x;
  LinearSmoother smoother = waving_top(mesh, 0.2);
  std::vector<double> M, travelled(X.size(), 0.0);
  const double k = 0.03;
  for (int n = 1; n <= 7; ++n) {
    smoother.move_to(n * k, k, M);
    for (std::size_t i = 0; i < M.size(); ++i) travelled[i] += k * M[i];
  }
  double error = 0.0, moved = 0.0;
  for (std::size_t i = 0; i < X.size(); ++i) {
    error = std::max(error, std::abs(X[i] + travelled[i] - mesh.x[i]));
    moved = std::max(moved, std::abs(mesh.x[i] - X[i]));
  }
  EXPECT_GT(moved, 0.1);
  EXPECT_LT(error, 1e-13);
}

TEST(FluidAle, SmootherKeepsTheMeshValidAndInversionIsReported) {
  Mesh mesh = square(0.1);
  const MeshQuality before = mesh_quality(mesh);
  std::vector<double> M;
  LinearSmoother smoother = waving_top(mesh, 0.3);
  smoother.move_to(0.25, 0.25, M);  // the bump at its full 0.3: a third of the height
  const MeshQuality after = mesh_quality(mesh);
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  if (rank == 0)
    std::printf("  quality min %.3f mean %.3f before, min %.3f mean %.3f after\n", before.min_quality,
                before.mean_quality, after.min_quality, after.mean_quality);
  EXPECT_GT(after.min_volume, 0.0);
  EXPECT_GT(after.min_quality, 0.3);
  EXPECT_NO_THROW(check_not_inverted(after, 0.25));

  LinearSmoother crushing = waving_top(mesh, -1.5);  // pushes the top wall through the bottom
  crushing.move_to(0.25, 0.25, M);
  const MeshQuality crushed = mesh_quality(mesh);
  EXPECT_LE(crushed.min_volume, 0.0);
  try {
    check_not_inverted(crushed, 0.25);
    ADD_FAILURE() << "an inverted mesh passed the check";
  } catch (const Diverged& e) {
    EXPECT_NE(std::string(e.what()).find("inverted at t = 0.25"), std::string::npos) << e.what();
  }
}
