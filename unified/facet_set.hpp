#pragma once
/// A surface of the current mesh as every rank sees it: the facets of some facet groups,
/// gathered from all ranks in the current coordinates, for exact distances to it. A valve's
/// leaflet surface has a few hundred facets, so each rank holding the whole surface is cheap
/// and makes the distance near it the same on any rank count.

#include "core/mesh.hpp"
#include "unified/facet_distance.hpp"

#include <string>
#include <vector>

namespace fsilab::unified {

struct FacetSet {
  int dim = 2;
  /// In an order independent of the rank count (by their vertices' original ids), so that
  /// ties between equally near facets resolve alike on any rank count.
  std::vector<Facet> facets;
};

/// A vertex's current position (z = 0 in 2D).
Point vertex_point(const Mesh& mesh, int v);

/// Collective: the facets whose marker is one of `markers`, from every rank. Throws on every
/// rank when the groups have no facet at all, naming the markers and what they were for
/// (`role`, e.g. "Eikonal source").
FacetSet gather_facets(const Mesh& mesh, const std::vector<int>& markers, const std::string& role);

/// "3, 4": markers for messages.
std::string marker_list(const std::vector<int>& markers);

/// Distance from p to the set and its nearest point on the set, by trying every facet.
Closest distance_to(const FacetSet& set, const Point& p);

/// Distance between two facet sets, by trying every pair, and where it is attained on `b`
/// (the brute-force answer that the Eikonal minimal distance is checked against).
Closest distance_between(const FacetSet& a, const FacetSet& b);

}  // namespace fsilab::unified
