#include "core/probe.hpp"

#include "core/facet_normal.hpp"
#include "core/lagrange.hpp"

#include <algorithm>
#include <climits>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace fsilab {

namespace {

/// Barycentric coordinates of x in cell c (lambda[0..dim]).
void barycentric(const Mesh& mesh, int c, const double* x, double* lambda) {
  const int d = mesh.dim;
  const int* v = mesh.cell_vertices(c);
  Eigen::Matrix3d J = Eigen::Matrix3d::Identity();
  Eigen::Vector3d r = Eigen::Vector3d::Zero();
  for (int k = 0; k < d; ++k) {
    for (int j = 0; j < d; ++j) J(k, j) = mesh.vertex(v[j + 1])[k] - mesh.vertex(v[0])[k];
    r[k] = x[k] - mesh.vertex(v[0])[k];
  }
  const Eigen::Vector3d xi = J.partialPivLu().solve(r);
  lambda[0] = 1.0;
  for (int k = 0; k < d; ++k) {
    lambda[k + 1] = xi[k];
    lambda[0] -= xi[k];
  }
}

/// Field components at a point with barycentric coordinates lambda in cell c.
void evaluate_in_cell(const FunctionSpace& V, const double* values, int c, const double* lambda, double* out) {
  const int d = V.mesh().dim, ncomp = V.components();
  std::array<double, 3> xi = {lambda[1], lambda[2], d == 3 ? lambda[3] : 0.0};
  double phi[10];
  lagrange_basis(d, V.degree(), xi, phi, nullptr);
  const int* nodes = V.cell_nodes(c);
  for (int k = 0; k < ncomp; ++k) {
    out[k] = 0.0;
    for (int i = 0; i < V.nodes_per_cell(); ++i) out[k] += phi[i] * values[nodes[i] * ncomp + k];
  }
}

/// Gauss points on the reference facet (an interval or a triangle), as barycentric weights of
/// the facet's vertices, with weights summing to 1.
void facet_rule(int dim, int degree, std::vector<std::array<double, 3>>& points, std::vector<double>& weights) {
  points.clear();
  weights.clear();
  if (dim == 2) {
    std::vector<double> g, w;
    gauss_legendre_01(degree / 2 + 1, g, w);
    for (std::size_t i = 0; i < g.size(); ++i) {
      points.push_back({1.0 - g[i], g[i], 0.0});
      weights.push_back(w[i]);
    }
  } else {
    const auto& rule = simplex_quadrature(2, degree);
    for (int q = 0; q < rule.size(); ++q) {
      points.push_back({1.0 - rule.points[q][0] - rule.points[q][1], rule.points[q][0], rule.points[q][1]});
      weights.push_back(2.0 * rule.weights[q]);
    }
  }
}

bool has_marker(const std::vector<int>& markers, int m) {
  return std::find(markers.begin(), markers.end(), m) != markers.end();
}

/// Calls f(point x, weight w [already times the facet measure], facet f, cell) at every
/// facet quadrature point of the marked facets.
template <class F>
void for_each_facet_point(const FunctionSpace& V, const std::vector<int>& markers, F&& f) {
  const Mesh& mesh = V.mesh();
  const int d = mesh.dim;
  std::vector<std::array<double, 3>> points;
  std::vector<double> weights;
  facet_rule(d, 2 * V.degree(), points, weights);
  for (int facet = 0; facet < mesh.num_facets(); ++facet) {
    if (!has_marker(markers, mesh.facet_marker[facet])) continue;
    const int* fv = &mesh.facets[static_cast<std::size_t>(facet) * d];
    const double measure = mesh.facet_measure(facet);
    for (std::size_t q = 0; q < points.size(); ++q) {
      double x[3] = {0, 0, 0};
      for (int i = 0; i < d; ++i)
        for (int k = 0; k < d; ++k) x[k] += points[q][i] * mesh.vertex(fv[i])[k];
      f(x, weights[q] * measure, facet, mesh.facet_cell[facet]);
    }
  }
}

}  // namespace

PointProbe::PointProbe(const FunctionSpace& space, const std::array<double, 3>& point)
    : space_(&space), point_(point) {}

