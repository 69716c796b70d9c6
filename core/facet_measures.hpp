#pragma once
/// Measures of facet groups on the current mesh, the same for every strategy: the total
/// measure of a group (2D: its length, 3D: its area) and the mean of one component of a P1
/// field over it. P1 is linear on a flat facet, so each facet's integral is its measure times
/// the mean of its vertex values. Each facet is counted on the one rank that stores it.

#include "core/function_space.hpp"
#include "core/mesh.hpp"

#include <vector>

namespace fsilab {

/// Sum of |f| over the facets with any of `markers` (collective).
double facet_group_measure(const Mesh& mesh, const std::vector<int>& markers);

/// (1/|Gamma|) int_Gamma w_c ds over the facets with any of `markers`, for a P1 space and its
/// ghosted vector `w` (component `component` of each node); 0 on an empty group (collective).
double facet_mean(const FunctionSpace& space, const la::Vector& w, const std::vector<int>& markers, int component);

}  // namespace fsilab
