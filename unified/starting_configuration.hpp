#pragma once
/// A valve's starting configuration (the valve paper §4.1.3): the leaflets are built fully
/// open, and a stress acting at rest bends them inwards before the heart cycle begins; then
/// the stress is reset — the bent leaflets become the stress-free reference — so that the
/// cycle starts from leaflets that the flow can open and close without first removing their
/// excess material.
///
/// In a 2D section a stress constant along the leaflet only shortens it; what bends it is a
/// stress along the leaflet of one sign in its half towards the axis and the other in the
/// outer half: sigma_0 t (x) t, tension inside and compression outside, a pure bending moment
/// sigma_0 t_l^2 / 4 per unit depth that curls the free edge towards the axis. It acts as a
/// first Piola–Kirchhoff stress on the reference cells, the fluid at rest around them (no
/// inflow, the inlet held), for the stated duration.

#include "core/mesh.hpp"
#include "unified/unified_continuum.hpp"

#include <Eigen/Dense>
#include <Teuchos_ParameterList.hpp>

#include <array>
#include <vector>

namespace fsilab::unified {

/// sigma_0 (+-) t (x) t per local cell: for a solid cell, the sign is + when its centroid is
/// nearer to a leaflet facet facing the axis (its outward normal towards `axis_point`, the
/// axis running along x) than to one facing away, t that facet's direction; fluid cells get
/// zero. 2D (collective).
std::vector<Eigen::Matrix3d> leaflet_bending_stress(const Mesh& mesh, const std::vector<char>& solid_cell,
                                                    const std::vector<int>& leaflet_markers,
                                                    const std::array<double, 2>& axis_point, double sigma0);

/// The start at rest: a continuum on `mesh` with the case's materials, the fluid at rest
/// (`held`: the walls, the clamped roots and the inlet, u = 0; no inflow), the bending stress
/// of `leaflets` acting, marched with step dt for `duration`. The mesh ends in the starting
/// configuration, which the caller's continuum takes as its stress-free reference. Returns
/// the steps taken; throws Diverged as a step does (collective).
struct StartingStress {
  std::vector<int> leaflets;
  std::array<double, 2> axis_point{0.0, 0.0};
  double sigma0 = 0.0, duration = 0.0, dt = 0.0;
};
int bend_to_starting_configuration(Mesh& mesh, const std::vector<char>& solid_cell, fluid::FluidParameters fluid,
                                   const SolidMaterial& solid, const UnifiedSettings& settings,
                                   const std::vector<int>& fixed, const Teuchos::ParameterList& solver,
                                   const std::vector<std::string>& held, const StartingStress& start);

}  // namespace fsilab::unified
