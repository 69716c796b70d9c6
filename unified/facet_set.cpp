#include "unified/facet_set.hpp"

#include <algorithm>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>

namespace fsilab::unified {

namespace {

/// Every rank's values, concatenated in rank order.
template <class T>
std::vector<T> all_gather(const std::vector<T>& local, MPI_Datatype type, MPI_Comm comm) {
  int size = 1;
  MPI_Comm_size(comm, &size);
  std::vector<int> counts(size), offsets(size + 1, 0);
  const int n = static_cast<int>(local.size());
  MPI_Allgather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, comm);
  std::partial_sum(counts.begin(), counts.end(), offsets.begin() + 1);
  std::vector<T> all(offsets.back());
  MPI_Allgatherv(local.data(), n, type, all.data(), counts.data(), offsets.data(), type, comm);
  return all;
}

}  // namespace

std::string marker_list(const std::vector<int>& markers) {
  std::string text;
  for (int m : markers) text += (text.empty() ? "" : ", ") + std::to_string(m);
  return text;
}

Point vertex_point(const Mesh& mesh, int v) {
  Point p{0.0, 0.0, 0.0};
  for (int k = 0; k < mesh.dim; ++k) p[k] = mesh.vertex(v)[k];
  return p;
}

FacetSet gather_facets(const Mesh& mesh, const std::vector<int>& markers, const std::string& role) {
  const int dim = mesh.dim;
  std::vector<double> coordinates;  // 3 * dim per facet
  std::vector<long long> keys;      // dim sorted original ids per facet
  for (int f = 0; f < mesh.num_facets(); ++f) {
    if (std::find(markers.begin(), markers.end(), mesh.facet_marker[f]) == markers.end()) continue;
    std::array<long long, 3> key{};
    for (int i = 0; i < dim; ++i) {
      const int v = mesh.facets[static_cast<std::size_t>(f) * dim + i];
      const Point p = vertex_point(mesh, v);
      coordinates.insert(coordinates.end(), p.begin(), p.end());
      key[i] = mesh.vertex_original_id[v];
    }
    for (int i = 1; i < dim; ++i)  // insertion sort of at most 3
      for (int j = i; j > 0 && key[j] < key[j - 1]; --j) std::swap(key[j], key[j - 1]);
    keys.insert(keys.end(), key.begin(), key.begin() + dim);
  }
  const auto all_coordinates = all_gather(coordinates, MPI_DOUBLE, mesh.comm);
  const auto all_keys = all_gather(keys, MPI_LONG_LONG, mesh.comm);
  const std::size_t n = all_keys.size() / dim;
  if (n == 0)
    throw std::runtime_error("the " + role + " facet group(s) with marker(s) " + marker_list(markers) +
                             " have no facets");

  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return std::lexicographical_compare(&all_keys[a * dim], &all_keys[a * dim] + dim, &all_keys[b * dim],
                                        &all_keys[b * dim] + dim);
  });
  FacetSet set;
  set.dim = dim;
  set.facets.resize(n);
  for (std::size_t i = 0; i < n; ++i)
    for (int j = 0; j < dim; ++j)
      for (int k = 0; k < 3; ++k) set.facets[i].vertex[j][k] = all_coordinates[(order[i] * dim + j) * 3 + k];
  return set;
}

Closest distance_to(const FacetSet& set, const Point& p) {
  Closest best{std::numeric_limits<double>::infinity(), {}};
  for (const Facet& f : set.facets) {
    const Closest c = point_to_facet(set.dim, p, f);
    if (c.distance < best.distance) best = c;
  }
  return best;
}

Closest distance_between(const FacetSet& a, const FacetSet& b) {
  Closest best{std::numeric_limits<double>::infinity(), {}};
  for (const Facet& fa : a.facets)
    for (const Facet& fb : b.facets) {
      const Closest c = facet_to_facet(a.dim, fa, fb);
      if (c.distance < best.distance) best = c;
    }
  return best;
}

}  // namespace fsilab::unified
