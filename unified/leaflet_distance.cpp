#include "unified/leaflet_distance.hpp"

#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace fsilab::unified {

namespace {

/// Every rank's vertices of the facets of `markers`, current coordinates.
std::vector<double> gathered_facet_vertices(const Mesh& mesh, const std::vector<int>& markers) {
  std::vector<double> mine;
  for (int f = 0; f < mesh.num_facets(); ++f)
    if (std::find(markers.begin(), markers.end(), mesh.facet_marker[f]) != markers.end())
      for (int i = 0; i < mesh.dim; ++i) {
        const double* x = mesh.vertex(mesh.facets[static_cast<std::size_t>(f) * mesh.dim + i]);
        mine.insert(mine.end(), x, x + mesh.dim);
      }
  int n = static_cast<int>(mine.size()), size = mesh.size();
  std::vector<int> counts(size), offsets(size, 0);
  MPI_Allgather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, mesh.comm);
  for (int r = 1; r < size; ++r) offsets[r] = offsets[r - 1] + counts[r - 1];
  std::vector<double> all(offsets[size - 1] + counts[size - 1]);
  MPI_Allgatherv(mine.data(), n, MPI_DOUBLE, all.data(), counts.data(), offsets.data(), MPI_DOUBLE, mesh.comm);
  return all;
}

}  // namespace

double leaflets_minimal_distance(const Mesh& mesh, const std::vector<std::vector<int>>& leaflets) {
  const int d = mesh.dim;
  std::vector<std::vector<double>> points;
  for (const auto& markers : leaflets) points.push_back(gathered_facet_vertices(mesh, markers));
  double d_min = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < points.size(); ++i)
    for (std::size_t j = i + 1; j < points.size(); ++j)
      for (std::size_t a = 0; a < points[i].size(); a += d)
        for (std::size_t b = 0; b < points[j].size(); b += d) {
          double s = 0.0;
          for (int k = 0; k < d; ++k)
            s += (points[i][a + k] - points[j][b + k]) * (points[i][a + k] - points[j][b + k]);
          d_min = std::min(d_min, s);
        }
  return std::sqrt(d_min);
}

}  // namespace fsilab::unified
