#pragma once
/// Continuous Lagrange spaces P1 and P2 (scalar or vector-valued) on a distributed Mesh, and
/// their distributed degree-of-freedom maps.
///
/// Nodes are the vertices (P1) or the vertices and edge midpoints (P2). Local node order:
/// owned vertices, owned edges, ghost vertices, ghost edges — so that the owned nodes come
/// first, which is what Tpetra's FE (owned + shared) maps require. Global node numbers are
/// contiguous per owning rank. Vector components are interleaved:
/// dof = node * components + component, locally and globally.

#include "core/linalg.hpp"
#include "core/mesh.hpp"

#include <array>
#include <vector>

namespace fsilab {

class FunctionSpace {
 public:
  /// degree 1 or 2; components 1 (scalar) or mesh.dim (vector), or any count for mixed use.
  FunctionSpace(const Mesh& mesh, int degree, int components);

  const Mesh& mesh() const { return *mesh_; }
  int degree() const { return degree_; }
  int components() const { return components_; }
  int nodes_per_cell() const { return nodes_per_cell_; }

  int num_nodes() const { return static_cast<int>(node_gid_.size()); }  ///< owned + ghost
  int num_owned_nodes() const { return num_owned_nodes_; }
  GlobalIndex num_global_nodes() const { return num_global_nodes_; }
  GlobalIndex num_global_dofs() const { return num_global_nodes_ * components_; }
  int num_owned_dofs() const { return num_owned_nodes_ * components_; }

  /// Local node numbers of a cell: vertices in cell order, then (P2) edges in
  /// Mesh::cell_edges order.
  const int* cell_nodes(int c) const { return &cell_nodes_[static_cast<size_t>(c) * nodes_per_cell_]; }
  GlobalIndex node_gid(int n) const { return node_gid_[n]; }
  /// Rank-count independent key of a node (for checkpoints and comparisons): the vertex's
  /// original id, or for an edge Nv + min(a,b) * Nv + max(a,b) from its vertices' original ids.
  GlobalIndex node_original_id(int n) const { return node_original_id_[n]; }
  /// Current position of a node (vertex, or edge midpoint on the straight-sided mesh).
  std::array<double, 3> node_coordinates(int n) const;
  /// For vertex nodes, the mesh vertex; -1 for edge nodes.
  int node_vertex(int n) const { return node_vertex_[n]; }
  /// Local node of a mesh vertex.
  int vertex_node(int v) const { return vertex_node_[v]; }

  /// Dof maps: owned (one-to-one, the solver's map) and owned + shared (what a rank's cells touch).
  Teuchos::RCP<const la::Map> owned_map() const { return owned_map_; }
  Teuchos::RCP<const la::Map> overlap_map() const { return overlap_map_; }

  /// Copy owned values into a vector on the overlap map, ghosts included (collective).
  void to_ghosted(const la::Vector& owned, la::Vector& ghosted) const;
  /// Set the owned values to f(node position, component): interpolation into the space.
  template <class F>
  void interpolate(la::Vector& owned, F&& f) const {
    auto values = owned.getDataNonConst(0);
    for (int n = 0; n < num_owned_nodes_; ++n) {
      const auto x = node_coordinates(n);
      for (int k = 0; k < components_; ++k) values[n * components_ + k] = f(x, k);
    }
  }

 private:
  const Mesh* mesh_;
  int degree_, components_, nodes_per_cell_;
  int num_owned_nodes_ = 0;
  GlobalIndex num_global_nodes_ = 0;
  std::vector<int> cell_nodes_;
  std::vector<GlobalIndex> node_gid_, node_original_id_;
  std::vector<int> node_vertex_, node_edge_, vertex_node_;
  Teuchos::RCP<const la::Map> owned_map_, overlap_map_;
  Teuchos::RCP<const la::Import> importer_;  ///< owned -> overlap, built once
};

}  // namespace fsilab
