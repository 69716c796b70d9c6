#include "unified/vertex_exchange.hpp"

#include <algorithm>
#include <numeric>
#include <stdexcept>
#include <string>
#include <unordered_map>

namespace fsilab::unified {

namespace {

std::vector<int> displacements(const std::vector<int>& counts) {
  std::vector<int> d(counts.size() + 1, 0);
  std::partial_sum(counts.begin(), counts.end(), d.begin() + 1);
  return d;
}

}  // namespace

VertexMinExchange::VertexMinExchange(const Mesh& mesh) : comm_(mesh.comm) {
  const int size = mesh.size();
  // Ghosts grouped by owner: vertex_owner is the only per-vertex rank a rank knows.
  std::vector<std::vector<int>> by_owner(size);
  for (int v = mesh.num_owned_vertices; v < mesh.num_vertices(); ++v) by_owner[mesh.vertex_owner[v]].push_back(v);
  ghost_counts_.resize(size);
  std::vector<GlobalIndex> asked;
  for (int r = 0; r < size; ++r) {
    ghost_counts_[r] = static_cast<int>(by_owner[r].size());
    for (int v : by_owner[r]) ghost_.push_back(v), asked.push_back(mesh.vertex_gid[v]);
  }
  ghost_displacements_ = displacements(ghost_counts_);

  owned_counts_.resize(size);
  MPI_Alltoall(ghost_counts_.data(), 1, MPI_INT, owned_counts_.data(), 1, MPI_INT, comm_);
  owned_displacements_ = displacements(owned_counts_);
  std::vector<GlobalIndex> wanted(owned_displacements_.back());
  MPI_Alltoallv(asked.data(), ghost_counts_.data(), ghost_displacements_.data(), MPI_LONG_LONG, wanted.data(),
                owned_counts_.data(), owned_displacements_.data(), MPI_LONG_LONG, comm_);

  std::unordered_map<GlobalIndex, int> local_of;
  for (int v = 0; v < mesh.num_owned_vertices; ++v) local_of.emplace(mesh.vertex_gid[v], v);
  owned_.reserve(wanted.size());
  for (GlobalIndex gid : wanted) {
    const auto it = local_of.find(gid);
    if (it == local_of.end())
      throw std::logic_error("vertex " + std::to_string(gid) + " asked of a rank not owning it");
    owned_.push_back(it->second);
  }
}

std::vector<int> VertexMinExchange::minimize(std::vector<double>& value) const {
  std::vector<int> fell;
  std::vector<double> ghost_values(ghost_.size()), owned_values(owned_.size());
  for (std::size_t i = 0; i < ghost_.size(); ++i) ghost_values[i] = value[ghost_[i]];
  MPI_Alltoallv(ghost_values.data(), ghost_counts_.data(), ghost_displacements_.data(), MPI_DOUBLE, owned_values.data(),
                owned_counts_.data(), owned_displacements_.data(), MPI_DOUBLE, comm_);
  for (std::size_t i = 0; i < owned_.size(); ++i) {
    double& v = value[owned_[i]];
    if (owned_values[i] < v) v = owned_values[i], fell.push_back(owned_[i]);
  }
  for (std::size_t i = 0; i < owned_.size(); ++i) owned_values[i] = value[owned_[i]];
  MPI_Alltoallv(owned_values.data(), owned_counts_.data(), owned_displacements_.data(), MPI_DOUBLE, ghost_values.data(),
                ghost_counts_.data(), ghost_displacements_.data(), MPI_DOUBLE, comm_);
  for (std::size_t i = 0; i < ghost_.size(); ++i) {
    double& v = value[ghost_[i]];
    if (ghost_values[i] < v) v = ghost_values[i], fell.push_back(ghost_[i]);
  }
  std::sort(fell.begin(), fell.end());  // an owned vertex ghosted on several ranks comes once
  fell.erase(std::unique(fell.begin(), fell.end()), fell.end());
  return fell;
}

}  // namespace fsilab::unified
