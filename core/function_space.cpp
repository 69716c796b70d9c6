#include "core/function_space.hpp"

#include "core/lagrange.hpp"

#include <stdexcept>
#include <string>

namespace fsilab {

namespace {

/// The global dofs of `nodes` with `components` interleaved per node: gid * components + k.
std::vector<la::GlobalOrdinal> interleaved_dofs(const std::vector<GlobalIndex>& nodes, int components) {
  std::vector<la::GlobalOrdinal> dofs(nodes.size() * static_cast<std::size_t>(components));
  for (std::size_t n = 0; n < nodes.size(); ++n)
    for (int k = 0; k < components; ++k) dofs[n * components + k] = nodes[n] * components + k;
  return dofs;
}

}  // namespace

FunctionSpace::FunctionSpace(const Mesh& mesh, int degree, int components)
    : mesh_(&mesh),
      degree_(degree),
      components_(components),
      nodes_per_cell_(lagrange_nodes_per_cell(mesh.dim, degree)) {
  if (degree != 1 && degree != 2)
    throw std::invalid_argument("FunctionSpace: degree " + std::to_string(degree) + " (need 1 or 2)");
  if (components < 1) throw std::invalid_argument("FunctionSpace: components must be >= 1");

  const int size = mesh.size();
  const int nv = mesh.num_vertices(), ne = degree == 2 ? mesh.num_edges() : 0;
  const int nov = mesh.num_owned_vertices, noe = degree == 2 ? mesh.num_owned_edges : 0;

  // Per-rank offsets of owned vertices and edges, to give each rank one contiguous block of
  // global node numbers: [vertices of r, edges of r] for r = 0, 1, ...
  std::vector<long long> owned_counts(2 * size), mine = {nov, noe};
  MPI_Allgather(mine.data(), 2, MPI_LONG_LONG, owned_counts.data(), 2, MPI_LONG_LONG, mesh.comm);
  std::vector<GlobalIndex> vertex_offset(size + 1, 0), edge_offset(size + 1, 0), node_offset(size + 1, 0);
  for (int r = 0; r < size; ++r) {
    vertex_offset[r + 1] = vertex_offset[r] + owned_counts[2 * r];
    edge_offset[r + 1] = edge_offset[r] + owned_counts[2 * r + 1];
    node_offset[r + 1] = node_offset[r] + owned_counts[2 * r] + owned_counts[2 * r + 1];
  }
  num_global_nodes_ = node_offset[size];
  num_owned_nodes_ = nov + noe;

  auto vertex_node_gid = [&](int v) {
    const int q = mesh.vertex_owner[v];
    return mesh.vertex_gid[v] - vertex_offset[q] + node_offset[q];
  };
  auto edge_node_gid = [&](int e) {
    const int q = mesh.edge_owner[e];
    return mesh.edge_gid[e] - edge_offset[q] + node_offset[q] + owned_counts[2 * q];
  };
  const GlobalIndex Nv = mesh.num_global_vertices;
  auto edge_key = [&](int e) {
    const GlobalIndex a = mesh.vertex_original_id[mesh.edges[2 * e]];
    const GlobalIndex b = mesh.vertex_original_id[mesh.edges[2 * e + 1]];
    return Nv + std::min(a, b) * Nv + std::max(a, b);
  };

  // Local order: owned vertices, owned edges, ghost vertices, ghost edges.
  vertex_node_.assign(nv, -1);
  std::vector<int> edge_node(ne, -1);
  auto add_vertex = [&](int v) {
    vertex_node_[v] = static_cast<int>(node_gid_.size());
    node_gid_.push_back(vertex_node_gid(v));
    node_original_id_.push_back(mesh.vertex_original_id[v]);
    node_vertex_.push_back(v);
    node_edge_.push_back(-1);
  };
  auto add_edge = [&](int e) {
    edge_node[e] = static_cast<int>(node_gid_.size());
    node_gid_.push_back(edge_node_gid(e));
    node_original_id_.push_back(edge_key(e));
    node_vertex_.push_back(-1);
    node_edge_.push_back(e);
  };
  for (int v = 0; v < nov; ++v) add_vertex(v);
  for (int e = 0; e < noe; ++e) add_edge(e);
  for (int v = nov; v < nv; ++v) add_vertex(v);
  for (int e = noe; e < ne; ++e) add_edge(e);

  const int nc = mesh.num_cells(), vpc = mesh.vertices_per_cell(), epc = mesh.edges_per_cell();
  cell_nodes_.resize(static_cast<std::size_t>(nc) * nodes_per_cell_);
  for (int c = 0; c < nc; ++c) {
    int* nodes = &cell_nodes_[static_cast<std::size_t>(c) * nodes_per_cell_];
    for (int i = 0; i < vpc; ++i) nodes[i] = vertex_node_[mesh.cells[c * vpc + i]];
    if (degree == 2)
      for (int e = 0; e < epc; ++e) nodes[vpc + e] = edge_node[mesh.cell_edges[static_cast<std::size_t>(c) * epc + e]];
  }

  auto comm = la::make_comm(mesh.comm);
  const auto invalid = Teuchos::OrdinalTraits<Tpetra::global_size_t>::invalid();
  owned_map_ = Teuchos::rcp(new la::Map(static_cast<Tpetra::global_size_t>(num_global_dofs()),
                                        static_cast<std::size_t>(num_owned_dofs()), 0, comm));
  const std::vector<la::GlobalOrdinal> overlap = interleaved_dofs(node_gid_, components_);
  overlap_map_ = Teuchos::rcp(new la::Map(invalid, Teuchos::ArrayView<const la::GlobalOrdinal>(overlap), 0, comm));
  importer_ = Teuchos::rcp(new la::Import(owned_map_, overlap_map_));
}

void FunctionSpace::to_ghosted(const la::Vector& owned, la::Vector& ghosted) const {
  ghosted.doImport(owned, *importer_, Tpetra::INSERT);
}

std::array<double, 3> FunctionSpace::node_coordinates(int n) const {
  std::array<double, 3> p = {0, 0, 0};
  const int d = mesh_->dim;
  if (node_vertex_[n] >= 0) {
    for (int k = 0; k < d; ++k) p[k] = mesh_->vertex(node_vertex_[n])[k];
  } else {
    const int e = node_edge_[n];
    for (int k = 0; k < d; ++k)
      p[k] = 0.5 * (mesh_->vertex(mesh_->edges[2 * e])[k] + mesh_->vertex(mesh_->edges[2 * e + 1])[k]);
  }
  return p;
}

}  // namespace fsilab
