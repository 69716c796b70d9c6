// The unified continuum's mesh motion (unified/continuum_mesh_motion.hpp), on 1 and 2 ranks:
// the linear map applied from an intermediate configuration that the map itself produced
// gives the mesh of the map applied from the reference (the incremental form the quality
// smoother needs is the total form where nothing else moved the mesh), and a correction of
// the fluid vertices made between two moves stays, where the total form would undo it. An
// iterative solve starts from the last move and reaches the cold start's mesh to its tolerance.
#include "unified/continuum_mesh_motion.hpp"

#include "support/distributed_square.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace fsilab;

namespace {

// The solid strip x < 0.35 is displaced by a shear of size s (what a flag root does).
void displace_solid(Mesh& mesh, const std::vector<double>& reference, const std::vector<char>& solid, double s) {
  for (int v = 0; v < mesh.num_vertices(); ++v)
    if (solid[v]) {
      const double X = reference[2 * v], Y = reference[2 * v + 1];
      mesh.x[2 * v] = X + s * Y * X;
      mesh.x[2 * v + 1] = Y + 0.5 * s * X * X;
    }
}

double max_difference(const std::vector<double>& a, const std::vector<double>& b, MPI_Comm comm) {
  double local = 0.0, global = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) local = std::max(local, std::abs(a[i] - b[i]));
  MPI_Allreduce(&local, &global, 1, MPI_DOUBLE, MPI_MAX, comm);
  return global;
}

}  // namespace

TEST(UnifiedMeshMotion, FromAnIntermediateMeshItIsTheTotalMapAndKeepsCorrections) {
  Mesh mesh = test::distributed_square(0.1);
  const std::vector<double> reference = mesh.x;
  std::vector<char> solid(mesh.num_vertices(), 0);
  for (int v = 0; v < mesh.num_vertices(); ++v) solid[v] = reference[2 * v] < 0.35;
  unified::ContinuumMeshMotion motion(mesh, solid, {mesh.names.facet_tag("right")}, test::direct_solver());

  displace_solid(mesh, reference, solid, 0.1);
  motion.smooth();
  const std::vector<double> intermediate = mesh.x;

  displace_solid(mesh, reference, solid, 0.25);
  motion.smooth();
  const std::vector<double> total = mesh.x;
  ASSERT_GT(max_difference(total, reference, mesh.comm), 0.02);  // the fluid vertices did move

  mesh.x = intermediate;
  displace_solid(mesh, reference, solid, 0.25);
  motion.smooth_from(intermediate);
  EXPECT_LT(max_difference(mesh.x, total, mesh.comm), 1e-13);

  // A correction of fluid vertices between the moves (as the quality smoother makes) stays.
  std::vector<double> corrected = intermediate;
  for (int v = 0; v < mesh.num_vertices(); ++v)
    if (!solid[v] && std::abs(reference[2 * v] - 0.7) < 0.15 && std::abs(reference[2 * v + 1] - 0.5) < 0.15)
      corrected[2 * v + 1] += 0.01;
  ASSERT_GT(max_difference(corrected, intermediate, mesh.comm), 0.009);
  mesh.x = corrected;
  displace_solid(mesh, reference, solid, 0.25);
  motion.smooth_from(corrected);
  std::vector<double> expected = total;
  for (std::size_t i = 0; i < expected.size(); ++i) expected[i] += corrected[i] - intermediate[i];
  EXPECT_LT(max_difference(mesh.x, expected, mesh.comm), 1e-13);
  mesh.x = corrected;
  displace_solid(mesh, reference, solid, 0.25);
  motion.smooth();  // the total form: the correction is gone
  EXPECT_LT(max_difference(mesh.x, total, mesh.comm), 1e-13);
}

TEST(UnifiedMeshMotion, AKrylovMoveStartsFromTheLastAndReachesTheColdStartsMesh) {
  Mesh mesh = test::distributed_square(0.05);
  const std::vector<double> reference = mesh.x;
  std::vector<char> solid(mesh.num_vertices(), 0);
  for (int v = 0; v < mesh.num_vertices(); ++v) solid[v] = reference[2 * v] < 0.35;
  Teuchos::ParameterList krylov;
  krylov.set("type", "krylov");
  krylov.set("method", "CG");
  krylov.set("preconditioner", "ILU");
  krylov.set("tolerance", 1e-10);
  const std::vector<int> fixed{mesh.names.facet_tag("right")};

  unified::ContinuumMeshMotion warm(mesh, solid, fixed, krylov);
  displace_solid(mesh, reference, solid, 0.2);
  warm.smooth();
  const int cold_iterations = warm.last_iterations();
  ASSERT_GT(cold_iterations, 5);
  displace_solid(mesh, reference, solid, 0.21);
  warm.smooth();  // from the 0.2 move's displacement
  const int warm_iterations = warm.last_iterations();
  const std::vector<double> warm_mesh = mesh.x;

  mesh.x = reference;
  unified::ContinuumMeshMotion cold(mesh, solid, fixed, krylov);
  displace_solid(mesh, reference, solid, 0.21);
  cold.smooth();
  EXPECT_LT(warm_iterations, cold.last_iterations());
  EXPECT_LT(max_difference(warm_mesh, mesh.x, mesh.comm), 1e-8);
  EXPECT_GT(max_difference(warm_mesh, reference, mesh.comm), 0.02);
}
