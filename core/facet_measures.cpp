#include "core/facet_measures.hpp"

#include <mpi.h>

#include <algorithm>
#include <stdexcept>

namespace fsilab {

namespace {

bool marked(const std::vector<int>& markers, int m) {
  return std::find(markers.begin(), markers.end(), m) != markers.end();
}

}  // namespace

double facet_group_measure(const Mesh& mesh, const std::vector<int>& markers) {
  double local = 0.0, global = 0.0;
  for (int f = 0; f < mesh.num_facets(); ++f)
    if (marked(markers, mesh.facet_marker[f])) local += mesh.facet_measure(f);
  MPI_Allreduce(&local, &global, 1, MPI_DOUBLE, MPI_SUM, mesh.comm);
  return global;
}

double facet_mean(const FunctionSpace& space, const la::Vector& w, const std::vector<int>& markers, int component) {
  if (space.degree() != 1) throw std::invalid_argument("facet_mean: a P1 space only");
  const Mesh& mesh = space.mesh();
  const int d = mesh.dim, c = space.components();
  auto values = w.getData(0);
  double local[2] = {0.0, 0.0}, global[2] = {0.0, 0.0};  // integral, measure
  for (int f = 0; f < mesh.num_facets(); ++f) {
    if (!marked(markers, mesh.facet_marker[f])) continue;
    double mean = 0.0;
    for (int i = 0; i < d; ++i) {
      const int node = space.vertex_node(mesh.facets[static_cast<std::size_t>(f) * d + i]);
      mean += values[static_cast<std::size_t>(node) * c + component] / d;
    }
    const double measure = mesh.facet_measure(f);
    local[0] += mean * measure;
    local[1] += measure;
  }
  MPI_Allreduce(local, global, 2, MPI_DOUBLE, MPI_SUM, mesh.comm);
  return global[1] > 0.0 ? global[0] / global[1] : 0.0;
}

}  // namespace fsilab
