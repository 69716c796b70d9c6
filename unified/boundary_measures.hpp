#pragma once
/// Integrals of the continuum's (u, p) over facet groups on the current mesh: the flow rate
/// int u.n ds (n outward; fluid/facet_integrals.hpp, the fluid solver's definition) and the
/// mean pressure (1/|Gamma|) int p ds. P1 is linear on a flat facet, so each facet's integral
/// is its measure times the mean of its vertex values.

#include "core/assembler.hpp"

#include <vector>

namespace fsilab::unified {

/// Collective.
double facet_flow_rate(const Assembler& assembler, const la::Vector& w_ghosted, const std::vector<int>& markers);
/// Collective.
double facet_mean_pressure(const Assembler& assembler, const la::Vector& w_ghosted, const std::vector<int>& markers);

}  // namespace fsilab::unified
