#include "coupling/interface_map.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <stdexcept>

namespace fsilab::coupling {

namespace {

std::set<int> tagged_vertices(const Mesh& mesh, int tag) {
  std::set<int> v;
  for (int f = 0; f < mesh.num_facets(); ++f)
    if (mesh.facet_marker[f] == tag)
      for (int a = 0; a < mesh.dim; ++a) v.insert(mesh.facets[static_cast<std::size_t>(f) * mesh.dim + a]);
  return v;
}

}  // namespace

InterfaceMap::InterfaceMap(const Mesh& fluid, const std::vector<int>& fluid_parent, int tag_fluid, const Mesh& solid,
                           const std::vector<int>& solid_parent, int tag_solid, const FunctionSpace& solid_space)
    : dim_(fluid.dim), solid_space_(&solid_space) {
  int ranks = 1;
  MPI_Comm_size(fluid.comm, &ranks);
  if (ranks != 1) throw std::runtime_error("partitioned FSI: the interface map is serial only (run on 1 rank)");
  if (dim_ != 2) throw std::runtime_error("partitioned FSI: 2D only (the traction lumping is per facet length)");
  std::map<int, int> solid_by_parent;
  for (int v : tagged_vertices(solid, tag_solid))
    solid_by_parent[solid_parent.at(static_cast<std::size_t>(solid.vertex_original_id[v]))] = v;
  std::map<int, int> index_of_solid;
  for (int v : tagged_vertices(fluid, tag_fluid)) {
    const int parent = fluid_parent.at(static_cast<std::size_t>(fluid.vertex_original_id[v]));
    const auto it = solid_by_parent.find(parent);
    if (it == solid_by_parent.end())
      throw std::runtime_error(fmt::format("interface: fluid vertex {} (parent {}) has no solid partner", v, parent));
    for (int a = 0; a < dim_; ++a)
      if (std::abs(fluid.x[static_cast<std::size_t>(v) * dim_ + a] - solid.x[static_cast<std::size_t>(it->second) * dim_ + a]) > 1e-12)
        throw std::runtime_error("interface: matched vertices lie at different positions");
    index_of_solid[it->second] = static_cast<int>(fluid_vertices_.size());
    fluid_vertices_.push_back(v);
    solid_vertices_.push_back(it->second);
  }
  if (fluid_vertices_.size() != solid_by_parent.size())
    throw std::runtime_error(fmt::format("interface: {} fluid and {} solid vertices", fluid_vertices_.size(),
                                         solid_by_parent.size()));
  lumped_length_.assign(fluid_vertices_.size(), 0.0);
  for (int f = 0; f < solid.num_facets(); ++f) {
    if (solid.facet_marker[f] != tag_solid) continue;
    const int a = solid.facets[2 * static_cast<std::size_t>(f)], b = solid.facets[2 * static_cast<std::size_t>(f) + 1];
    const double L = solid.facet_measure(f);
    const int ia = index_of_solid.at(a), ib = index_of_solid.at(b);
    lumped_length_[ia] += 0.5 * L;
    lumped_length_[ib] += 0.5 * L;
    if (solid_space.degree() == 2) {
      // The edge node at the facet's midpoint (found by position: the space keeps its edges private).
      const double mx = 0.5 * (solid.x[2 * a] + solid.x[2 * b]), my = 0.5 * (solid.x[2 * a + 1] + solid.x[2 * b + 1]);
      int best = -1;
      double best_d = std::numeric_limits<double>::max();
      for (int n = 0; n < solid_space.num_owned_nodes(); ++n) {
        if (solid_space.node_vertex(n) >= 0) continue;
        const auto x = solid_space.node_coordinates(n);
        const double d = std::hypot(x[0] - mx, x[1] - my);
        if (d < best_d) best_d = d, best = n;
      }
      if (best < 0 || best_d > 1e-9 * L) throw std::runtime_error("interface: no P2 edge node at a facet midpoint");
      edge_nodes_.push_back({best, ia, ib});
    }
  }
}

void InterfaceMap::gather_solid(const FunctionSpace& space, const la::Vector& u, Eigen::Ref<Eigen::VectorXd> out) const {
  auto values = u.getData(0);
  const int c = space.components();
  for (int i = 0; i < size(); ++i) {
    const int n = space.vertex_node(solid_vertices_[i]);
    for (int a = 0; a < dim_; ++a) out[i * dim_ + a] = values[n * c + a];
  }
}

void InterfaceMap::forces_to_traction(const Eigen::VectorXd& forces, la::Vector& traction) const {
  traction.putScalar(0.0);
  auto t = traction.getDataNonConst(0);
  const FunctionSpace& S = *solid_space_;
  for (int i = 0; i < size(); ++i) {
    const int n = S.vertex_node(solid_vertices_[i]);
    for (int a = 0; a < dim_; ++a) t[n * dim_ + a] = forces[i * dim_ + a] / lumped_length_[i];
  }
  for (const auto& [node, ia, ib] : edge_nodes_)
    for (int a = 0; a < dim_; ++a)
      t[node * dim_ + a] = 0.5 * (forces[ia * dim_ + a] / lumped_length_[ia] + forces[ib * dim_ + a] / lumped_length_[ib]);
}

}  // namespace fsilab::coupling
