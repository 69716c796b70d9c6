// The nonlinear quality smoother (paper §3.5.2), on 1 and 2 ranks:
// * its gradient is the derivative of its objective (central differences);
// * on a swirled square and cube, and on a square with isolated pinched cells, eight
//   pseudo-steps keep every cell valid, raise the worst quality by a stated margin, lower the
//   objective, and leave the boundary vertices exactly in place;
// * the result does not depend on the rank count: every vertex is where a one-rank run puts
//   it, to round-off;
// * nearly flat cells (q ~ 1e-3) recover without any step inverting a cell or raising E;
// * listed vertices (a solid) stay; a mesh with an inverted cell is left alone (the caller's
//   check_not_inverted reports it).
#include "core/gmsh_io.hpp"
#include "core/partition.hpp"
#include "fluid/quality_smoother.hpp"
#include "support/world.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <map>

using namespace fsilab;
using test::world_rank;
using namespace fsilab::fluid;

namespace {

// Interior vertices within `radius` of the centre turn about the z axis through it by
// angle * (1 - r/radius)^2: smooth, exactly the identity near the boundary, and strongly
// sheared halfway out.
GlobalMesh swirled_box(int dim, double h, double angle, double radius = 0.45) {
  GlobalMesh g = unit_box_mesh(dim, h, 0);
  for (int v = 0; v < g.num_vertices(); ++v) {
    double* x = &g.x[static_cast<std::size_t>(v) * dim];
    double r2 = 0.0;
    for (int a = 0; a < dim; ++a) r2 += (x[a] - 0.5) * (x[a] - 0.5);
    const double r = std::sqrt(r2);
    if (r >= radius) continue;
    const double t = angle * (1 - r / radius) * (1 - r / radius);
    const double dx = x[0] - 0.5, dy = x[1] - 0.5;
    x[0] = 0.5 + std::cos(t) * dx - std::sin(t) * dy;
    x[1] = 0.5 + std::sin(t) * dx + std::cos(t) * dy;
  }
  return g;
}

// Every 9th interior vertex, if no neighbour has moved yet, slides `fraction` of the way along
// its shortest edge: isolated cells that are nearly flat, in an otherwise good mesh.
GlobalMesh pinched_square(double h, double fraction) {
  GlobalMesh g = unit_box_mesh(2, h, 0);
  const int nv = g.num_vertices();
  std::vector<std::vector<int>> neighbours(nv);
  for (int c = 0; c < g.num_cells(); ++c)
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        if (i != j) neighbours[g.cells[3 * c + i]].push_back(g.cells[3 * c + j]);
  std::vector<char> boundary(nv, 0), moved(nv, 0);
  for (int v : g.facets) boundary[v] = 1;
  for (int v = 0, interior = 0; v < nv; ++v) {
    if (boundary[v] || interior++ % 9 != 0) continue;
    bool near_moved = false;
    int nearest = -1;
    double shortest = INFINITY;
    for (int w : neighbours[v]) {
      near_moved = near_moved || moved[w];
      const double l = std::hypot(g.x[2 * w] - g.x[2 * v], g.x[2 * w + 1] - g.x[2 * v + 1]);
      if (l < shortest) shortest = l, nearest = w;
    }
    if (near_moved) continue;
    for (int a = 0; a < 2; ++a) g.x[2 * v + a] += fraction * (g.x[2 * nearest + a] - g.x[2 * v + a]);
    moved[v] = 1;
  }
  return g;
}

std::vector<int> all_markers(const Mesh& mesh) {
  std::vector<int> markers;
  for (const auto& [name, tag] : mesh.names.facet_groups) markers.push_back(tag);
  return markers;
}

// Largest coordinate change of the vertices on marked facets, over all ranks.
double boundary_motion(const Mesh& mesh, const std::vector<double>& x0) {
  double moved = 0.0;
  for (int v : mesh.facets)
    for (int a = 0; a < mesh.dim; ++a) {
      const std::size_t i = static_cast<std::size_t>(v) * mesh.dim + a;
      moved = std::max(moved, std::abs(mesh.x[i] - x0[i]));
    }
  MPI_Allreduce(MPI_IN_PLACE, &moved, 1, MPI_DOUBLE, MPI_MAX, mesh.comm);
  return moved;
}

// Owned vertex positions by original id, gathered on rank 0.
std::map<long long, std::vector<double>> gather_positions(const Mesh& mesh) {
  std::vector<double> mine;
  for (int v = 0; v < mesh.num_owned_vertices; ++v) {
    mine.push_back(static_cast<double>(mesh.vertex_original_id[v]));
    for (int a = 0; a < mesh.dim; ++a) mine.push_back(mesh.vertex(v)[a]);
  }
  int n = static_cast<int>(mine.size()), size = mesh.size();
  std::vector<int> counts(size), offsets(size + 1, 0);
  MPI_Gather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, mesh.comm);
  for (int r = 0; r < size; ++r) offsets[r + 1] = offsets[r] + counts[r];
  std::vector<double> all(offsets[size]);
  MPI_Gatherv(mine.data(), n, MPI_DOUBLE, all.data(), counts.data(), offsets.data(), MPI_DOUBLE, 0, mesh.comm);
  std::map<long long, std::vector<double>> positions;
  for (std::size_t i = 0; i < all.size(); i += mesh.dim + 1)
    positions[static_cast<long long>(all[i])] = std::vector<double>(&all[i + 1], &all[i + 1 + mesh.dim]);
  return positions;
}

