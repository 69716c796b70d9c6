#include "fluid/facet_integrals.hpp"

#include "core/facet_normal.hpp"

#include <algorithm>

namespace fsilab::fluid {

namespace {

bool marked(const std::vector<int>& markers, int tag) {
  return std::find(markers.begin(), markers.end(), tag) != markers.end();
}

}  // namespace

void add_pressure_traction(const Mesh& mesh, const Assembler& assembler, const std::vector<int>& markers, double p,
                           double* b) {
  const int d = mesh.dim, nc = d + 1;
  for (int f = 0; f < mesh.num_facets(); ++f) {
    if (!marked(markers, mesh.facet_marker[f])) continue;
    const std::array<double, 3> a = outward_area_normal(mesh, f);
    const int* dofs = assembler.cell_dofs(mesh.facet_cell[f]);
    // A P1 test function integrates to |facet| / d over the facet.
    for (int j = 0; j <= d; ++j)
      if (j != mesh.facet_local_index[f])
        for (int e = 0; e < d; ++e) b[dofs[j * nc + e]] -= p * a[e] / d;
  }
}

double facet_flow_rate(const Mesh& mesh, int f, const int* dofs, const double* u) {
  const int d = mesh.dim, nc = d + 1;
  const std::array<double, 3> a = outward_area_normal(mesh, f);
  double q = 0.0;
  // U is linear on the flat facet: its mean is the mean of the facet's vertex values.
  for (int j = 0; j <= d; ++j)
    if (j != mesh.facet_local_index[f])
      for (int e = 0; e < d; ++e) q += u[dofs[j * nc + e]] * a[e] / d;
  return q;
}

double local_flow_rate(const Mesh& mesh, const Assembler& assembler, const double* u, const std::vector<int>& markers) {
  double q = 0.0;
  for (int f = 0; f < mesh.num_facets(); ++f)
    if (marked(markers, mesh.facet_marker[f])) q += facet_flow_rate(mesh, f, assembler.cell_dofs(mesh.facet_cell[f]), u);
  return q;
}

}  // namespace fsilab::fluid
