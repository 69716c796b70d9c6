#include "core/partition.hpp"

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
std::vector<GlobalIndex> number_by_owner(const std::vector<int>& owner, int size,
                                         std::vector<GlobalIndex>& offsets) {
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

struct FacetKeyHash {
  std::size_t operator()(const std::array<int, 3>& k) const {
    std::size_t h = static_cast<std::size_t>(k[0]);
    h = h * 1000003u ^ static_cast<std::size_t>(k[1]);
    h = h * 1000003u ^ static_cast<std::size_t>(k[2]);
    return h;
  }
};

std::array<int, 3> facet_key(const int* v, int n) {
  if (n == 2) return {std::min(v[0], v[1]), std::max(v[0], v[1]), -1};
  std::array<int, 3> k = {v[0], v[1], v[2]};
  std::sort(k.begin(), k.end());
  return k;
}

}  // namespace

std::vector<int> partition_cells(const GlobalMesh& g, int num_parts) {
  const int nc = g.num_cells();
  std::vector<int> part(nc, 0);
  if (num_parts <= 1) return part;
  if (nc < num_parts) throw std::runtime_error("cannot partition " + std::to_string(nc) + " cells over " +
                                               std::to_string(num_parts) + " ranks");
  idx_t ne = nc, nn = g.num_vertices(), ncommon = g.dim, nparts = num_parts, objval = 0;
  std::vector<idx_t> eptr(nc + 1), eind(g.cells.begin(), g.cells.end()), epart(nc), npart(nn);
  for (int c = 0; c <= nc; ++c) eptr[c] = static_cast<idx_t>(c) * (g.dim + 1);
  idx_t options[METIS_NOPTIONS];
  METIS_SetDefaultOptions(options);
  options[METIS_OPTION_SEED] = 1;
  const int status = METIS_PartMeshDual(&ne, &nn, eptr.data(), eind.data(), nullptr, nullptr, &ncommon,
                                        &nparts, nullptr, options, &objval, epart.data(), npart.data());
  if (status != METIS_OK) throw std::runtime_error("METIS_PartMeshDual failed with status " + std::to_string(status));
  for (int c = 0; c < nc; ++c) part[c] = static_cast<int>(epart[c]);
  return part;
}

