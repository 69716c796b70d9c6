#include "unified/fast_marching.hpp"

#include "unified/facet_set.hpp"
#include "unified/simplex_update.hpp"

#include <algorithm>
#include <limits>

namespace fsilab::unified {

namespace {

constexpr double infinity = std::numeric_limits<double>::infinity();

}  // namespace

FastMarching::FastMarching(const Mesh& mesh) : mesh_(mesh), trial_(mesh.num_vertices(), 0) {
  const int n = mesh.num_vertices(), per_cell = mesh.vertices_per_cell();
  cell_offsets_.assign(n + 1, 0);
  for (int c = 0; c < mesh.num_cells(); ++c)
    for (int i = 0; i < per_cell; ++i) ++cell_offsets_[mesh.cell_vertices(c)[i] + 1];
  for (int v = 0; v < n; ++v) cell_offsets_[v + 1] += cell_offsets_[v];
  vertex_cells_.resize(cell_offsets_[n]);
  std::vector<int> next(cell_offsets_.begin(), cell_offsets_.end() - 1);
  for (int c = 0; c < mesh.num_cells(); ++c)
    for (int i = 0; i < per_cell; ++i) vertex_cells_[next[mesh.cell_vertices(c)[i]]++] = c;
}

void FastMarching::march(std::vector<double>& d, const std::vector<char>& fixed, const std::vector<int>& start,
                         std::vector<int>& lowered, double limit) {
  for (int v : start) trial_[v] = 1, heap_.emplace(d[v], v);
  while (!heap_.empty()) {
    const auto [value, a] = heap_.top();
    heap_.pop();
    if (!trial_[a] || value != d[a]) continue;  // accepted already, or a stale entry
    if (value > limit) {  // a and the rest lie beyond: the values come in increasing order
      auto drop = [&](int v) {
        if (!trial_[v]) return;
        trial_[v] = 0;
        if (!fixed[v]) d[v] = infinity;
      };
      drop(a);
      for (; !heap_.empty(); heap_.pop()) drop(heap_.top().second);
      break;
    }
    trial_[a] = 0;
    lowered.push_back(a);
    update_around(a, d, fixed);
  }
}

/// The new tentative values that the accepted vertex a gives the other vertices of its cells.
/// A vertex at or below d_a cannot fall: every update without a was made when its inputs were
/// accepted, and those with a are causal, at least d_a.
void FastMarching::update_around(int a, std::vector<double>& d, const std::vector<char>& fixed) {
  const int per_cell = mesh_.vertices_per_cell();
  for (int j = cell_offsets_[a]; j < cell_offsets_[a + 1]; ++j) {
    const int c = vertex_cells_[j];
    const int* cell = mesh_.cell_vertices(c);
    for (int i = 0; i < per_cell; ++i) {
      const int v = cell[i];
      if (v == a || fixed[v] || d[v] <= d[a]) continue;
      const double t = cell_update(c, v, d, true);
      if (t < d[v]) d[v] = t, trial_[v] = 1, heap_.emplace(t, v);
    }
  }
}

double FastMarching::cell_update(int c, int v, const std::vector<double>& d, bool causal) const {
  const int per_cell = mesh_.vertices_per_cell();
  const int* cell = mesh_.cell_vertices(c);
  int known[3], k = 0;
  for (int l = 0; l < per_cell; ++l) {
    const int w = cell[l];
    if (w != v && d[w] < infinity && !(causal && trial_[w])) known[k++] = w;
  }
  if (k == 0) return infinity;
  // The same inputs in the same order on every partition (by original id, an insertion sort
  // of at most 3), so that the update is the same floating-point function.
  const auto& id = mesh_.vertex_original_id;
  for (int l = 1; l < k; ++l)
    for (int m = l; m > 0 && id[known[m]] < id[known[m - 1]]; --m) std::swap(known[m], known[m - 1]);
  Point y[3];
  double value[3];
  for (int l = 0; l < k; ++l) y[l] = vertex_point(mesh_, known[l]), value[l] = d[known[l]];
  return simplex_update(vertex_point(mesh_, v), k, y, value, causal);
}

void FastMarching::begin() {
  const int per_cell = mesh_.vertices_per_cell();
  std::vector<char>& obtuse = obtuse_;
  obtuse.assign(mesh_.num_vertices(), 0);
  for (int c = 0; c < mesh_.num_cells(); ++c) {
    const int* cell = mesh_.cell_vertices(c);
    for (int i = 0; i < per_cell; ++i) {
      const Point x = vertex_point(mesh_, cell[i]);
      for (int j = 0; j < per_cell; ++j)
        for (int k = j + 1; k < per_cell; ++k) {
          if (j == i || k == i) continue;
          const Point a = vertex_point(mesh_, cell[j]) - x, b = vertex_point(mesh_, cell[k]) - x;
          if (a[0] * b[0] + a[1] * b[1] + a[2] * b[2] < 0) obtuse[cell[i]] = 1;
        }
    }
  }
}

void FastMarching::correct(std::vector<double>& d, const std::vector<char>& fixed, const std::vector<int>& lowered,
                           double limit) {
  std::vector<char> queued(mesh_.num_vertices(), 0);
  std::vector<int> queue;
  auto enqueue_around = [&](int v, bool obtuse_only) {
    for (int j = cell_offsets_[v]; j < cell_offsets_[v + 1]; ++j) {
      const int* cell = mesh_.cell_vertices(vertex_cells_[j]);
      for (int i = 0; i <= mesh_.dim; ++i) {
        const int w = cell[i];
        if (!fixed[w] && !queued[w] && (obtuse_[w] || !obtuse_only)) queue.push_back(w), queued[w] = 1;
      }
    }
  };
  for (int v : lowered) enqueue_around(v, true);
  for (std::size_t next = 0; next < queue.size(); ++next) {
    const int v = queue[next];
    queued[v] = 0;
    double t = d[v];
    for (int j = cell_offsets_[v]; j < cell_offsets_[v + 1]; ++j)
      t = std::min(t, cell_update(vertex_cells_[j], v, d, false));
    if (!(t < d[v]) || t > limit) continue;
    d[v] = t;
    enqueue_around(v, false);
  }
}

}  // namespace fsilab::unified
