#pragma once
/// The velocity conditions of a case from its facet groups: the benchmark inflow (parabolic
/// or plug, with a time waveform) and no-slip walls.

#include "fluid/navier_stokes.hpp"

namespace fsilab::fluid {

/// Facet tags of named groups; throws naming the unknown group and the known ones.
std::vector<int> facet_tags(const Mesh& mesh, const std::vector<std::string>& names);

/// u = profile(x) waveform(t) e_x on the inlet. The parabola spans the inlet's extent in y,
/// measured from its facets (collective), so the case need not repeat the channel height.
VelocityCondition inflow_condition(const Mesh& mesh, const InflowSettings& inflow);

/// u = 0 on the given groups.
VelocityCondition no_slip_condition(const Mesh& mesh, const std::vector<std::string>& groups);

/// The conditions of FluidParameters (inflow, then no-slip, which wins at shared corners).
void add_case_conditions(NavierStokes& ns);

}  // namespace fsilab::fluid
