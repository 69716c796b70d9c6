#include "core/lagrange.hpp"

#include <stdexcept>

namespace fsilab {

void lagrange_basis(int dim, int degree, const std::array<double, 3>& xi, double* values, double* gradients) {
  if (dim != 2 && dim != 3) throw std::invalid_argument("lagrange_basis: dim must be 2 or 3");
  // Barycentric coordinates and their (constant) reference gradients.
  double lambda[4];
  double dlambda[4][3] = {};
  lambda[0] = 1.0;
  for (int k = 0; k < dim; ++k) {
    lambda[k + 1] = xi[k];
    lambda[0] -= xi[k];
    dlambda[0][k] = -1.0;
    dlambda[k + 1][k] = 1.0;
  }
  if (degree == 1) {
    for (int i = 0; i <= dim; ++i) {
      if (values) values[i] = lambda[i];
      if (gradients)
        for (int k = 0; k < dim; ++k) gradients[i * dim + k] = dlambda[i][k];
    }
    return;
  }
  if (degree != 2) throw std::invalid_argument("lagrange_basis: degree must be 1 or 2");
  for (int i = 0; i <= dim; ++i) {
    if (values) values[i] = lambda[i] * (2.0 * lambda[i] - 1.0);
    if (gradients)
      for (int k = 0; k < dim; ++k) gradients[i * dim + k] = (4.0 * lambda[i] - 1.0) * dlambda[i][k];
  }
  const int nedges = dim == 2 ? 3 : 6;
  const auto edges = reference_edges(dim);
  for (int e = 0; e < nedges; ++e) {
    const int a = edges[e][0], b = edges[e][1], n = dim + 1 + e;
    if (values) values[n] = 4.0 * lambda[a] * lambda[b];
    if (gradients)
      for (int k = 0; k < dim; ++k)
        gradients[n * dim + k] = 4.0 * (lambda[a] * dlambda[b][k] + lambda[b] * dlambda[a][k]);
  }
}

}  // namespace fsilab

namespace fsilab {

ReferenceTabulation::ReferenceTabulation(int dim_, int degree_, int quadrature_degree)
    : dim(dim_),
      degree(degree_),
      nodes(lagrange_nodes_per_cell(dim_, degree_)),
      rule(&simplex_quadrature(dim_, quadrature_degree)) {
  values.resize(static_cast<std::size_t>(rule->size()) * nodes);
  gradients.resize(values.size() * dim);
  for (int q = 0; q < rule->size(); ++q)
    lagrange_basis(dim, degree, rule->points[q], &values[static_cast<std::size_t>(q) * nodes],
                   &gradients[static_cast<std::size_t>(q) * nodes * dim]);
}

}  // namespace fsilab
