#include "fluid/quality_smoother.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <limits>

namespace fsilab::fluid {

namespace {

/// F = X C^T for the vertex coordinates X (columns): C's columns are the gradients of the
/// barycentric coordinates on the unit equilateral simplex, so column v of dQ/dF C is dQ/dx_v.
template <int D>
const Eigen::Matrix<double, D, D + 1>& equilateral_gradients() {
  static const Eigen::Matrix<double, D, D + 1> C = [] {
    Eigen::Matrix<double, D, D> W;  // edge vectors from vertex 0, as in mesh_quality.cpp
    if constexpr (D == 2) W << 1, 0.5, 0, std::sqrt(3.0) / 2;
    else W << 1, 0.5, 0.5, 0, std::sqrt(3.0) / 2, std::sqrt(3.0) / 6, 0, 0, std::sqrt(2.0 / 3.0);
    Eigen::Matrix<double, D, D + 1> B;  // reference barycentric gradients, unit right simplex
    B.col(0).setConstant(-1.0);
    B.template rightCols<D>().setIdentity();
    return Eigen::Matrix<double, D, D + 1>(W.inverse().transpose() * B);
  }();
  return C;
}

template <int D>
Eigen::Matrix<double, D, D> deformation(const Mesh& mesh, int c) {
  const int* v = mesh.cell_vertices(c);
  Eigen::Matrix<double, D, D + 1> X;
  for (int i = 0; i <= D; ++i)
    for (int a = 0; a < D; ++a) X(a, i) = mesh.vertex(v[i])[a];
  return X * equilateral_gradients<D>().transpose();
}

template <int D>
double cell_energy(const Mesh& mesh, int c, double p) {
  const Eigen::Matrix<double, D, D> F = deformation<D>(mesh, c);
  const double det = F.determinant();
  if (!(det > 0.0)) return std::numeric_limits<double>::infinity();
  return std::pow(F.squaredNorm() / std::pow(det, 2.0 / D) / D, p);
}

template <int D>
double total_energy(const Mesh& mesh, double p) {
  double local = 0.0, global = 0.0;
  for (int c = 0; c < mesh.num_cells(); ++c) local += cell_energy<D>(mesh, c, p);
  MPI_Allreduce(&local, &global, 1, MPI_DOUBLE, MPI_SUM, mesh.comm);
  return global;
}

template <int D>
void add_cell_derivatives(const Mesh& mesh, const FunctionSpace& space, double p, double* grad, double* hessian) {
  const auto& C = equilateral_gradients<D>();
  for (int c = 0; c < mesh.num_cells(); ++c) {
    const Eigen::Matrix<double, D, D> F = deformation<D>(mesh, c);
    const double det = F.determinant();  // > 0: smooth() only starts from a valid mesh
    const double s = std::pow(det, -2.0 / D), Q = F.squaredNorm() * s;
    const Eigen::Matrix<double, D, D> F_inv_T = F.inverse().transpose();
    const Eigen::Matrix<double, D, D> dQ_dF = 2.0 * s * F - (2.0 / D) * Q * F_inv_T;
    const Eigen::Matrix<double, D, D + 1> dQ = dQ_dF * C;  // column i: dQ/dx_i
    const Eigen::Matrix<double, D, D + 1> FC = F * C;
    const Eigen::Matrix<double, D, D + 1> grad_K = F_inv_T * C;  // barycentric gradients on K
    // E_K = phi(Q), phi(Q) = (Q/d)^p.
    const double dphi = p / D * std::pow(Q / D, p - 1.0);
    const double d2phi = p * (p - 1.0) / (D * D) * std::pow(Q / D, p - 2.0);
    const int* v = mesh.cell_vertices(c);
    for (int i = 0; i <= D; ++i) {
      // Moving vertex i alone by t u changes F by t u c_i^T, so ||F||^2 is quadratic and det F
      // linear in t; differentiating twice gives this block of the Hessian of Q. It is
      // positive semi-definite: Q is convex in one vertex (a sum of squares of affine
      // functions over a positive affine function to the power 2/d <= 1).
      const Eigen::Matrix<double, D, 1> a = FC.col(i), b = grad_K.col(i), g = dQ.col(i);
      const Eigen::Matrix<double, D, D> d2Q =
          2.0 * s * C.col(i).squaredNorm() * Eigen::Matrix<double, D, D>::Identity() -
          (4.0 / D) * s * (a * b.transpose() + b * a.transpose()) + (2.0 / D) * (2.0 / D + 1.0) * Q * b * b.transpose();
      const Eigen::Matrix<double, D, D> H = dphi * d2Q + d2phi * g * g.transpose();
      const int n = space.vertex_node(v[i]);
      for (int k = 0; k < D; ++k) {
        grad[n * D + k] += dphi * g[k];
        for (int l = 0; l < D; ++l) hessian[(n * D + k) * D + l] += H(k, l);
      }
    }
  }
}

/// The step -H^-1 g of one vertex (Newton's for that vertex alone); returns g . step.
template <int D>
double newton_step(const double* g_data, const double* H_data, double* step_data) {
  const Eigen::Map<const Eigen::Matrix<double, D, 1>> g(g_data);
  const Eigen::Map<const Eigen::Matrix<double, D, D>> H(H_data);
  Eigen::Map<Eigen::Matrix<double, D, 1>> step(step_data);
  const Eigen::LLT<Eigen::Matrix<double, D, D>> llt(H);
  // H is positive definite in exact arithmetic; should round-off say otherwise, a gradient
  // step of the same scale still descends.
  if (llt.info() == Eigen::Success) step = -llt.solve(g);
  else step = -g * (D / H.trace());
  return g.dot(step);
}

constexpr double armijo = 1e-4;  // fraction of the predicted decrease a step must achieve
constexpr int max_halvings = 40;

}  // namespace

QualitySmoother::QualitySmoother(Mesh& mesh, const std::vector<int>& fixed_markers,
                                 const std::vector<int>& fixed_vertices, double exponent)
    : mesh_(&mesh),
      exponent_(exponent),
      space_(mesh, 1, mesh.dim),
      block_space_(mesh, 1, mesh.dim * mesh.dim),
      to_owner_(Teuchos::rcp(new la::Export(space_.overlap_map(), space_.owned_map()))),
      block_to_owner_(Teuchos::rcp(new la::Export(block_space_.overlap_map(), block_space_.owned_map()))) {
  const int d = mesh.dim;
  // A vertex is fixed if any rank says so: mark on the overlap map, sum into the owners.
  la::Vector shared(space_.overlap_map()), owned(space_.owned_map());
  {
    auto mark = shared.getDataNonConst(0);
    auto fix = [&](int v) { mark[space_.vertex_node(v) * d] = 1.0; };
    for (int f = 0; f < mesh.num_facets(); ++f)
      if (std::find(fixed_markers.begin(), fixed_markers.end(), mesh.facet_marker[f]) != fixed_markers.end())
        for (int i = 0; i < d; ++i) fix(mesh.facets[static_cast<std::size_t>(f) * d + i]);
    for (int v : fixed_vertices) fix(v);
  }
  owned.putScalar(0.0);
  owned.doExport(shared, *to_owner_, Tpetra::ADD);
  auto mark = owned.getData(0);
  fixed_.resize(space_.num_owned_nodes());
  for (int n = 0; n < space_.num_owned_nodes(); ++n) fixed_[n] = mark[n * d] > 0.0;
}

double QualitySmoother::objective() const {
  return mesh_->dim == 2 ? total_energy<2>(*mesh_, exponent_) : total_energy<3>(*mesh_, exponent_);
}

void QualitySmoother::assemble(la::Vector& grad, la::Vector& hessian) const {
  la::Vector grad_shared(space_.overlap_map()), hessian_shared(block_space_.overlap_map());
  {
    auto g = grad_shared.getDataNonConst(0);
    auto h = hessian_shared.getDataNonConst(0);
    if (mesh_->dim == 2) add_cell_derivatives<2>(*mesh_, space_, exponent_, g.get(), h.get());
    else add_cell_derivatives<3>(*mesh_, space_, exponent_, g.get(), h.get());
  }
  grad.putScalar(0.0), hessian.putScalar(0.0);
  grad.doExport(grad_shared, *to_owner_, Tpetra::ADD);
  hessian.doExport(hessian_shared, *block_to_owner_, Tpetra::ADD);
}

la::Vector QualitySmoother::gradient() const {
  la::Vector grad(space_.owned_map()), hessian(block_space_.owned_map());
  assemble(grad, hessian);
  return grad;
}

QualitySmoothingReport QualitySmoother::smooth(int max_steps) {
  QualitySmoothingReport report;
  report.before = mesh_quality(*mesh_);
  double E = objective();
  report.objective_before = E;
  const int d = mesh_->dim, nv = mesh_->num_vertices();

  la::Vector grad(space_.owned_map()), hessian(block_space_.owned_map()), step(space_.owned_map());
  la::Vector step_ghosted(space_.overlap_map());
  while (std::isfinite(E) && report.steps < max_steps) {
    assemble(grad, hessian);
    double slope = 0.0;  // grad E . step at alpha = 1 (< 0: a descent direction)
    {
      auto g = grad.getData(0);
      auto h = hessian.getData(0);
      auto s = step.getDataNonConst(0);
      for (int n = 0; n < space_.num_owned_nodes(); ++n)
        if (!fixed_[n])
          slope += d == 2 ? newton_step<2>(&g[n * 2], &h[n * 4], &s[n * 2])
                          : newton_step<3>(&g[n * 3], &h[n * 9], &s[n * 3]);
        else
          for (int k = 0; k < d; ++k) s[n * d + k] = 0.0;
    }
    MPI_Allreduce(MPI_IN_PLACE, &slope, 1, MPI_DOUBLE, MPI_SUM, mesh_->comm);
    if (!(slope < 0.0)) break;  // stationary, or nothing is free
    space_.to_ghosted(step, step_ghosted);

    // Owner and ghost copies of a vertex get the same update from the same numbers, so they
    // stay bitwise equal without a further exchange.
    const std::vector<double> x0 = mesh_->x;
    auto s = step_ghosted.getData(0);
    bool accepted = false;
    double alpha = 1.0;
    for (int halving = 0; halving <= max_halvings && !accepted; ++halving, alpha *= 0.5) {
      for (int v = 0; v < nv; ++v)
        for (int a = 0; a < d; ++a) {
          const std::size_t i = static_cast<std::size_t>(v) * d + a;
          mesh_->x[i] = x0[i] + alpha * s[space_.vertex_node(v) * d + a];
        }
      const double E_new = objective();
      if (E_new <= E + armijo * alpha * slope) E = E_new, accepted = true;
    }
    if (!accepted) {
      mesh_->x = x0;
      report.stalled = true;
      break;
    }
    ++report.steps;
  }
  report.objective_after = E;
  report.after = mesh_quality(*mesh_);
  return report;
}

}  // namespace fsilab::fluid
