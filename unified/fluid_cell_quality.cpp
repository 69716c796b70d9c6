#include "unified/fluid_cell_quality.hpp"

#include "fluid/mesh_quality.hpp"

#include <fmt/format.h>
#include <mpi.h>

#include <utility>

namespace fsilab::unified {

namespace {

/// The lowest quality among this rank's fluid cells and that cell (quality 1, cell -1: none).
std::pair<double, int> local_worst_fluid_cell(const Mesh& mesh, const std::vector<Phase>& phase) {
  std::pair<double, int> worst{1.0, -1};
  for (int c = 0; c < mesh.num_cells(); ++c)
    if (phase[c] == Phase::fluid) {
      const double q = fluid::cell_quality(mesh, c);
      if (worst.second < 0 || q < worst.first) worst = {q, c};
    }
  return worst;
}

}  // namespace

double fluid_min_quality(const Mesh& mesh, const std::vector<Phase>& phase) {
  double local = local_worst_fluid_cell(mesh, phase).first, global = 1.0;
  MPI_Allreduce(&local, &global, 1, MPI_DOUBLE, MPI_MIN, mesh.comm);
  return global;
}

std::string worst_fluid_cell(const Mesh& mesh, const std::vector<Phase>& phase, const std::vector<char>& solid_vertex) {
  const auto [quality, worst] = local_worst_fluid_cell(mesh, phase);
  struct {
    double q;
    int rank;
  } local{worst >= 0 ? quality : 2.0, mesh.rank()}, global{};
  MPI_Allreduce(&local, &global, 1, MPI_DOUBLE_INT, MPI_MINLOC, mesh.comm);
  if (global.q > 1.0) return "no fluid cells";
  const int d = mesh.dim;
  double info[4] = {0, 0, 0, 0};  // centroid, vertices moving with the solid
  if (global.rank == mesh.rank()) {
    const std::array<double, 3> centroid = mesh.cell_centroid(worst);
    for (int a = 0; a < d; ++a) info[a] = centroid[a];
    const int* v = mesh.cell_vertices(worst);
    for (int i = 0; i <= d; ++i) info[3] += solid_vertex[v[i]] ? 1 : 0;
  }
  MPI_Bcast(info, 4, MPI_DOUBLE, global.rank, mesh.comm);
  std::string at = fmt::format("({:.4g}", info[0]);
  for (int a = 1; a < d; ++a) at += fmt::format(", {:.4g}", info[a]);
  return fmt::format("worst fluid cell: quality {:.3g} at {}), {} of its {} vertices moving with the solid", global.q,
                     at, static_cast<int>(info[3]), d + 1);
}

}  // namespace fsilab::unified
