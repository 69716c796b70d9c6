#include "core/partition.hpp"

#include "core/facet_key.hpp"
#include "core/lagrange.hpp"

#include <metis.h>

#include <algorithm>
#include <climits>
#include <sstream>
#include <stdexcept>
#include <unordered_map>

namespace fsilab {

namespace {

// Every rank gets the whole GlobalMesh, then keeps its part. At the sizes this testbed runs
// (up to a few million cells on a workstation) a replicated start is cheaper in code and
// time than a parallel graph partitioner, and lets each rank decide ownership of every
// shared vertex and edge without communication.

template <class T>
void broadcast_vector(std::vector<T>& v, MPI_Comm comm) {
  long long n = static_cast<long long>(v.size());
  MPI_Bcast(&n, 1, MPI_LONG_LONG, 0, comm);
  v.resize(static_cast<std::size_t>(n));
  MPI_Bcast(v.data(), static_cast<int>(n * sizeof(T)), MPI_BYTE, 0, comm);
}

std::string serialize(const PhysicalNames& names) {
  std::ostringstream out;
  for (const auto& [n, t] : names.cell_groups) out << "c " << t << ' ' << n << '\n';
  for (const auto& [n, t] : names.facet_groups) out << "f " << t << ' ' << n << '\n';
  for (const auto& [n, t] : names.point_groups) out << "p " << t << ' ' << n << '\n';
  return out.str();
}

PhysicalNames deserialize(const std::string& text) {
  PhysicalNames names;
  std::istringstream in(text);
  char kind;
  int tag;
  std::string name;
  while (in >> kind >> tag && std::getline(in >> std::ws, name)) {
    auto& target = kind == 'c' ? names.cell_groups : kind == 'f' ? names.facet_groups : names.point_groups;
    target[name] = tag;
  }
  return names;
}

void broadcast_mesh(GlobalMesh& g, MPI_Comm comm) {
  MPI_Bcast(&g.dim, 1, MPI_INT, 0, comm);
  broadcast_vector(g.x, comm);
  broadcast_vector(g.cells, comm);
  broadcast_vector(g.cell_marker, comm);
  broadcast_vector(g.facets, comm);
  broadcast_vector(g.facet_marker, comm);
  std::string names = serialize(g.names);
  std::vector<char> buffer(names.begin(), names.end());
  broadcast_vector(buffer, comm);
  g.names = deserialize(std::string(buffer.begin(), buffer.end()));
}

/// Global numbers contiguous per owner, in original order within each owner.
std::vector<GlobalIndex> number_by_owner(const std::vector<int>& owner, int size, std::vector<GlobalIndex>& offsets) {
  offsets.assign(size + 1, 0);
  for (int r : owner) ++offsets[r + 1];
  for (int r = 0; r < size; ++r) offsets[r + 1] += offsets[r];
  std::vector<GlobalIndex> next(offsets.begin(), offsets.end() - 1), gid(owner.size());
  for (std::size_t i = 0; i < owner.size(); ++i) gid[i] = next[owner[i]]++;
  return gid;
}

/// Local index lists: owned entities (by global number), then ghosts (by global number).
std::vector<int> owned_then_ghosts(const std::vector<char>& used, const std::vector<int>& owner,
                                   const std::vector<GlobalIndex>& gid, int rank, int& num_owned) {
  std::vector<int> owned, ghosts;
  for (std::size_t i = 0; i < used.size(); ++i)
    if (used[i]) (owner[i] == rank ? owned : ghosts).push_back(static_cast<int>(i));
  auto by_gid = [&](int a, int b) { return gid[a] < gid[b]; };
  std::sort(owned.begin(), owned.end(), by_gid);
  std::sort(ghosts.begin(), ghosts.end(), by_gid);
  num_owned = static_cast<int>(owned.size());
  owned.insert(owned.end(), ghosts.begin(), ghosts.end());
  return owned;
}

}  // namespace

std::vector<int> partition_cells(const GlobalMesh& g, int num_parts) {
  const int nc = g.num_cells();
  std::vector<int> part(nc, 0);
  if (num_parts <= 1) return part;
  if (nc < num_parts)
    throw std::runtime_error("cannot partition " + std::to_string(nc) + " cells over " + std::to_string(num_parts) +
                             " ranks");
  idx_t ne = nc, nn = g.num_vertices(), ncommon = g.dim, nparts = num_parts, objval = 0;
  std::vector<idx_t> eptr(nc + 1), eind(g.cells.begin(), g.cells.end()), epart(nc), npart(nn);
  for (int c = 0; c <= nc; ++c) eptr[c] = static_cast<idx_t>(c) * (g.dim + 1);
  idx_t options[METIS_NOPTIONS];
  METIS_SetDefaultOptions(options);
  options[METIS_OPTION_SEED] = 1;
  const int status = METIS_PartMeshDual(&ne, &nn, eptr.data(), eind.data(), nullptr, nullptr, &ncommon, &nparts,
                                        nullptr, options, &objval, epart.data(), npart.data());
  if (status != METIS_OK) throw std::runtime_error("METIS_PartMeshDual failed with status " + std::to_string(status));
  for (int c = 0; c < nc; ++c) part[c] = static_cast<int>(epart[c]);
  return part;
}

namespace {

/// Who owns what and how it is numbered, decided alike on every rank from the whole mesh.
struct Ownership {
  std::vector<int> part;                                   // each cell's rank
  std::vector<int> vertex_owner;                           // an entity shared by several ranks belongs to the lowest
  std::vector<int> cell_edges, edge_vertices, edge_owner;  // edges in first-seen order
  std::vector<GlobalIndex> vertex_gid, edge_gid, cell_gid;
  std::vector<GlobalIndex> vertex_offsets, edge_offsets, cell_offsets;
  std::vector<int> facet_cell, facet_local;  // each marked facet's cell and its local facet
  int num_edges() const { return static_cast<int>(edge_owner.size()); }
};

void find_vertex_owners(const GlobalMesh& g, Ownership& o) {
  const int vpc = g.dim + 1;
  o.vertex_owner.assign(g.num_vertices(), INT_MAX);
  for (int c = 0; c < g.num_cells(); ++c)
    for (int i = 0; i < vpc; ++i) {
      int& owner = o.vertex_owner[g.cells[c * vpc + i]];
      owner = std::min(owner, o.part[c]);
    }
}

/// Edges in first-seen order over the cells, each cell's in reference order.
void find_edges(const GlobalMesh& g, Ownership& o) {
  const int d = g.dim, nv = g.num_vertices(), nc = g.num_cells(), vpc = d + 1;
  const int epc = d == 2 ? 3 : 6;
  const auto ref_edges = reference_edges(d);
  o.cell_edges.assign(static_cast<std::size_t>(nc) * epc, 0);
  std::unordered_map<long long, int> index;
  index.reserve(static_cast<std::size_t>(nc) * epc / 2);  // interior edges belong to 2 or more cells
  for (int c = 0; c < nc; ++c)
    for (int e = 0; e < epc; ++e) {
      const int a = g.cells[c * vpc + ref_edges[e][0]], b = g.cells[c * vpc + ref_edges[e][1]];
      const long long key = static_cast<long long>(std::min(a, b)) * nv + std::max(a, b);
      auto [it, inserted] = index.try_emplace(key, static_cast<int>(o.edge_owner.size()));
      if (inserted) {
        o.edge_vertices.push_back(a);
        o.edge_vertices.push_back(b);
        o.edge_owner.push_back(o.part[c]);
      } else {
        o.edge_owner[it->second] = std::min(o.edge_owner[it->second], o.part[c]);
      }
      o.cell_edges[static_cast<std::size_t>(c) * epc + e] = it->second;
    }
}

/// Each marked facet goes to the first cell (in original order) that has it, so a facet
/// between two cells (an interface) is counted once over all ranks.
void find_facet_cells(const GlobalMesh& g, Ownership& o) {
  const int d = g.dim, vpc = d + 1;
  o.facet_cell.assign(g.num_facets(), -1);
  o.facet_local.assign(g.num_facets(), -1);
  if (g.num_facets() == 0) return;
  std::unordered_map<std::array<int, 3>, int, FacetKeyHash> index;
  for (int f = 0; f < g.num_facets(); ++f) index.emplace(facet_key(&g.facets[f * d], d), f);
  int facet_vertices[3];
  for (int c = 0; c < g.num_cells(); ++c)
    for (int opposite = 0; opposite < vpc; ++opposite) {
      for (int i = 0, n = 0; i < vpc; ++i)
        if (i != opposite) facet_vertices[n++] = g.cells[c * vpc + i];
      auto it = index.find(facet_key(facet_vertices, d));
      if (it != index.end() && o.facet_cell[it->second] < 0) {
        o.facet_cell[it->second] = c;
        o.facet_local[it->second] = opposite;
      }
    }
}

Ownership decide_ownership(const GlobalMesh& g, std::vector<int> part, int size) {
  Ownership o;
  o.part = std::move(part);
  find_vertex_owners(g, o);
  find_edges(g, o);
  o.vertex_gid = number_by_owner(o.vertex_owner, size, o.vertex_offsets);
  o.edge_gid = number_by_owner(o.edge_owner, size, o.edge_offsets);
  o.cell_gid = number_by_owner(o.part, size, o.cell_offsets);
  find_facet_cells(g, o);
  return o;
}

/// This rank's vertices and edges (owned, then ghosts); returns each global vertex's local
/// index (-1 where absent) in `local_vertex` and each edge's in `local_edge`.
void add_vertices_and_edges(const GlobalMesh& g, const Ownership& o, int rank, Mesh& m, std::vector<int>& local_vertex,
                            std::vector<int>& local_edge) {
  const int d = g.dim, nv = g.num_vertices(), vpc = d + 1, epc = d == 2 ? 3 : 6;
  std::vector<char> vertex_used(nv, 0), edge_used(o.num_edges(), 0);
  for (int c = 0; c < g.num_cells(); ++c)
    if (o.part[c] == rank) {
      for (int i = 0; i < vpc; ++i) vertex_used[g.cells[c * vpc + i]] = 1;
      for (int e = 0; e < epc; ++e) edge_used[o.cell_edges[static_cast<std::size_t>(c) * epc + e]] = 1;
    }
  const auto vertices = owned_then_ghosts(vertex_used, o.vertex_owner, o.vertex_gid, rank, m.num_owned_vertices);
  const auto edges = owned_then_ghosts(edge_used, o.edge_owner, o.edge_gid, rank, m.num_owned_edges);
  local_vertex.assign(nv, -1);
  local_edge.assign(o.num_edges(), -1);
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    const int v = vertices[i];
    local_vertex[v] = static_cast<int>(i);
    const auto first = g.x.begin() + static_cast<std::ptrdiff_t>(v) * d;
    m.x.insert(m.x.end(), first, first + d);
    m.vertex_gid.push_back(o.vertex_gid[v]);
    m.vertex_original_id.push_back(v);
    m.vertex_owner.push_back(o.vertex_owner[v]);
  }
  for (std::size_t i = 0; i < edges.size(); ++i) {
    const int e = edges[i];
    local_edge[e] = static_cast<int>(i);
    m.edges.push_back(local_vertex[o.edge_vertices[2 * e]]);
    m.edges.push_back(local_vertex[o.edge_vertices[2 * e + 1]]);
    m.edge_gid.push_back(o.edge_gid[e]);
    m.edge_owner.push_back(o.edge_owner[e]);
  }
}

/// This rank's cells (in original order) and the marked facets of those cells.
void add_cells_and_facets(const GlobalMesh& g, const Ownership& o, int rank, Mesh& m,
                          const std::vector<int>& local_vertex, const std::vector<int>& local_edge) {
  const int d = g.dim, nc = g.num_cells(), vpc = d + 1, epc = d == 2 ? 3 : 6;
  std::vector<int> local_cell(nc, -1);
  for (int c = 0; c < nc; ++c) {
    if (o.part[c] != rank) continue;
    local_cell[c] = static_cast<int>(m.cell_gid.size());
    for (int i = 0; i < vpc; ++i) m.cells.push_back(local_vertex[g.cells[c * vpc + i]]);
    for (int e = 0; e < epc; ++e)
      m.cell_edges.push_back(local_edge[o.cell_edges[static_cast<std::size_t>(c) * epc + e]]);
    m.cell_gid.push_back(o.cell_gid[c]);
    m.cell_original_id.push_back(c);
    m.cell_marker.push_back(g.cell_marker[c]);
  }
  for (int f = 0; f < g.num_facets(); ++f) {
    const int c = o.facet_cell[f];
    if (c < 0) throw std::runtime_error("marked facet " + std::to_string(f) + " is not a face of any cell");
    if (o.part[c] != rank) continue;
    for (int i = 0; i < d; ++i) m.facets.push_back(local_vertex[g.facets[f * d + i]]);
    m.facet_marker.push_back(g.facet_marker[f]);
    m.facet_cell.push_back(local_cell[c]);
    m.facet_local_index.push_back(o.facet_local[f]);
  }
}

}  // namespace

Mesh distribute(const GlobalMesh& global_in, MPI_Comm comm) {
  int rank = 0, size = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &size);
  GlobalMesh copy;
  if (rank == 0 && size > 1) copy = global_in;
  if (size > 1) broadcast_mesh(copy, comm);
  const GlobalMesh& g = size > 1 ? copy : global_in;

  std::vector<int> part;
  if (rank == 0) part = partition_cells(g, size);
  if (size > 1) broadcast_vector(part, comm);
  const Ownership o = decide_ownership(g, std::move(part), size);

  Mesh m;
  m.comm = comm;
  m.dim = g.dim;
  m.names = g.names;
  m.num_global_vertices = g.num_vertices();
  m.num_global_edges = o.num_edges();
  m.num_global_cells = g.num_cells();
  m.cell_offset = o.cell_offsets[rank];
  std::vector<int> local_vertex, local_edge;
  add_vertices_and_edges(g, o, rank, m, local_vertex, local_edge);
  add_cells_and_facets(g, o, rank, m, local_vertex, local_edge);
  return m;
}

}  // namespace fsilab
