#pragma once
/// The outward normal of a boundary facet, for fluxes and boundary loads.

#include "core/mesh.hpp"

#include <array>

namespace fsilab {

/// The normal of facet f scaled by its measure (length in 2D, area in 3D), from the current
/// coordinates, pointing out of the facet's cell: away from the cell's vertex opposite f.
/// Component 2 is 0 in 2D.
std::array<double, 3> outward_area_normal(const Mesh& mesh, int f);

}  // namespace fsilab
