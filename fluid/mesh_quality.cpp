#include "fluid/mesh_quality.hpp"

#include "core/lagrange.hpp"
#include "core/run_record.hpp"

#include <fmt/format.h>

#include <cmath>

namespace fsilab::fluid {

namespace {

template <int D>
double quality(const Mesh& mesh, int c) {
  const int* v = mesh.cell_vertices(c);
  const AffineMap<D> map([&](int i) { return mesh.vertex(v[i]); });
  Eigen::Matrix<double, D, D> W;  // the unit equilateral simplex's edge vectors from vertex 0
  if constexpr (D == 2) W << 1, 0.5, 0, std::sqrt(3.0) / 2;
  else W << 1, 0.5, 0.5, 0, std::sqrt(3.0) / 2, std::sqrt(3.0) / 6, 0, 0, std::sqrt(2.0 / 3.0);
  const Eigen::Matrix<double, D, D> F = map.J * W.inverse();
  const double det = F.determinant();
  if (det <= 0) return 0.0;
  return D / (F.squaredNorm() / std::pow(det, 2.0 / D));
}

}  // namespace

double cell_quality(const Mesh& mesh, int c) { return mesh.dim == 2 ? quality<2>(mesh, c) : quality<3>(mesh, c); }

MeshQuality mesh_quality(const Mesh& mesh) {
  struct {
    double q;
    int rank;
  } local{1.0, mesh.rank()}, global{};
  double sums[2] = {0, 0}, global_sums[2];
  double min_volume = INFINITY;
  long long worst = -1;
  for (int c = 0; c < mesh.num_cells(); ++c) {
    const double q = cell_quality(mesh, c);
    sums[0] += q;
    if (q < local.q || worst < 0) local.q = q, worst = mesh.cell_original_id[c];
    min_volume = std::min(min_volume, mesh.cell_volume(c));
  }
  sums[1] = mesh.num_cells();
  MPI_Allreduce(sums, global_sums, 2, MPI_DOUBLE, MPI_SUM, mesh.comm);
  MPI_Allreduce(&local, &global, 1, MPI_DOUBLE_INT, MPI_MINLOC, mesh.comm);
  MeshQuality r;
  MPI_Allreduce(&min_volume, &r.min_volume, 1, MPI_DOUBLE, MPI_MIN, mesh.comm);
  MPI_Bcast(&worst, 1, MPI_LONG_LONG, global.rank, mesh.comm);
  r.min_quality = global.q;
  r.mean_quality = global_sums[0] / std::max(global_sums[1], 1.0);
  r.worst_cell = worst;
  return r;
}

void check_not_inverted(const MeshQuality& quality, double t) {
  if (quality.min_volume <= 0.0)
    throw Diverged(
        fmt::format("mesh motion: cell {} is inverted at t = {} (smallest cell volume {:.3e}); "
                    "the displacement is too large for the linear smoother",
                    quality.worst_cell, t, quality.min_volume));
}

}  // namespace fsilab::fluid
