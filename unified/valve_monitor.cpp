#include "unified/valve_monitor.hpp"

#include "core/facet_measures.hpp"
#include "core/valve_phases.hpp"
#include "fluid/boundary_conditions.hpp"
#include "solid/von_mises.hpp"
#include "unified/phase.hpp"
#include "unified/unified_continuum.hpp"

#include <fmt/format.h>
#include <mpi.h>

#include <cmath>

namespace fsilab::unified {

namespace {

using nlohmann::json;

std::vector<int> tags(const Mesh& mesh, const json& names) {
  return fluid::facet_tags(mesh, names.get<std::vector<std::string>>());
}

std::array<double, 3> direction(const json& values) {
  std::array<double, 3> a{0, 0, 0};
  const auto v = values.get<std::vector<double>>();
  for (std::size_t i = 0; i < v.size() && i < 3; ++i) a[i] = v[i];
  return a;
}

/// Eq. (16) of the incompressible neo-Hookean's Cauchy stress mu (B - I) - p I at F: the
/// pressure drops out of the deviator, so the extra stress alone gives it, with B = F F^T of
/// the full 3 x 3 F (plane strain: F_zz = 1, held in the identity outside 2 x 2).
double von_mises(const Eigen::Matrix3d& F, double mu) {
  return solid::von_mises_stress(mu * (F * F.transpose() - Eigen::Matrix3d::Identity()));
}

}  // namespace

ValveMonitor::ValveMonitor(const UnifiedContinuum& uc, const json& valve, const std::vector<std::string>& inlet) {
  const Mesh& mesh = uc.mesh();
  for (const auto& name : valve.at("leaflets").get<std::vector<std::string>>())
    leaflets_.push_back(fluid::facet_tags(mesh, {name}));
  closing_ = tags(mesh, valve.at("closing"));
  inlet_ = fluid::facet_tags(mesh, inlet);
  upstream_ = tags(mesh, valve.at("upstream"));
  downstream_ = tags(mesh, valve.at("downstream"));
  shear_modulus_ = uc.solid_shear_modulus();
  inflow_stop_ = valve.at("inflow_stop");
  free_diastole_ = valve.at("diastole_inlet") == "pressure";
  if (valve.at("contact").get<bool>()) {
    ContactSettings s;
    s.leaflets = leaflets_;
    s.closing = closing_;
    s.threshold = valve.at("contact_threshold");
    if (const double band = valve.at("distance_band"); band > 0.0) s.band = band;
    s.cycle_period = valve.at("cycle");
    s.under = direction(valve.at("under"));
    s.rigid = valve.at("closed_state") == "rigid";
    s.crush_ratio = valve.at("crush_ratio");
    for (int c = 0; c < mesh.num_cells(); ++c) s.solid_cell.push_back(uc.phase(c) == Phase::elastic_solid);
    contact_ = std::make_unique<ValveContact>(mesh, s);
  }
  // A leaflet's surface cells: its solid cells that share a vertex with its facets.
  for (const auto& markers : leaflets_) {
    std::vector<char> facet_cell(mesh.num_cells(), 0);
    for (int f = 0; f < mesh.num_facets(); ++f)
      if (std::find(markers.begin(), markers.end(), mesh.facet_marker[f]) != markers.end())
        facet_cell[mesh.facet_cell[f]] = 1;
    const std::vector<char> on_surface = vertices_of_cells(mesh, facet_cell);
    std::vector<char> cells(mesh.num_cells(), 0);
    for (int c = 0; c < mesh.num_cells(); ++c) {
      if (uc.phase(c) != Phase::elastic_solid) continue;
      const int* v = mesh.cell_vertices(c);
      for (int i = 0; i <= mesh.dim; ++i) cells[c] = cells[c] || on_surface[v[i]];
    }
    leaflet_cells_.push_back(cells);
  }
}

double ValveMonitor::inflow_factor(double t) const {
  if (!contact_ || !contact_->closed()) return 1.0;
  const double s = (t - contact_->closed_at()) / inflow_stop_;
  if (s <= 0.0) return 1.0;
  if (s >= 1.0) return 0.0;
  return 0.5 * (1.0 + std::cos(M_PI * s));
}

bool ValveMonitor::inflow_imposed(double t) const {
  return !(free_diastole_ && contact_ && contact_->closed() && t - contact_->closed_at() > inflow_stop_);
}

double ValveMonitor::von_mises_max(const UnifiedContinuum& uc, const std::vector<char>& cells) const {
  double local = 0.0, global = 0.0;
  const auto& F = uc.deformation_gradients();
  for (std::size_t c = 0; c < cells.size(); ++c)
    if (cells[c]) local = std::max(local, von_mises(F[c], shear_modulus_));
  MPI_Allreduce(&local, &global, 1, MPI_DOUBLE, MPI_MAX, uc.mesh().comm);
  return global;
}

void ValveMonitor::after_step(UnifiedContinuum& uc, double t, StepQuantities& quantities) {
  if (contact_) {
    const ValveContact::Event event = contact_->after_step(uc, t);
    if (event != ValveContact::Event::none) {
      const bool closed = event == ValveContact::Event::closed;
      events_.push_back(
          {{"time", t}, {"event", closed ? "closed" : "released"}, {"d_min", contact_->minimal_distance()}});
      if (uc.mesh().rank() == 0)
        std::cout << fmt::format("  t = {}: valve {} ({} cells under the closing surface), d_min = {:.3e} m\n", t,
                                 closed ? "closed" : "released", contact_->num_closing_cells(),
                                 contact_->minimal_distance());
    }
    if (const long long crushed = contact_->crushed_now(); crushed > 0) {
      events_.push_back({{"time", t}, {"event", "crushed"}, {"cells", crushed}});
      if (uc.mesh().rank() == 0)
        std::cout << fmt::format("  t = {}: {} fluid cells crushed against a leaflet close with the valve\n", t, crushed);
    }
    quantities.push_back({"d_min", contact_->minimal_distance()});
    quantities.push_back({"contact", contact_->closed() ? 1.0 : 0.0});
  }
  const double area = contact_ ? contact_->opening(uc.mesh()) : facet_group_measure(uc.mesh(), closing_);
  quantities.push_back({"opening_area", area});
  times_.push_back(t);
  areas_.push_back(area);
  contacts_.push_back(contact_ && contact_->closed() ? 1 : 0);
  const la::Vector w = uc.ghosted_solution();
  quantities.push_back({"flow_rate", -uc.flow_rate(inlet_)});  // inflow positive
  quantities.push_back({"pressure_drop", facet_mean(uc.space(), w, upstream_, uc.dim()) -
                                             facet_mean(uc.space(), w, downstream_, uc.dim())});
  for (std::size_t i = 0; i < leaflet_cells_.size(); ++i)
    quantities.push_back({fmt::format("von_mises_{}", i + 1), von_mises_max(uc, leaflet_cells_[i])});
}

void ValveMonitor::finish(RunRecord& record) const {
  record.set_quantity("valve_contact", {{"events", events_}});
  if (times_.size() < 2) return;
  record.set_quantity("valve_phases",
                      to_json(detect_valve_phases(times_, areas_, contact_ ? contacts_ : std::vector<int>{})));
}

json ValveMonitor::state() const {
  return {{"contact", contact_ ? contact_->state() : std::vector<double>{}},
          {"events", events_},
          {"time", times_},
          {"area", areas_},
          {"in_contact", contacts_}};
}

void ValveMonitor::restore(UnifiedContinuum& uc, const json& state) {
  events_ = state.at("events");
  times_ = state.at("time").get<std::vector<double>>();
  areas_ = state.at("area").get<std::vector<double>>();
  contacts_ = state.at("in_contact").get<std::vector<int>>();
  if (contact_) contact_->restore(uc, state.at("contact").get<std::vector<double>>());
}

}  // namespace fsilab::unified
