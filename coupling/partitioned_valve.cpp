#include "coupling/partitioned_valve.hpp"

#include "core/cells_under_surface.hpp"
#include "core/facet_measures.hpp"
#include "core/point_set_distance.hpp"
#include "fluid/boundary_conditions.hpp"

#include <fmt/format.h>
#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <iostream>

namespace fsilab::coupling {

namespace {

using nlohmann::json;

std::array<double, 3> direction(const json& values) {
  std::array<double, 3> a{0, 0, 0};
  const auto v = values.get<std::vector<double>>();
  for (std::size_t i = 0; i < v.size() && i < 3; ++i) a[i] = v[i];
  return a;
}

/// The local vertices (owned and ghost) whose global numbers are in `gids`.
std::vector<int> local_vertices(const Mesh& mesh, const std::set<GlobalIndex>& gids) {
  std::vector<int> v;
  for (int i = 0; i < mesh.num_vertices(); ++i)
    if (gids.count(mesh.vertex_gid[static_cast<std::size_t>(i)])) v.push_back(i);
  return v;
}

/// Per local cell, whether it has a vertex among `vertices` (sorted).
std::vector<char> cells_touching(const Mesh& mesh, const std::vector<int>& vertices) {
  std::vector<char> touching(static_cast<std::size_t>(mesh.num_cells()), 0);
  for (int c = 0; c < mesh.num_cells(); ++c) {
    const int* v = mesh.cell_vertices(c);
    for (int i = 0; i <= mesh.dim; ++i)
      touching[static_cast<std::size_t>(c)] |= std::binary_search(vertices.begin(), vertices.end(), v[i]);
  }
  return touching;
}

}  // namespace

PartitionedValve::PartitionedValve(PartitionedProblem& p, const json& valve, const std::vector<std::string>& inlet)
    : problem_(&p),
      solid_ghosted_(p.solid_operator->space().overlap_map()),
      fluid_ghosted_(p.fluid->space().overlap_map()) {
  const Mesh& fluid = p.fluid_mesh;
  const Mesh& solid = p.solid_mesh;
  for (const auto& name : valve.at("leaflets").get<std::vector<std::string>>()) {
    leaflet_vertices_.push_back(local_vertices(solid, facet_group_vertices(solid, fluid::facet_tags(solid, {name}))));
    leaflet_cells_.push_back(cells_touching(solid, leaflet_vertices_.back()));
  }
  closing_ = fluid::facet_tags(fluid, valve.at("closing").get<std::vector<std::string>>());
  inlet_ = fluid::facet_tags(fluid, inlet);
  upstream_ = fluid::facet_tags(fluid, valve.at("upstream").get<std::vector<std::string>>());
  downstream_ = fluid::facet_tags(fluid, valve.at("downstream").get<std::vector<std::string>>());
  contact_ = valve.at("contact");
  threshold_ = valve.at("contact_threshold");
  cycle_ = valve.at("cycle");

  plug_cells_ = cells_under_surface(fluid, closing_, direction(valve.at("under")));
  std::vector<GlobalIndex> mine;
  for (int c : plug_cells_)
    for (int i = 0; i <= fluid.dim; ++i) mine.push_back(fluid.vertex_gid[fluid.cell_vertices(c)[i]]);
  plug_vertices_ = local_vertices(fluid, union_over_ranks(fluid, mine));
  held_nodes_ = p.interface->solid_nodes_at(plug_vertices_);
  const long long n = static_cast<long long>(plug_cells_.size());
  MPI_Allreduce(&n, &num_plug_cells_, 1, MPI_LONG_LONG, MPI_SUM, fluid.comm);
  if (valve.at("start_stress").get<double>() > 0.0 && fluid.rank() == 0)
    std::cout << "  valve.start_stress: the starting configuration is the unified solver's (a stress state of its "
                 "solid cells); the partitioned run starts from the leaflets as built\n";
  if (contact_ && num_plug_cells_ == 0)
    throw std::runtime_error("valve.closing: no fluid cell lies under the closing surface (valve.under)");
}

double PartitionedValve::leaflets_distance() {
  PartitionedProblem& p = *problem_;
  const FunctionSpace& S = p.solid_operator->space();
  S.to_ghosted(p.solid->displacement(), solid_ghosted_);
  auto u = solid_ghosted_.getData(0);
  const int d = p.solid_mesh.dim;
  std::vector<std::vector<double>> points;
  for (const auto& vertices : leaflet_vertices_) {
    std::vector<double> x;
    for (int v : vertices) {
      const int node = S.vertex_node(v);
      for (int a = 0; a < d; ++a) x.push_back(p.solid_mesh.vertex(v)[a] + u[static_cast<std::size_t>(node) * d + a]);
    }
    points.push_back(std::move(x));
  }
  double d_min = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < points.size(); ++i)
    for (std::size_t j = i + 1; j < points.size(); ++j)
      d_min = std::min(d_min, point_sets_distance(p.solid_mesh.comm, points[i], points[j], d));
  return d_min;
}

