#pragma once
/// Smooth manufactured solutions with exact derivatives, for convergence studies.
///
/// Each component is a product of shifted sines plus a linear part,
///   u_k(x) = prod_j sin(pi x_j + phase_kj) + sum_j slope_kj x_j,
/// so that boundary values are non-zero (the Dirichlet lifting is exercised) and all
/// derivatives are available in closed form. Source terms follow from the PDE:
///   Poisson:            f = -Laplace u
///   linear elasticity:  f = -div sigma(u) = -(mu Laplace u + (mu + lambda) grad div u).

#include <Eigen/Dense>

#include <array>
#include <vector>

namespace fsilab::verification {

class TrigProduct {
 public:
  /// `components` fields in `dim` dimensions; phases and slopes fixed, different per component.
  TrigProduct(int dim, int components);

  int dim() const { return dim_; }
  int components() const { return components_; }
  double value(int k, const double* x) const;
  void gradient(int k, const double* x, double* g) const;  ///< g[j] = d_j u_k
  void hessian(int k, const double* x, double* H) const;   ///< H[i*dim+j] = d_i d_j u_k

  /// -Laplace u_0 (scalar Poisson source).
  double poisson_source(const double* x) const;
  /// -div sigma(u) component i for Lame parameters mu, lambda.
  double elasticity_source(int i, const double* x, double mu, double lambda) const;

 private:
  int dim_, components_;
  std::vector<std::array<double, 3>> phase_, slope_;
};

}  // namespace fsilab::verification
