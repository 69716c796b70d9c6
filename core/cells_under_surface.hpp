#pragma once
/// The cells directly attached to one side of a surface (a facet group, possibly embedded in
/// the mesh): those with a vertex on it whose centroid lies on the side that `under` points
/// to. A cell counts as attached when it has a vertex on the surface, not only a facet: a
/// valve's closing surface (paper §3.6) closes every cell that touches it on one side, so that
/// no open cell bridges the surface at a single vertex. Physics-free: the unified contact and
/// the partitioned closure both take their closing cells from here.

#include "core/mesh.hpp"

#include <array>
#include <set>
#include <vector>

namespace fsilab {

/// The union over the ranks of each rank's `mine`, vertex global numbers (collective).
std::set<GlobalIndex> union_over_ranks(const Mesh& mesh, const std::vector<GlobalIndex>& mine);

/// The global numbers of the vertices of the facets with any of `markers`, from every rank
/// (collective).
std::set<GlobalIndex> facet_group_vertices(const Mesh& mesh, const std::vector<int>& markers);

/// This rank's cells attached under the facets with any of `markers` (their vertices from
/// every rank: a facet is stored with one of its cells, and the cell under it may lie on
/// another rank), skipping the cells where `skip` is set (empty: none). Collective.
std::vector<int> cells_under_surface(const Mesh& mesh, const std::vector<int>& markers,
                                     const std::array<double, 3>& under, const std::vector<char>& skip = {});

}  // namespace fsilab
