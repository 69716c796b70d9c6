#pragma once
/// The distance to a surface of the current mesh, from the Eikonal equation |grad d| = 1 with
/// d = 0 on the surface, and the minimal distance between two surfaces: the contact detection
/// of the paper's §3.6 ("Collision is detected by solving an Eikonal equation for the distance
/// between two solid surfaces"). Surfaces are facet groups (markers), in the current, moved
/// coordinates `mesh.x`; triangles in 2D, tetrahedra in 3D.
///
/// Method: the fast marching method on the simplicial mesh.
/// * Start: the source facets' vertices get 0, and every vertex of the cells within
///   `exact_layers` cell layers of the source (cells with a source vertex, then cells with a
///   vertex of those, ...) gets its exact Euclidean distance to the source facets, which are
///   gathered on every rank. These values are fixed: a gap of a few cells between two leaflet
///   tips is measured exactly, not with the march's O(h) error.
/// * March (fast_marching.hpp): a binary heap of trial vertices by tentative value; the least
///   is accepted, and each cell around it updates its other vertices from the cell's accepted
///   vertices (simplex_update.hpp: the planar front over the triangle or the tetrahedron's
///   face where it is upwind and causal, else the faces' and edges' updates); then a worklist
///   corrects the vertices at obtuse corners with the non-causal updates the march cannot use.
///   The result solves the local Hopf–Lax scheme "d_v is its fixed start value or the least
///   update over the cells around v", which is exact for plane fronts and first order.
/// * Ranks: each rank marches over its own cells, ghost vertices included; then every vertex
///   takes the least value over the ranks that hold it (vertex_exchange.hpp), and each rank
///   marches again from its vertices whose value fell. The rounds end by an agreed global
///   test: the MPI_Allreduce'd number of vertices whose value fell in the exchange is 0.
///   The equations are then those of one rank, and the local update sorts its inputs by
///   original id so that it is the same floating-point function on every rank: the result
///   is the one-rank result to round-off. (Bit for bit but for ties: where a plane front runs
///   parallel to an edge, its two vertices have one value and the heap's order between them,
///   which differs by partition, moves the last bits downstream, 1e-14 measured.)
///   The rounds grow where a part boundary runs along the characteristics (20 on 2 ranks for a
///   circle cut through its centre), each a march from the changed vertices and an exchange.
///
/// Cost: O(n log n) for n vertices per rank and round (a few rounds on a few ranks), plus the
/// exact start, (vertices near the source) x (source facets).
///
/// A band: contact needs d only up to a few thresholds, so the march may stop at a distance
/// `band`; d is infinite beyond it, and so is a d_min that lies beyond. In 3D the rounds on
/// several ranks grow with how far the front runs along the parts' boundary, and each round
/// waits on every rank: over the whole root that is tens of rounds per march, within a band of
/// a few cells a few.

#include "core/mesh.hpp"
#include "unified/facet_set.hpp"
#include "unified/facet_tree.hpp"
#include "unified/fast_marching.hpp"
#include "unified/vertex_exchange.hpp"

#include <limits>
#include <vector>

namespace fsilab::unified {

/// The least distance from a source surface over a target surface's vertices and facets.
struct MinimalDistance {
  double distance = 0.0;  ///< d_min; infinity where the target is out of the source's reach
  Point point{};          ///< where it is attained, on the target surface
};

class EikonalDistance {
 public:
  /// Collective. Keeps a reference to `mesh`, whose coordinates may move between calls (its
  /// topology may not). `band`: how far from the source d is computed (infinity: everywhere).
  explicit EikonalDistance(const Mesh& mesh, int exact_layers = 1,
                           double band = std::numeric_limits<double>::infinity());
  EikonalDistance(const EikonalDistance&) = delete;  // its tree refers to its own source
  EikonalDistance& operator=(const EikonalDistance&) = delete;

  /// Collective: d at every local vertex (owned and ghost) from the facets with the source
  /// markers. Throws on every rank when those groups have no facet.
  const std::vector<double>& distance(const std::vector<int>& source_markers);

  /// Collective: d_min from the source to the target facets, the same on every rank. It is
  /// the least d over the target facets' vertices, and where a target facet has a vertex in
  /// the exactly started band, its exact distance to the source facets (the closest point
  /// may lie inside the facet). Ties resolve to the lexicographically least point.
  MinimalDistance minimal_distance(const std::vector<int>& source_markers, const std::vector<int>& target_markers);
  /// Collective: the same from the last distance()'s source, without marching again.
  MinimalDistance nearest(const std::vector<int>& target_markers) const;

  /// The marching rounds of the last distance() (1 on one rank).
  int rounds() const { return rounds_; }
  /// Whether a vertex got its exact distance at the start of the last distance().
  bool exact(int v) const { return fixed_[v] != 0; }

 private:
  void mark_band(const std::vector<int>& source_markers);

  const Mesh& mesh_;
  int exact_layers_;
  double band_;
  VertexMinExchange exchange_;
  FastMarching marching_;
  FacetSet source_;  ///< of the last distance()
  FacetTree source_tree_{source_};
  std::vector<double> d_;
  std::vector<char> fixed_;
  int rounds_ = 0;
};

/// Collective, one-off: d_min between two facet groups of the current mesh.
MinimalDistance minimal_distance(const Mesh& mesh, const std::vector<int>& source_markers,
                                 const std::vector<int>& target_markers);

}  // namespace fsilab::unified
