#include "unified/eikonal_distance.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <string>

namespace fsilab::unified {

namespace {

constexpr double infinity = std::numeric_limits<double>::infinity();

/// A rank count's rounds are bounded by how often the front crosses between parts; this is
/// far beyond that, and only guards against a broken exchange.
constexpr int max_rounds = 10000;

bool has(const std::vector<int>& markers, int marker) {
  return std::find(markers.begin(), markers.end(), marker) != markers.end();
}

/// Ties of distance resolve to the least point, so that the answer is that of any rank count.
bool before(const MinimalDistance& a, const MinimalDistance& b) {
  if (a.distance != b.distance) return a.distance < b.distance;
  return a.point < b.point;
}

long long global_sum(long long local, MPI_Comm comm) {
  long long sum = 0;
  MPI_Allreduce(&local, &sum, 1, MPI_LONG_LONG, MPI_SUM, comm);
  return sum;
}

/// The lexicographically least (distance, point) over the ranks: the least distance, then
/// among the ranks that have it the least x, then y, then z.
MinimalDistance least_over_ranks(const MinimalDistance& local, MPI_Comm comm) {
  MinimalDistance best;
  MPI_Allreduce(&local.distance, &best.distance, 1, MPI_DOUBLE, MPI_MIN, comm);
  bool tied = local.distance == best.distance;
  for (int k = 0; k < 3; ++k) {
    const double mine = tied ? local.point[k] : infinity;
    MPI_Allreduce(&mine, &best.point[k], 1, MPI_DOUBLE, MPI_MIN, comm);
    tied = tied && local.point[k] == best.point[k];
  }
  return best;
}

}  // namespace

EikonalDistance::EikonalDistance(const Mesh& mesh, int exact_layers, double band)
    : mesh_(mesh), exact_layers_(exact_layers), band_(band), exchange_(mesh), marching_(mesh) {
  if (exact_layers < 1) throw std::invalid_argument("exact_layers must be at least 1");
  if (!(band > 0.0)) throw std::invalid_argument("the Eikonal band must be positive");
}

/// fixed_: the source's vertices and those of the cells within exact_layers_ layers of them,
/// on every rank that holds them (each layer's marks are made consistent by the exchange,
/// which keeps 0 for "marked" over 1 for "not").
void EikonalDistance::mark_band(const std::vector<int>& source_markers) {
  const int n = mesh_.num_vertices(), dim = mesh_.dim;
  std::vector<double> unmarked(n, 1.0);
  for (int f = 0; f < mesh_.num_facets(); ++f)
    if (has(source_markers, mesh_.facet_marker[f]))
      for (int i = 0; i < dim; ++i) unmarked[mesh_.facets[static_cast<std::size_t>(f) * dim + i]] = 0.0;
  exchange_.minimize(unmarked);
  for (int v = 0; v < n; ++v)
    if (unmarked[v] == 0.0) d_[v] = 0.0;  // exactly, whatever the facet formulas round to
  for (int layer = 0; layer < exact_layers_; ++layer) {
    std::vector<double> next = unmarked;
    for (int c = 0; c < mesh_.num_cells(); ++c) {
      const int* cell = mesh_.cell_vertices(c);
      if (std::none_of(cell, cell + dim + 1, [&](int v) { return unmarked[v] == 0.0; })) continue;
      for (int i = 0; i <= dim; ++i) next[cell[i]] = 0.0;
    }
    exchange_.minimize(next);
    unmarked.swap(next);
  }
  for (int v = 0; v < n; ++v) {
    fixed_[v] = unmarked[v] == 0.0;
    if (fixed_[v] && d_[v] != 0.0) d_[v] = source_tree_.nearest(vertex_point(mesh_, v)).distance;
  }
}

const std::vector<double>& EikonalDistance::distance(const std::vector<int>& source_markers) {
  source_ = gather_facets(mesh_, source_markers, "Eikonal source");
  source_tree_ = FacetTree(source_);
  const int n = mesh_.num_vertices();
  d_.assign(n, infinity);
  fixed_.assign(n, 0);
  mark_band(source_markers);
  std::vector<int> start;
  for (int v = 0; v < n; ++v)
    if (fixed_[v]) start.push_back(v);
  marching_.begin();
  for (rounds_ = 1;; ++rounds_) {
    std::vector<int> lowered;
    marching_.march(d_, fixed_, start, lowered, band_);
    marching_.correct(d_, fixed_, lowered, band_);
    start = exchange_.minimize(d_);
    if (global_sum(static_cast<long long>(start.size()), mesh_.comm) == 0) break;
    if (rounds_ == max_rounds) throw std::logic_error("the Eikonal distance did not settle across the ranks");
  }
  return d_;
}

MinimalDistance EikonalDistance::minimal_distance(const std::vector<int>& source_markers,
                                                  const std::vector<int>& target_markers) {
  distance(source_markers);
  return nearest(target_markers);
}

MinimalDistance EikonalDistance::nearest(const std::vector<int>& target_markers) const {
  const int dim = mesh_.dim;
  MinimalDistance best{infinity, {infinity, infinity, infinity}};
  auto consider = [&](const MinimalDistance& candidate) {
    if (before(candidate, best)) best = candidate;
  };
  long long targets = 0;
  for (int f = 0; f < mesh_.num_facets(); ++f) {
    if (!has(target_markers, mesh_.facet_marker[f])) continue;
    ++targets;
    Facet facet;
    bool near = false;
    for (int i = 0; i < dim; ++i) {
      const int v = mesh_.facets[static_cast<std::size_t>(f) * dim + i];
      facet.vertex[i] = vertex_point(mesh_, v);
      near = near || fixed_[v];
      consider({d_[v], facet.vertex[i]});
    }
    if (!near) continue;
    for (std::size_t s : source_tree_.candidates(facet)) {
      const Closest c = facet_to_facet(dim, source_.facets[s], facet);
      consider({c.distance, c.point});
    }
  }
  if (global_sum(targets, mesh_.comm) == 0)
    throw std::runtime_error("the Eikonal target facet group(s) with marker(s) " + marker_list(target_markers) +
                             " have no facets");
  best = least_over_ranks(best, mesh_.comm);
  if (best.distance > band_) best = {infinity, {infinity, infinity, infinity}};
  return best;
}

MinimalDistance minimal_distance(const Mesh& mesh, const std::vector<int>& source_markers,
                                 const std::vector<int>& target_markers) {
  return EikonalDistance(mesh).minimal_distance(source_markers, target_markers);
}

}  // namespace fsilab::unified
