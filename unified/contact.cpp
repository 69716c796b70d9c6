#include "unified/contact.hpp"

#include "unified/unified_continuum.hpp"

#include "core/cells_under_surface.hpp"
#include "core/facet_measures.hpp"

#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace fsilab::unified {

ValveContact::ValveContact(const Mesh& mesh, ContactSettings settings)
    : mesh_(&mesh), settings_(std::move(settings)), eikonal_(mesh, settings_.exact_layers, settings_.band) {
  if (settings_.leaflets.size() < 2) throw std::invalid_argument("contact: needs at least two leaflets");
  if (!(settings_.threshold > 0.0)) throw std::invalid_argument("contact: the threshold must be positive");
  cells_ = cells_under_surface(mesh, settings_.closing, settings_.under, settings_.solid_cell);
  long long local = static_cast<long long>(cells_.size());
  MPI_Allreduce(&local, &num_cells_, 1, MPI_LONG_LONG, MPI_SUM, mesh.comm);
  if (num_cells_ == 0) throw std::invalid_argument("contact: no cell lies under the closing surface");
  if (!(settings_.crush_ratio >= 0.0 && settings_.crush_ratio < 1.0))
    throw std::invalid_argument("contact: the crush ratio must lie in [0, 1)");
  if (settings_.crush_ratio > 0.0) {  // only the crush rule needs them
    for (int c = 0; c < mesh.num_cells(); ++c) built_volume_.push_back(mesh.cell_volume(c));
    leaflet_vertex_ = vertices_of_cells(mesh, settings_.solid_cell);
  }
}

ValveContact::Event ValveContact::after_step(UnifiedContinuum& uc, double t) {
  crushed_now_ = 0;
  d_min_ = std::numeric_limits<double>::infinity();
  // One march per leaflet but the last, measured against every later one.
  for (std::size_t i = 0; i + 1 < settings_.leaflets.size(); ++i) {
    eikonal_.distance(settings_.leaflets[i]);
    for (std::size_t j = i + 1; j < settings_.leaflets.size(); ++j)
      d_min_ = std::min(d_min_, eikonal_.nearest(settings_.leaflets[j]).distance);
  }
  const double T = settings_.cycle_period;
  const long cycle = T > 0.0 ? static_cast<long>(std::floor(t / T + 1e-9)) : 0;
  if (closed_ && T > 0.0 && cycle > closed_cycle_) {
    uc.switch_phase(closed_cells_, Phase::fluid);
    closed_cells_.clear();
    closed_ = false;
    hold(uc);
    armed_ = false;
    return Event::released;
  }
  if (closed_ && settings_.crush_ratio > 0.0) close_crushed(uc);
  if (!closed_ && !armed_ && d_min_ > 2.0 * settings_.threshold) armed_ = true;
  if (!closed_ && armed_ && d_min_ < settings_.threshold) {
    closed_cells_ = cells_;
    const std::vector<int> enclosed = enclosed_fluid_cells(uc);
    closed_cells_.insert(closed_cells_.end(), enclosed.begin(), enclosed.end());
    uc.switch_phase(closed_cells_, Phase::contact_closed);  // one switch: the mesh motion is rebuilt once
    closed_ = true;
    closed_cycle_ = cycle;
    closed_at_ = t;
    hold(uc);
    return Event::closed;
  }
  return Event::none;
}

double ValveContact::opening(const Mesh& mesh) const {
  const double measure = facet_group_measure(mesh, settings_.closing);
  return closed_ ? 0.0 : measure;
}

std::vector<double> ValveContact::state() const {
  return {closed_ ? 1.0 : 0.0, armed_ ? 1.0 : 0.0, static_cast<double>(closed_cycle_), closed_at_};
}

std::vector<int> ValveContact::enclosed_fluid_cells(const UnifiedContinuum& uc) const {
  std::vector<char> solid(mesh_->num_cells(), 0);  // as it will be: the solid and the cells under the surface
  for (int c = 0; c < mesh_->num_cells(); ++c) solid[c] = is_solid(uc.phase(c));
  for (int c : cells_) solid[c] = 1;
  const std::vector<char> solid_vertex = vertices_of_cells(*mesh_, solid);
  std::vector<int> enclosed;
  for (int c = 0; c < mesh_->num_cells(); ++c) {
    if (solid[c]) continue;
    const int* v = mesh_->cell_vertices(c);
    bool all = true;
    for (int i = 0; i <= mesh_->dim; ++i) all = all && solid_vertex[v[i]];
    if (all) enclosed.push_back(c);
  }
  return enclosed;
}

std::vector<int> ValveContact::crushed_fluid_cells(const UnifiedContinuum& uc) const {
  std::vector<int> crushed;
  for (int c = 0; c < mesh_->num_cells(); ++c) {
    if (uc.phase(c) != Phase::fluid) continue;
    const int* v = mesh_->cell_vertices(c);
    bool touches = false;
    for (int i = 0; i <= mesh_->dim; ++i) touches = touches || leaflet_vertex_[v[i]];
    if (touches && mesh_->cell_volume(c) < settings_.crush_ratio * built_volume_[c]) crushed.push_back(c);
  }
  return crushed;
}

void ValveContact::close_crushed(UnifiedContinuum& uc) {
  const std::vector<int> crushed = crushed_fluid_cells(uc);
  long long local = static_cast<long long>(crushed.size());
  MPI_Allreduce(&local, &crushed_now_, 1, MPI_LONG_LONG, MPI_SUM, mesh_->comm);
  if (crushed_now_ == 0) return;
  uc.switch_phase(crushed, Phase::contact_closed);
  closed_cells_.insert(closed_cells_.end(), crushed.begin(), crushed.end());
  hold(uc);
}

void ValveContact::hold(UnifiedContinuum& uc) const {
  uc.hold_velocity("contact",
                   closed_ && settings_.rigid ? uc.velocity_dofs_of_cells(closed_cells_) : std::vector<int>{});
}

void ValveContact::restore(UnifiedContinuum& uc, const std::vector<double>& state) {
  if (state.size() != 4) throw std::invalid_argument("contact: a checkpoint's contact state has 4 entries");
  closed_ = state[0] != 0.0;
  armed_ = state[1] != 0.0;
  closed_cycle_ = static_cast<long>(state[2]);
  closed_at_ = state[3];
  closed_cells_.clear();  // the checkpoint's phases say which cells this closure took
  for (int c = 0; c < mesh_->num_cells(); ++c)
    if (uc.phase(c) == Phase::contact_closed) closed_cells_.push_back(c);
  hold(uc);
}

}  // namespace fsilab::unified