double PartitionedValve::von_mises_max(const std::vector<double>& tau, const std::vector<char>& cells) const {
  double local = 0.0, global = 0.0;
  for (std::size_t c = 0; c < cells.size(); ++c)
    if (cells[c]) local = std::max(local, tau[c]);
  MPI_Allreduce(&local, &global, 1, MPI_DOUBLE, MPI_MAX, problem_->solid_mesh.comm);
  return global;
}

void PartitionedValve::hold(bool closed) {
  closed_ = closed;
  problem_->flow->hold_at_rest(closed ? plug_vertices_ : std::vector<int>{});
  problem_->structure->hold_nodes(closed ? held_nodes_ : std::vector<int>{});
}

void PartitionedValve::after_step(double t, StepQuantities& quantities) {
  PartitionedProblem& p = *problem_;
  d_min_ = leaflets_distance();
  if (contact_) {
    const long cycle = cycle_ > 0.0 ? static_cast<long>(std::floor(t / cycle_ + 1e-9)) : 0;
    std::string event;
    if (closed_ && cycle_ > 0.0 && cycle > closed_cycle_) {
      hold(false);
      armed_ = false;  // the leaflets still touch: the valve must open before it closes again
      event = "released";
    } else {
      if (!closed_ && !armed_ && d_min_ > 2.0 * threshold_) armed_ = true;
      if (!closed_ && armed_ && d_min_ < threshold_) {
        hold(true);
        closed_cycle_ = cycle;
        event = "closed";
      }
    }
    if (!event.empty()) {
      events_.push_back({{"time", t}, {"event", event}, {"d_min", d_min_}});
      if (p.fluid_mesh.rank() == 0)
        std::cout << fmt::format(
            "  t = {}: valve {} ({} fluid cells held under the closing surface), d_min = {:.3e} m\n", t, event,
            num_plug_cells_, d_min_);
    }
  }
  quantities.push_back({"d_min", d_min_});
  quantities.push_back({"contact", closed_ ? 1.0 : 0.0});
  const double opening = facet_group_measure(p.fluid_mesh, closing_);
  quantities.push_back({"opening_area", closed_ ? 0.0 : opening});
  quantities.push_back({"flow_rate", -p.fluid->flow_rate(inlet_)});  // inflow positive
  p.fluid->space().to_ghosted(p.fluid->solution(), fluid_ghosted_);
  const int pressure = p.fluid_mesh.dim;
  quantities.push_back({"pressure_drop", facet_mean(p.fluid->space(), fluid_ghosted_, upstream_, pressure) -
                                             facet_mean(p.fluid->space(), fluid_ghosted_, downstream_, pressure)});
  const std::vector<double> tau = p.solid_operator->cell_von_mises(p.solid->displacement());
  for (std::size_t k = 0; k < leaflet_cells_.size(); ++k)
    quantities.push_back({fmt::format("von_mises_{}", k + 1), von_mises_max(tau, leaflet_cells_[k])});
}

json PartitionedValve::state() const {
  return {{"closed", closed_}, {"armed", armed_}, {"closed_cycle", closed_cycle_}, {"events", events_}};
}

void PartitionedValve::restore(const json& state) {
  armed_ = state.at("armed");
  closed_cycle_ = state.at("closed_cycle");
  events_ = state.at("events");
  hold(state.at("closed").get<bool>());
}

}  // namespace fsilab::coupling
