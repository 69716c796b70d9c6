#pragma once
/// d_min of the paper §3.6: the smallest distance between any two of a valve's leaflets, each a
/// set of facet groups, on the current mesh.

#include "core/mesh.hpp"

#include <vector>

namespace fsilab::unified {

/// min over pairs i != j of the distance from leaflet i to leaflet j (collective).
double leaflets_minimal_distance(const Mesh& mesh, const std::vector<std::vector<int>>& leaflets);

}  // namespace fsilab::unified
