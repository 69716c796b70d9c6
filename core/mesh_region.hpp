#pragma once
/// Sub-meshes by region: the partitioned fluid and solid solvers each work on the cells of
/// their physical group of the one conforming mesh the unified solver uses.

#include "core/mesh.hpp"

#include <string>
#include <vector>

namespace fsilab {

/// The cells of the named cell groups, with their vertices renumbered compactly and the
/// marked facets that lie on them. `vertex_parent[i]` is the vertex's index in `mesh`, so
/// that data can be moved between the region and the whole (interface transfer).
GlobalMesh restrict_to_regions(const GlobalMesh& mesh, const std::vector<std::string>& regions,
                               std::vector<int>* vertex_parent = nullptr);

}  // namespace fsilab
