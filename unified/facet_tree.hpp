#pragma once
/// The exact distance to a facet set (facet_set.hpp) without trying every facet: a k-d tree
/// (nanoflann) over the facets' centroids. A leaflet of the 3D root has thousands of facets
/// and the Eikonal start asks for the distance of thousands of vertices near it, which by
/// trying every pair costs seconds per step.
///
/// A query first takes the facet of the nearest centroid, whose exact distance D bounds the
/// answer; a facet whose centroid lies further than D + r (r: the largest distance from a
/// centroid to its facet's vertices, plus the query facet's own for a facet query) cannot be
/// nearer. The candidates within that radius are tried in the set's order with the same
/// strict comparison as the brute force, so that the answer, ties included, is the brute
/// force's bit for bit.

#include "unified/facet_set.hpp"

#include <memory>
#include <vector>

namespace fsilab::unified {

class FacetTree {
 public:
  /// Keeps a reference to `set`, which must outlive the tree and not change.
  explicit FacetTree(const FacetSet& set);
  ~FacetTree();
  FacetTree(FacetTree&&) noexcept;
  FacetTree& operator=(FacetTree&&) noexcept;

  /// distance_to(set, p).
  Closest nearest(const Point& p) const;
  /// The set's facets s, in its order, among which the least facet_to_facet(dim, s, f) lies:
  /// the caller picks by its own rule for ties.
  std::vector<std::size_t> candidates(const Facet& f) const;

 private:
  struct Index;
  std::vector<std::size_t> within(const Point& centre, double bound) const;

  const FacetSet* set_;
  double radius_ = 0.0;  ///< the largest centroid-to-vertex distance
  std::unique_ptr<Index> index_;
};

}  // namespace fsilab::unified
