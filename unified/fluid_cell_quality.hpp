#pragma once
/// The quality of the unified continuum's fluid cells (fluid/mesh_quality.hpp's Q per cell):
/// what the quality smoother is triggered by, what each step reports, and where to look when
/// the mesh inverts.

#include "core/mesh.hpp"
#include "unified/phase.hpp"

#include <string>
#include <vector>

namespace fsilab::unified {

/// Minimum quality of the fluid cells, 1 with none (collective).
double fluid_min_quality(const Mesh& mesh, const std::vector<Phase>& phase);
/// Where the worst fluid cell is and how many of its vertices move with the solid
/// (`solid_vertex` per local vertex), for the message of a run that stops on an inverted mesh
/// (collective).
std::string worst_fluid_cell(const Mesh& mesh, const std::vector<Phase>& phase, const std::vector<char>& solid_vertex);

}  // namespace fsilab::unified
