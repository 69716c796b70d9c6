#include "unified/starting_configuration.hpp"

#include "core/facet_normal.hpp"
#include "fluid/boundary_conditions.hpp"

#include <fmt/format.h>

#include <mpi.h>

#include <algorithm>
#include <iostream>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace fsilab::unified {

namespace {

/// A leaflet facet's midpoint, unit direction and whether it faces the axis: x, y, tx, ty, inner.
struct FacetLine {
  double x, y, tx, ty, inner;
};

std::vector<FacetLine> gathered_leaflet_facets(const Mesh& mesh, const std::vector<char>& solid_cell,
                                               const std::vector<int>& markers,
                                               const std::array<double, 2>& axis_point) {
  std::vector<double> mine;
  for (int f = 0; f < mesh.num_facets(); ++f) {
    if (std::find(markers.begin(), markers.end(), mesh.facet_marker[f]) == markers.end()) continue;
    const double* a = mesh.vertex(mesh.facets[2 * f]);
    const double* b = mesh.vertex(mesh.facets[2 * f + 1]);
    const double mx = 0.5 * (a[0] + b[0]), my = 0.5 * (a[1] + b[1]), length = mesh.facet_measure(f);
    // The normal out of the leaflet (the facet's cell may be the fluid's); the facet faces the
    // axis when it points there. The tip's facets, across the leaflet, face neither.
    std::array<double, 3> n = outward_area_normal(mesh, f);
    if (!solid_cell[mesh.facet_cell[f]]) n = {-n[0], -n[1], -n[2]};
    if (std::abs(n[1]) < 0.5 * std::hypot(n[0], n[1])) continue;
    const double towards_axis = axis_point[1] - my;
    mine.insert(mine.end(),
                {mx, my, (b[0] - a[0]) / length, (b[1] - a[1]) / length, n[1] * towards_axis > 0 ? 1.0 : 0.0});
  }
  int n = static_cast<int>(mine.size()), size = mesh.size();
  std::vector<int> counts(size), offsets(size, 0);
  MPI_Allgather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, mesh.comm);
  for (int r = 1; r < size; ++r) offsets[r] = offsets[r - 1] + counts[r - 1];
  std::vector<double> all(offsets[size - 1] + counts[size - 1]);
  MPI_Allgatherv(mine.data(), n, MPI_DOUBLE, all.data(), counts.data(), offsets.data(), MPI_DOUBLE, mesh.comm);
  std::vector<FacetLine> lines;
  for (std::size_t i = 0; i + 4 < all.size(); i += 5)
    lines.push_back({all[i], all[i + 1], all[i + 2], all[i + 3], all[i + 4]});
  return lines;
}

}  // namespace

std::vector<Eigen::Matrix3d> leaflet_bending_stress(const Mesh& mesh, const std::vector<char>& solid_cell,
                                                    const std::vector<int>& leaflet_markers,
                                                    const std::array<double, 2>& axis_point, double sigma0) {
  if (mesh.dim != 2) throw std::invalid_argument("valve.start_stress: the bending start is a 2D section's");
  const std::vector<FacetLine> lines = gathered_leaflet_facets(mesh, solid_cell, leaflet_markers, axis_point);
  std::vector<Eigen::Matrix3d> P0(mesh.num_cells(), Eigen::Matrix3d::Zero());
  for (int c = 0; c < mesh.num_cells(); ++c) {
    if (!solid_cell[c]) continue;
    const int* v = mesh.cell_vertices(c);
    double cx = 0.0, cy = 0.0;
    for (int i = 0; i < 3; ++i) cx += mesh.vertex(v[i])[0] / 3.0, cy += mesh.vertex(v[i])[1] / 3.0;
    double nearest[2] = {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
    const FacetLine* nearest_inner = nullptr;
    for (const FacetLine& l : lines) {
      const double d2 = (l.x - cx) * (l.x - cx) + (l.y - cy) * (l.y - cy);
      const int side = l.inner != 0.0 ? 1 : 0;
      if (d2 < nearest[side]) {
        nearest[side] = d2;
        if (side == 1) nearest_inner = &l;
      }
    }
    if (!nearest_inner) continue;
    const double sign = nearest[1] <= nearest[0] ? 1.0 : -1.0;
    Eigen::Vector3d t(nearest_inner->tx, nearest_inner->ty, 0.0);
    P0[c] = sign * sigma0 * t * t.transpose();
  }
  return P0;
}

int bend_to_starting_configuration(Mesh& mesh, const std::vector<char>& solid_cell, fluid::FluidParameters fluid,
                                   const SolidMaterial& solid, const UnifiedSettings& settings,
                                   const std::vector<int>& fixed, const Teuchos::ParameterList& solver,
                                   const std::vector<std::string>& held, const StartingStress& start) {
  fluid.inflow.boundaries.clear();
  UnifiedContinuum uc(mesh, solid_cell, fluid, solid, settings, fixed, solver);
  uc.add_velocity_condition(fluid::no_slip_condition(mesh, held));
  uc.set_prestress(leaflet_bending_stress(mesh, solid_cell, start.leaflets, start.axis_point, start.sigma0));
  const int steps = std::max(1, static_cast<int>(std::lround(start.duration / start.dt)));
  int cut_backs = 0;
  for (int n = 1; n <= steps; ++n) {
    cut_backs += uc.step(n * start.dt, start.dt).cut_backs;
    if (mesh.rank() == 0 && (n % 10 == 0 || n == steps))
      std::cout << fmt::format("  starting configuration: step {} of {} (cut-backs so far {})\n", n, steps, cut_backs)
                << std::flush;
  }
  if (mesh.rank() == 0)
    std::cout << fmt::format(
        "  starting configuration: the leaflets bent by {} Pa at rest for {} s ({} steps), "
        "then reset (min fluid cell quality {:.3f})\n",
        start.sigma0, steps * start.dt, steps, uc.fluid_min_quality());
  return steps;
}

}  // namespace fsilab::unified
