#include "fluid/boundary_conditions.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace fsilab::fluid {

std::vector<int> facet_tags(const Mesh& mesh, const std::vector<std::string>& names) {
  std::vector<int> tags;
  for (const std::string& name : names) tags.push_back(mesh.names.facet_tag(name));
  return tags;
}

VelocityCondition inflow_condition(const Mesh& mesh, const InflowSettings& inflow) {
  const std::vector<int> tags = facet_tags(mesh, inflow.boundaries);
  double range[2] = {std::numeric_limits<double>::max(), std::numeric_limits<double>::max()};  // min y, -max y
  for (int f = 0; f < mesh.num_facets(); ++f) {
    if (std::find(tags.begin(), tags.end(), mesh.facet_marker[f]) == tags.end()) continue;
    for (int i = 0; i < mesh.dim; ++i) {
      const double y = mesh.vertex(mesh.facets[static_cast<std::size_t>(f) * mesh.dim + i])[1];
      range[0] = std::min(range[0], y);
      range[1] = std::min(range[1], -y);
    }
  }
  double global[2];
  MPI_Allreduce(range, global, 2, MPI_DOUBLE, MPI_MIN, mesh.comm);
  const double y0 = global[0], y1 = -global[1];
  if (!(y1 > y0)) throw std::runtime_error("fluid.inflow: the inlet facets have no extent in y");
  const InflowSettings settings = inflow;
  return {tags, [settings, y0, y1](const std::array<double, 3>& x, double t) {
            const double s = (x[1] - y0) / (y1 - y0);
            const double shape = settings.profile == InflowProfile::parabolic ? 6.0 * s * (1.0 - s) : 1.0;
            return std::array<double, 3>{settings.mean_velocity * shape * settings.value(t), 0.0, 0.0};
          }};
}

VelocityCondition no_slip_condition(const Mesh& mesh, const std::vector<std::string>& groups) {
  return {facet_tags(mesh, groups), [](const std::array<double, 3>&, double) { return std::array<double, 3>{0, 0, 0}; }};
}

void add_case_conditions(NavierStokes& ns) {
  const FluidParameters& p = ns.parameters();
  ns.add_velocity_condition(inflow_condition(ns.mesh(), p.inflow));
  ns.add_velocity_condition(no_slip_condition(ns.mesh(), p.no_slip));
  facet_tags(ns.mesh(), p.outflow);  // only checks that the groups exist
}

}  // namespace fsilab::fluid
