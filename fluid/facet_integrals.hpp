#pragma once
/// The two facet integrals of a (u, p) P1 field that a pressure-driven boundary needs, on the
/// current mesh (n its outward normal): the traction term -int p n.v ds and the flow rate
/// int u.n ds. Shared by the fluid solver and the unified continuum, so that an outlet
/// pressure and the flow rate it reads are one definition under every strategy.

#include "core/assembler.hpp"
#include "core/mesh.hpp"

#include <vector>

namespace fsilab::fluid {

/// Adds -p int n.v ds over the facets of `markers` to the velocity rows of `b` (the assembly's
/// local values, owned and shared; (u, p) interleaved per node).
void add_pressure_traction(const Mesh& mesh, const Assembler& assembler, const std::vector<int>& markers, double p,
                           double* b);

/// int u.n ds over the boundary facet f, from the (u, p) values `u` indexed by `dofs`, the
/// dofs of the facet's cell (per unit depth in 2D).
double facet_flow_rate(const Mesh& mesh, int f, const int* dofs, const double* u);

/// This rank's part of int u.n ds over the facets of `markers`, from the ghosted (u, p) values
/// (per unit depth in 2D); the sum over the ranks is the flow rate.
double local_flow_rate(const Mesh& mesh, const Assembler& assembler, const double* u_ghosted,
                       const std::vector<int>& markers);

}  // namespace fsilab::fluid
