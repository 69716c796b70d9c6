#pragma once
/// Lagrange shape functions P1 and P2 on the reference simplex, and the affine reference map.
///
/// Node order (the same as VTK/XDMF Triangle_6 and Tetrahedron_10, so P2 output needs no
/// permutation): vertices 0..dim, then edges
///   2D: (0,1) (1,2) (2,0)
///   3D: (0,1) (1,2) (2,0) (0,3) (1,3) (2,3)
/// Mesh::cell_edges follows the same edge order.

#include <Eigen/Dense>

#include <array>

namespace fsilab {

/// Local vertex pairs of the reference edges, in node order.
inline constexpr int kTriangleEdges[3][2] = {{0, 1}, {1, 2}, {2, 0}};
inline constexpr int kTetrahedronEdges[6][2] = {{0, 1}, {1, 2}, {2, 0}, {0, 3}, {1, 3}, {2, 3}};
inline const int (*reference_edges(int dim))[2] { return dim == 2 ? kTriangleEdges : kTetrahedronEdges; }

inline int lagrange_nodes_per_cell(int dim, int degree) { return degree == 1 ? dim + 1 : (dim == 2 ? 6 : 10); }

/// Values (n) and reference gradients (n x dim, row i = grad of node i) at reference point xi.
void lagrange_basis(int dim, int degree, const std::array<double, 3>& xi, double* values, double* gradients);

/// The affine map x = x0 + J xi of a simplex with vertex coordinates `vertices` (dim+1 rows).
template <int D>
struct AffineMap {
  Eigen::Matrix<double, D, D> J, J_inv_T;
  double det = 0.0;
  Eigen::Matrix<double, D, 1> x0;

  template <class VertexAccess>
  explicit AffineMap(VertexAccess&& vertex) {
    for (int k = 0; k < D; ++k) x0[k] = vertex(0)[k];
    for (int j = 0; j < D; ++j)
      for (int k = 0; k < D; ++k) J(k, j) = vertex(j + 1)[k] - x0[k];
    det = J.determinant();
    J_inv_T = J.inverse().transpose();
  }
  Eigen::Matrix<double, D, 1> map(const std::array<double, 3>& xi) const {
    Eigen::Matrix<double, D, 1> r;
    for (int k = 0; k < D; ++k) r[k] = xi[k];
    return x0 + J * r;
  }
};

/// Gradients of the barycentric coordinates of a simplex (the P1 gradients), rows = vertices.
template <int D>
Eigen::Matrix<double, D + 1, D> p1_gradients(const Eigen::Matrix<double, D, D>& J_inv_T) {
  Eigen::Matrix<double, D + 1, D> G;
  for (int k = 0; k < D; ++k) {
    G.row(k + 1) = J_inv_T.col(k).transpose();
  }
  G.row(0) = -G.bottomRows(D).colwise().sum();
  return G;
}

}  // namespace fsilab

#include "core/mesh.hpp"
#include "core/quadrature.hpp"

#include <vector>

namespace fsilab {

/// Shape function values and reference gradients of one element type at the points of one
/// quadrature rule, computed once and reused by every cell.
struct ReferenceTabulation {
  int dim = 2, degree = 1, nodes = 3;
  const QuadratureRule* rule = nullptr;
  std::vector<double> values;     ///< [q * nodes + i]
  std::vector<double> gradients;  ///< [(q * nodes + i) * dim + k]

  ReferenceTabulation(int dim, int degree, int quadrature_degree);
  double value(int q, int i) const { return values[static_cast<std::size_t>(q) * nodes + i]; }
  const double* gradient(int q, int i) const { return &gradients[(static_cast<std::size_t>(q) * nodes + i) * dim]; }
};

}  // namespace fsilab

namespace fsilab {

/// The affine map of cell c of a mesh, from its current vertex coordinates.
template <int D>
AffineMap<D> cell_map(const Mesh& mesh, int c) {
  const int* v = mesh.cell_vertices(c);
  return AffineMap<D>([&](int i) { return mesh.vertex(v[i]); });
}

/// Gradients in the cell's coordinates of all Nodes shape functions at quadrature point q of
/// a tabulation (rows = nodes), from the transposed inverse Jacobian of its affine map.
template <int D, int Nodes>
Eigen::Matrix<double, Nodes, D> physical_gradients(const ReferenceTabulation& tab, int q,
                                                   const Eigen::Matrix<double, D, D>& J_inv_T) {
  Eigen::Matrix<double, Nodes, D> G;
  for (int i = 0; i < Nodes; ++i)
    G.row(i) = (J_inv_T * Eigen::Map<const Eigen::Matrix<double, D, 1>>(tab.gradient(q, i))).transpose();
  return G;
}

}  // namespace fsilab
