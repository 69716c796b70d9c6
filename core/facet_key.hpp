#pragma once
/// A facet (a segment in 2D, a triangle in 3D) by its sorted vertex numbers, so that a cell's
/// face and a marked facet with the same vertices in another order compare equal: how the
/// partitioner finds each marked facet's cell and how a region keeps its own facets.

#include <algorithm>
#include <array>
#include <cstddef>

namespace fsilab {

using FacetKey = std::array<int, 3>;  ///< the third entry -1 for a segment

inline FacetKey facet_key(const int* v, int n) {
  if (n == 2) return {std::min(v[0], v[1]), std::max(v[0], v[1]), -1};
  FacetKey k = {v[0], v[1], v[2]};
  std::sort(k.begin(), k.end());
  return k;
}

struct FacetKeyHash {
  std::size_t operator()(const FacetKey& k) const {
    std::size_t h = static_cast<std::size_t>(k[0]);
    h = h * 1000003u ^ static_cast<std::size_t>(k[1]);
    h = h * 1000003u ^ static_cast<std::size_t>(k[2]);
    return h;
  }
};

}  // namespace fsilab