// Smooths the mesh `make` builds on rank 0 by `steps` pseudo-steps, on all ranks and on one;
// asserts after.min_quality >= before.min_quality + min_quality_gain.
void check_smoothing(const std::function<GlobalMesh()>& make, int steps, double min_quality_gain) {
  GlobalMesh global;
  if (world_rank() == 0) global = make();
  Mesh mesh = distribute(global, MPI_COMM_WORLD);
  const int dim = mesh.dim;
  const std::vector<double> x0 = mesh.x;
  QualitySmoother smoother(mesh, all_markers(mesh));
  const QualitySmoothingReport r = smoother.smooth(steps);
  if (world_rank() == 0)
    std::printf("%dD: %lld cells, %d steps%s: min quality %.4f -> %.4f, mean %.4f -> %.4f, objective %.6g -> %.6g\n",
                dim, static_cast<long long>(mesh.num_global_cells), r.steps, r.stalled ? " (stalled)" : "",
                r.before.min_quality, r.after.min_quality, r.before.mean_quality, r.after.mean_quality,
                r.objective_before, r.objective_after);

  EXPECT_GT(r.before.min_volume, 0.0);   // the distortion itself is valid
  EXPECT_LT(r.before.min_quality, 0.3);  // ... and bad
  EXPECT_EQ(r.steps, steps);
  EXPECT_GT(r.after.min_volume, 0.0);
  EXPECT_GE(r.after.min_quality, r.before.min_quality + min_quality_gain);
  EXPECT_GT(r.after.mean_quality, r.before.mean_quality);
  EXPECT_LT(r.objective_after, r.objective_before);
  EXPECT_EQ(boundary_motion(mesh, x0), 0.0);

  // The same smoothing on one rank, on rank 0.
  const auto positions = gather_positions(mesh);
  double difference = 0.0, one_rank_min_quality = 0.0;
  if (world_rank() == 0) {
    Mesh serial = distribute(global, MPI_COMM_SELF);
    QualitySmoother serial_smoother(serial, all_markers(serial));
    const QualitySmoothingReport s = serial_smoother.smooth(steps);
    one_rank_min_quality = s.after.min_quality;
    EXPECT_EQ(s.steps, r.steps);
    for (int v = 0; v < serial.num_vertices(); ++v) {
      const auto& p = positions.at(serial.vertex_original_id[v]);
      for (int a = 0; a < dim; ++a) difference = std::max(difference, std::abs(p[a] - serial.vertex(v)[a]));
    }
    std::printf("%dD: %d ranks vs 1: max vertex difference %.3e, min quality %.15f vs %.15f\n", dim, mesh.size(),
                difference, r.after.min_quality, one_rank_min_quality);
  }
  MPI_Bcast(&difference, 1, MPI_DOUBLE, 0, MPI_COMM_WORLD);
  MPI_Bcast(&one_rank_min_quality, 1, MPI_DOUBLE, 0, MPI_COMM_WORLD);
  EXPECT_LT(difference, 1e-10);
  EXPECT_NEAR(r.after.min_quality, one_rank_min_quality, 1e-10);
}

}  // namespace

TEST(FluidQualitySmoother, GradientMatchesCentralDifferences) {
  if (world_rank() != 0) return;  // on a one-rank mesh, where moving a vertex moves all its copies
  for (int dim : {2, 3}) {
    Mesh mesh = distribute(swirled_box(dim, dim == 2 ? 0.2 : 0.35, 2.0), MPI_COMM_SELF);
    for (double exponent : {1.0, 5.0}) {
      QualitySmoother smoother(mesh, {}, {}, exponent);
      const la::Vector grad = smoother.gradient();
      auto g = grad.getData(0);
      const double eps = 1e-6;
      double worst = 0.0;
      for (int v = 0; v < mesh.num_owned_vertices; v += 7)
        for (int a = 0; a < dim; ++a) {
          double& x = mesh.x[static_cast<std::size_t>(v) * dim + a];
          const double x0 = x;
          x = x0 + eps;
          const double plus = smoother.objective();
          x = x0 - eps;
          const double minus = smoother.objective();
          x = x0;
          const double fd = (plus - minus) / (2 * eps);
          worst = std::max(worst, std::abs(fd - g[v * dim + a]) / (1.0 + std::abs(fd)));
        }
      EXPECT_LT(worst, 1e-5) << dim << "D, exponent " << exponent;
    }
  }
}

