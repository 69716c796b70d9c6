#pragma once
/// The phase of each cell of the unified continuum (DESIGN §3.4): which cell kernel
/// (phase_kernel.hpp) assembles it and whether it carries a solid stress state. The phase
/// function theta of the paper is 1 in fluid cells and 0 in solid ones.

#include "core/mesh.hpp"

#include <vector>

namespace fsilab::unified {

/// One value per kernel: a new phase is a new value and a new kernel. contact_closed: fluid
/// cells under a valve's closing surface, solid while the leaflets are in contact (paper §3.6,
/// contact.hpp).
enum class Phase : char { fluid = 0, elastic_solid = 1, contact_closed = 2 };
inline constexpr int num_phases = 3;

inline double theta(Phase p) { return p == Phase::fluid ? 1.0 : 0.0; }
inline bool is_solid(Phase p) { return p != Phase::fluid; }

/// The phases of the cells from the per-cell solid flag (1: solid).
std::vector<Phase> phases_of(const std::vector<char>& solid_cell);

/// Per local vertex: does any cell with `marked[c]` touch it, on any rank? A rank holds only
/// some of a vertex's cells, so the marks are summed into the owners and sent back (collective).
std::vector<char> vertices_of_cells(const Mesh& mesh, const std::vector<char>& marked);

/// The per-cell flag of the cells with (or without) a solid phase.
std::vector<char> solid_cells(const std::vector<Phase>& phase, bool solid = true);

}  // namespace fsilab::unified
