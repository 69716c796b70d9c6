#include "unified/facet_tree.hpp"

#include <nanoflann.hpp>

#include <algorithm>
#include <limits>
#include <utility>

namespace fsilab::unified {

namespace {

Point centroid(int dim, const Facet& f) {
  Point c{0.0, 0.0, 0.0};
  for (int i = 0; i < dim; ++i)
    for (int k = 0; k < 3; ++k) c[k] += f.vertex[i][k] / dim;
  return c;
}

double facet_radius(int dim, const Facet& f, const Point& c) {
  double r = 0.0;
  for (int i = 0; i < dim; ++i) r = std::max(r, norm(f.vertex[i] - c));
  return r;
}

}  // namespace

/// nanoflann's view of the centroids.
struct FacetTree::Index {
  struct Cloud {
    const std::vector<Point>* points;
    std::size_t kdtree_get_point_count() const { return points->size(); }
    double kdtree_get_pt(std::size_t i, std::size_t k) const { return (*points)[i][k]; }
    template <class Box>
    bool kdtree_get_bbox(Box&) const {
      return false;
    }
  };
  using Tree =
      nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, Cloud>, Cloud, 3, std::size_t>;

  // On the heap behind the tree, so that the tree's reference to the points survives a move.
  explicit Index(std::vector<Point> points) : centroids(std::move(points)), cloud{&centroids}, tree(3, cloud) {
    tree.buildIndex();
  }
  std::vector<Point> centroids;
  Cloud cloud;
  Tree tree;
};

FacetTree::FacetTree(const FacetSet& set) : set_(&set) {
  std::vector<Point> centroids;
  centroids.reserve(set.facets.size());
  for (const Facet& f : set.facets) {
    centroids.push_back(centroid(set.dim, f));
    radius_ = std::max(radius_, facet_radius(set.dim, f, centroids.back()));
  }
  if (!centroids.empty()) index_ = std::make_unique<Index>(std::move(centroids));
}

FacetTree::~FacetTree() = default;
FacetTree::FacetTree(FacetTree&&) noexcept = default;
FacetTree& FacetTree::operator=(FacetTree&&) noexcept = default;

/// The facets whose centroid lies within `bound` of `centre`, in the set's order.
std::vector<std::size_t> FacetTree::within(const Point& centre, double bound) const {
  std::vector<std::pair<std::size_t, double>> found;
  // The radius is squared for the L2 metric; a hair more, so that round-off in the tree's
  // sums never drops a facet at exactly the bound.
  const double r2 = bound * bound * (1.0 + 1e-12) + 1e-300;
  index_->tree.radiusSearch(centre.data(), r2, found, nanoflann::SearchParams(32, 0.0f, false));
  std::vector<std::size_t> ids;
  ids.reserve(found.size());
  for (const auto& [id, squared] : found) ids.push_back(id);
  std::sort(ids.begin(), ids.end());
  return ids;
}

Closest FacetTree::nearest(const Point& p) const {
  Closest best{std::numeric_limits<double>::infinity(), {}};
  if (!index_) return best;
  std::size_t first = 0;
  double squared = 0.0;
  index_->tree.knnSearch(p.data(), 1, &first, &squared);
  const double bound = point_to_facet(set_->dim, p, set_->facets[first]).distance + radius_;
  for (std::size_t i : within(p, bound)) {
    const Closest c = point_to_facet(set_->dim, p, set_->facets[i]);
    if (c.distance < best.distance) best = c;
  }
  return best;
}

std::vector<std::size_t> FacetTree::candidates(const Facet& f) const {
  if (!index_) return {};
  const Point c = centroid(set_->dim, f);
  std::size_t first = 0;
  double squared = 0.0;
  index_->tree.knnSearch(c.data(), 1, &first, &squared);
  // |c_f - c_s| <= d(f, s) + r_f + r_s: beyond D + r_f + r_max no facet s can be nearer.
  const double bound =
      facet_to_facet(set_->dim, set_->facets[first], f).distance + facet_radius(set_->dim, f, c) + radius_;
  return within(c, bound);
}

}  // namespace fsilab::unified
