#include "core/cells_under_surface.hpp"

#include <mpi.h>

#include <algorithm>

namespace fsilab {

std::set<GlobalIndex> union_over_ranks(const Mesh& mesh, const std::vector<GlobalIndex>& mine) {
  int n = static_cast<int>(mine.size()), size = mesh.size();
  std::vector<int> counts(static_cast<std::size_t>(size)), offsets(static_cast<std::size_t>(size), 0);
  MPI_Allgather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, mesh.comm);
  for (int r = 1; r < size; ++r) offsets[r] = offsets[r - 1] + counts[r - 1];
  std::vector<GlobalIndex> all(static_cast<std::size_t>(offsets.back() + counts.back()));
  MPI_Allgatherv(mine.data(), n, MPI_LONG_LONG, all.data(), counts.data(), offsets.data(), MPI_LONG_LONG, mesh.comm);
  return {all.begin(), all.end()};
}

std::set<GlobalIndex> facet_group_vertices(const Mesh& mesh, const std::vector<int>& markers) {
  std::vector<GlobalIndex> mine;
  for (int f = 0; f < mesh.num_facets(); ++f)
    if (std::find(markers.begin(), markers.end(), mesh.facet_marker[f]) != markers.end())
      for (int i = 0; i < mesh.dim; ++i)
        mine.push_back(mesh.vertex_gid[mesh.facets[static_cast<std::size_t>(f) * mesh.dim + i]]);
  return union_over_ranks(mesh, mine);
}

std::vector<int> cells_under_surface(const Mesh& mesh, const std::vector<int>& markers,
                                     const std::array<double, 3>& under, const std::vector<char>& skip) {
  const std::set<GlobalIndex> on_surface = facet_group_vertices(mesh, markers);
  const int d = mesh.dim, nv = d + 1;
  std::vector<int> cells;
  for (int c = 0; c < mesh.num_cells(); ++c) {
    if (!skip.empty() && skip[static_cast<std::size_t>(c)]) continue;
    const int* v = mesh.cell_vertices(c);
    int touching = -1;
    for (int i = 0; i < nv && touching < 0; ++i)
      if (on_surface.count(mesh.vertex_gid[v[i]])) touching = v[i];
    if (touching < 0) continue;
    double side = 0.0;  // (centroid - the touching vertex) . under
    const std::array<double, 3> centroid = mesh.cell_centroid(c);
    for (int a = 0; a < d; ++a) side += (centroid[a] - mesh.vertex(touching)[a]) * under[a];
    if (side > 0.0) cells.push_back(c);
  }
  return cells;
}

}  // namespace fsilab