bool PointProbe::locate() const {
  const Mesh& mesh = space_->mesh();
  const double tol = 1e-10;
  double lambda[4];
  auto inside = [&](int c) {
    barycentric(mesh, c, point_.data(), lambda);
    for (int i = 0; i <= mesh.dim; ++i)
      if (lambda[i] < -tol) return false;
    return true;
  };
  if (cell_ >= 0 && cell_ < mesh.num_cells() && inside(cell_)) return true;
  for (int c = 0; c < mesh.num_cells(); ++c)
    if (inside(c)) {
      cell_ = c;
      return true;
    }
  cell_ = -1;
  return false;
}

std::vector<double> PointProbe::evaluate(const la::Vector& ghosted) const {
  const Mesh& mesh = space_->mesh();
  const int rank = mesh.rank();
  const int mine = locate() ? rank : INT_MAX;
  int evaluator = INT_MAX;
  MPI_Allreduce(&mine, &evaluator, 1, MPI_INT, MPI_MIN, mesh.comm);
  if (evaluator == INT_MAX) {
    std::ostringstream msg;
    msg << "probe point (" << point_[0] << ", " << point_[1];
    if (mesh.dim == 3) msg << ", " << point_[2];
    msg << ") lies in no cell of the mesh";
    throw std::runtime_error(msg.str());
  }
  std::vector<double> result(space_->components(), 0.0);
  if (rank == evaluator) {
    double lambda[4];
    barycentric(mesh, cell_, point_.data(), lambda);
    evaluate_in_cell(*space_, ghosted.getData(0).getRawPtr(), cell_, lambda, result.data());
  }
  MPI_Bcast(result.data(), static_cast<int>(result.size()), MPI_DOUBLE, evaluator, mesh.comm);
  return result;
}

std::vector<double> boundary_integral(const FunctionSpace& V, const la::Vector& ghosted,
                                      const std::vector<int>& markers) {
  const int ncomp = V.components();
  std::vector<double> local(ncomp, 0.0), global(ncomp, 0.0), u(ncomp);
  auto values = ghosted.getData(0);
  for_each_facet_point(V, markers, [&](const double* x, double w, int, int cell) {
    double lambda[4];
    barycentric(V.mesh(), cell, x, lambda);
    evaluate_in_cell(V, values.getRawPtr(), cell, lambda, u.data());
    for (int k = 0; k < ncomp; ++k) local[k] += w * u[k];
  });
  MPI_Allreduce(local.data(), global.data(), ncomp, MPI_DOUBLE, MPI_SUM, V.mesh().comm);
  return global;
}

double boundary_flux(const FunctionSpace& V, const la::Vector& ghosted, const std::vector<int>& markers) {
  const Mesh& mesh = V.mesh();
  const int d = mesh.dim;
  if (V.components() != d) throw std::invalid_argument("boundary_flux needs a vector field");
  std::vector<double> u(d);
  double local = 0.0, global = 0.0;
  auto values = ghosted.getData(0);
  for_each_facet_point(V, markers, [&](const double* x, double w, int facet, int cell) {
    const std::array<double, 3> a = outward_area_normal(mesh, facet);
    const double measure = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
    const double n[3] = {a[0] / measure, a[1] / measure, a[2] / measure};
    double lambda[4];
    barycentric(mesh, cell, x, lambda);
    evaluate_in_cell(V, values.getRawPtr(), cell, lambda, u.data());
    for (int k = 0; k < d; ++k) local += w * u[k] * n[k];
  });
  MPI_Allreduce(&local, &global, 1, MPI_DOUBLE, MPI_SUM, mesh.comm);
  return global;
}

double boundary_measure(const Mesh& mesh, const std::vector<int>& markers) {
  double local = 0.0, global = 0.0;
  for (int f = 0; f < mesh.num_facets(); ++f)
    if (has_marker(markers, mesh.facet_marker[f])) local += mesh.facet_measure(f);
  MPI_Allreduce(&local, &global, 1, MPI_DOUBLE, MPI_SUM, mesh.comm);
  return global;
}

}  // namespace fsilab
