#include "fluid/backflow_stabilization.hpp"

#include "fluid/facet_integrals.hpp"

#include <algorithm>

namespace fsilab::fluid {

BackflowStabilization::BackflowStabilization(const Mesh& mesh, const std::vector<int>& markers, double beta_rho)
    : beta_rho_(beta_rho) {
  if (beta_rho <= 0.0) return;
  for (int f = 0; f < mesh.num_facets(); ++f)
    if (std::find(markers.begin(), markers.end(), mesh.facet_marker[f]) != markers.end())
      facets_of_cell_[mesh.facet_cell[f]].push_back(f);
}

bool BackflowStabilization::coefficients(const Mesh& mesh, int c, const int* dofs, const double* w,
                                         std::array<double, 4>& cj) const {
  const auto found = facets_of_cell_.find(c);
  if (found == facets_of_cell_.end()) return false;
  const int d = mesh.dim;
  bool any = false;
  cj.fill(0.0);
  for (int f : found->second) {
    const double un_area = facet_flow_rate(mesh, f, dofs, w);  // the facet's mean u.n times its measure
    if (un_area >= 0.0) continue;
    any = true;
    // int (u.n)_- phi_j ds, lumped: the facet's share |F| / d per vertex.
    for (int j = 0; j <= d; ++j)
      if (j != mesh.facet_local_index[f]) cj[j] += beta_rho_ * -un_area / d;
  }
  return any;
}

}  // namespace fsilab::fluid
