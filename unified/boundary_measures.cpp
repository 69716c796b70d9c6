#include "unified/boundary_measures.hpp"

#include "fluid/facet_integrals.hpp"

#include <mpi.h>

#include <algorithm>

namespace fsilab::unified {

namespace {

bool marked(const std::vector<int>& markers, int m) {
  return std::find(markers.begin(), markers.end(), m) != markers.end();
}

/// Sums over the marked facets of this rank of g(facet, the cell's dofs, the facet's local index).
template <class G>
double sum_over_facets(const Assembler& assembler, const std::vector<int>& markers, G g) {
  const Mesh& mesh = assembler.space().mesh();
  double local = 0.0, global = 0.0;
  for (int f = 0; f < mesh.num_facets(); ++f)
    if (marked(markers, mesh.facet_marker[f])) local += g(f, assembler.cell_dofs(mesh.facet_cell[f]));
  MPI_Allreduce(&local, &global, 1, MPI_DOUBLE, MPI_SUM, mesh.comm);
  return global;
}

}  // namespace

double facet_flow_rate(const Assembler& assembler, const la::Vector& w_ghosted, const std::vector<int>& markers) {
  const Mesh& mesh = assembler.space().mesh();
  double local = fluid::local_flow_rate(mesh, assembler, w_ghosted.getData(0).getRawPtr(), markers), global = 0.0;
  MPI_Allreduce(&local, &global, 1, MPI_DOUBLE, MPI_SUM, mesh.comm);
  return global;
}

double facet_mean_pressure(const Assembler& assembler, const la::Vector& w_ghosted, const std::vector<int>& markers) {
  const Mesh& mesh = assembler.space().mesh();
  const int d = mesh.dim, nc = d + 1;
  auto w = w_ghosted.getData(0);
  const double area = sum_over_facets(assembler, markers, [&](int f, const int*) { return mesh.facet_measure(f); });
  const double integral = sum_over_facets(assembler, markers, [&](int f, const int* dofs) {
    double p = 0.0;
    for (int j = 0; j <= d; ++j)
      if (j != mesh.facet_local_index[f]) p += w[dofs[j * nc + d]] / d;
    return p * mesh.facet_measure(f);
  });
  return area > 0.0 ? integral / area : 0.0;
}

}  // namespace fsilab::unified