// Eight pseudo-steps, the most Unicorn takes per time step. The margins are below the
// measured gains (p = 3): 0.159 -> 0.337, 0.112 -> 0.888 and, in 3D, 0.125 -> 0.494.
TEST(FluidQualitySmoother, SwirledSquareImprovesTheSameOnAnyRankCount) {
  check_smoothing([] { return swirled_box(2, 0.05, 4.0); }, 8, 0.15);
}

TEST(FluidQualitySmoother, PinchedCellsRecoverInAFewSteps) {
  check_smoothing([] { return pinched_square(0.05, 0.9); }, 8, 0.7);
}

TEST(FluidQualitySmoother, SwirledCubeImprovesTheSameOnAnyRankCount) {
  check_smoothing([] { return swirled_box(3, 0.15, 2.5); }, 8, 0.3);
}

// Cells pinched to q ~ 1e-3 are the case where whole steps would invert cells, so the
// step is cut back (to 1/2 here; to 1/256 with p = 1). Step by step: no cell inverts and E
// never increases; after 30 steps the worst cell measured 0.0011 -> 0.911.
TEST(FluidQualitySmoother, NearlyFlatCellsRecoverWithoutInverting) {
  GlobalMesh global;
  if (world_rank() == 0) global = pinched_square(0.05, 0.999);
  Mesh mesh = distribute(global, MPI_COMM_WORLD);
  QualitySmoother smoother(mesh, all_markers(mesh));
  const double initial = mesh_quality(mesh).min_quality;
  EXPECT_LT(initial, 0.002);
  for (int step = 0; step < 30; ++step) {
    const QualitySmoothingReport r = smoother.smooth(1);
    ASSERT_EQ(r.steps, 1) << "step " << step;
    ASSERT_GT(r.after.min_volume, 0.0) << "step " << step;
    ASSERT_LE(r.objective_after, r.objective_before) << "step " << step;
  }
  EXPECT_GT(mesh_quality(mesh).min_quality, 0.8);
}

TEST(FluidQualitySmoother, ListedVerticesStay) {
  GlobalMesh global;
  if (world_rank() == 0) global = swirled_box(2, 0.05, 4.0);
  Mesh mesh = distribute(global, MPI_COMM_WORLD);
  // A disc around the centre stands for a solid: its vertices, ghosts included, stay.
  std::vector<int> solid;
  for (int v = 0; v < mesh.num_vertices(); ++v)
    if (std::hypot(mesh.vertex(v)[0] - 0.5, mesh.vertex(v)[1] - 0.5) < 0.15) solid.push_back(v);
  const std::vector<double> x0 = mesh.x;
  QualitySmoother smoother(mesh, all_markers(mesh), solid);
  const QualitySmoothingReport r = smoother.smooth(10);
  EXPECT_GT(r.steps, 0);
  EXPECT_GT(r.after.min_volume, 0.0);
  double moved = 0.0;
  for (int v : solid)
    for (int a = 0; a < 2; ++a) moved = std::max(moved, std::abs(mesh.x[v * 2 + a] - x0[v * 2 + a]));
  EXPECT_EQ(moved, 0.0);
  EXPECT_EQ(boundary_motion(mesh, x0), 0.0);
}

TEST(FluidQualitySmoother, InvertedMeshIsLeftAlone) {
  GlobalMesh global;
  if (world_rank() == 0) {
    global = unit_box_mesh(2, 0.2, 0);
    // Push one interior vertex far across its neighbours.
    for (int v = 0; v < global.num_vertices(); ++v) {
      double* x = &global.x[static_cast<std::size_t>(v) * 2];
      if (std::hypot(x[0] - 0.5, x[1] - 0.5) < 0.15) {
        x[0] += 0.5;
        break;
      }
    }
  }
  Mesh mesh = distribute(global, MPI_COMM_WORLD);
  const std::vector<double> x0 = mesh.x;
  QualitySmoother smoother(mesh, all_markers(mesh));
  const QualitySmoothingReport r = smoother.smooth(5);
  EXPECT_LE(r.before.min_volume, 0.0);
  EXPECT_EQ(r.steps, 0);
  EXPECT_FALSE(std::isfinite(r.objective_before));
  EXPECT_EQ(mesh.x, x0);
}