Mesh distribute(const GlobalMesh& global_in, MPI_Comm comm) {
  int rank = 0, size = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &size);
  GlobalMesh copy;
  if (rank == 0 && size > 1) copy = global_in;
  if (size > 1) broadcast_mesh(copy, comm);
  const GlobalMesh& g = size > 1 ? copy : global_in;

  const int d = g.dim, nv = g.num_vertices(), nc = g.num_cells(), vpc = d + 1;
  std::vector<int> part;
  if (rank == 0) part = partition_cells(g, size);
  if (size > 1) broadcast_vector(part, comm);

  // Ownership: an entity shared by several ranks belongs to the lowest of them.
  std::vector<int> vertex_owner(nv, INT_MAX);
  for (int c = 0; c < nc; ++c)
    for (int i = 0; i < vpc; ++i) {
      int& o = vertex_owner[g.cells[c * vpc + i]];
      o = std::min(o, part[c]);
    }

  // Edges in first-seen order over the cells, each cell's in reference order.
  const int epc = d == 2 ? 3 : 6;
  const auto ref_edges = reference_edges(d);
  std::vector<int> cell_edges(static_cast<std::size_t>(nc) * epc), edge_vertices, edge_owner;
  {
    std::unordered_map<long long, int> index;
    index.reserve(static_cast<std::size_t>(nc) * epc / 2);  // interior edges belong to 2 or more cells
    for (int c = 0; c < nc; ++c)
      for (int e = 0; e < epc; ++e) {
        const int a = g.cells[c * vpc + ref_edges[e][0]], b = g.cells[c * vpc + ref_edges[e][1]];
        const long long key = static_cast<long long>(std::min(a, b)) * nv + std::max(a, b);
        auto [it, inserted] = index.try_emplace(key, static_cast<int>(edge_owner.size()));
        if (inserted) {
          edge_vertices.push_back(a);
          edge_vertices.push_back(b);
          edge_owner.push_back(part[c]);
        } else {
          edge_owner[it->second] = std::min(edge_owner[it->second], part[c]);
        }
        cell_edges[static_cast<std::size_t>(c) * epc + e] = it->second;
      }
  }
  const int ne = static_cast<int>(edge_owner.size());

  std::vector<GlobalIndex> vertex_offsets, edge_offsets, cell_offsets;
  const auto vertex_gid = number_by_owner(vertex_owner, size, vertex_offsets);
  const auto edge_gid = number_by_owner(edge_owner, size, edge_offsets);
  const auto cell_gid = number_by_owner(part, size, cell_offsets);

  // Each marked facet goes to the first cell (in original order) that has it, so a facet
  // between two cells (an interface) is counted once over all ranks.
  std::vector<int> facet_cell(g.num_facets(), -1), facet_local(g.num_facets(), -1);
  if (g.num_facets() > 0) {
    std::unordered_map<std::array<int, 3>, int, FacetKeyHash> index;
    for (int f = 0; f < g.num_facets(); ++f) index.emplace(facet_key(&g.facets[f * d], d), f);
    int facet_vertices[3];
    for (int c = 0; c < nc; ++c)
      for (int opposite = 0; opposite < vpc; ++opposite) {
        for (int i = 0, n = 0; i < vpc; ++i)
          if (i != opposite) facet_vertices[n++] = g.cells[c * vpc + i];
        auto it = index.find(facet_key(facet_vertices, d));
        if (it != index.end() && facet_cell[it->second] < 0) {
          facet_cell[it->second] = c;
          facet_local[it->second] = opposite;
        }
      }
  }

  // --- this rank's part
  Mesh m;
  m.comm = comm;
  m.dim = d;
  m.names = g.names;
  m.num_global_vertices = nv;
  m.num_global_edges = ne;
  m.num_global_cells = nc;
  m.cell_offset = cell_offsets[rank];

  std::vector<int> local_cells;
  std::vector<char> vertex_used(nv, 0), edge_used(ne, 0);
  for (int c = 0; c < nc; ++c)
    if (part[c] == rank) {
      local_cells.push_back(c);
      for (int i = 0; i < vpc; ++i) vertex_used[g.cells[c * vpc + i]] = 1;
      for (int e = 0; e < epc; ++e) edge_used[cell_edges[static_cast<std::size_t>(c) * epc + e]] = 1;
    }

  const auto vertices = owned_then_ghosts(vertex_used, vertex_owner, vertex_gid, rank, m.num_owned_vertices);
  const auto edges = owned_then_ghosts(edge_used, edge_owner, edge_gid, rank, m.num_owned_edges);
  std::vector<int> local_vertex(nv, -1), local_edge(ne, -1), local_cell(nc, -1);
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    const int v = vertices[i];
    local_vertex[v] = static_cast<int>(i);
    m.x.insert(m.x.end(), g.x.begin() + static_cast<std::ptrdiff_t>(v) * d, g.x.begin() + static_cast<std::ptrdiff_t>(v + 1) * d);
    m.vertex_gid.push_back(vertex_gid[v]);
    m.vertex_original_id.push_back(v);
    m.vertex_owner.push_back(vertex_owner[v]);
  }
  for (std::size_t i = 0; i < edges.size(); ++i) {
    const int e = edges[i];
    local_edge[e] = static_cast<int>(i);
    m.edges.push_back(local_vertex[edge_vertices[2 * e]]);
    m.edges.push_back(local_vertex[edge_vertices[2 * e + 1]]);
    m.edge_gid.push_back(edge_gid[e]);
    m.edge_owner.push_back(edge_owner[e]);
  }
  for (int c : local_cells) {
    local_cell[c] = static_cast<int>(m.cell_gid.size());
    for (int i = 0; i < vpc; ++i) m.cells.push_back(local_vertex[g.cells[c * vpc + i]]);
    for (int e = 0; e < epc; ++e) m.cell_edges.push_back(local_edge[cell_edges[static_cast<std::size_t>(c) * epc + e]]);
    m.cell_gid.push_back(cell_gid[c]);
    m.cell_original_id.push_back(c);
    m.cell_marker.push_back(g.cell_marker[c]);
  }
  for (int f = 0; f < g.num_facets(); ++f) {
    const int c = facet_cell[f];
    if (c < 0) throw std::runtime_error("marked facet " + std::to_string(f) + " is not a face of any cell");
    if (part[c] != rank) continue;
    for (int i = 0; i < d; ++i) m.facets.push_back(local_vertex[g.facets[f * d + i]]);
    m.facet_marker.push_back(g.facet_marker[f]);
    m.facet_cell.push_back(local_cell[c]);
    m.facet_local_index.push_back(facet_local[f]);
  }
  return m;
}

}  // namespace fsilab
