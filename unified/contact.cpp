#include "unified/contact.hpp"

#include "unified/unified_continuum.hpp"

#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <stdexcept>

namespace fsilab::unified {

namespace {

using Key = std::array<long long, 3>;

Key facet_key(const Mesh& mesh, const int* local_vertices) {
  Key key{-1, -1, -1};
  for (int i = 0; i < mesh.dim && i < 3; ++i) key[i] = mesh.vertex_gid[local_vertices[i]];
  std::sort(key.begin(), key.end());  // in 2D the unused -1 sorts first
  return key;
}

/// The closing facets of every rank, by their vertices' global numbers: a facet is stored with
/// one of its two cells, and the cell under it may be on another rank.
std::set<Key> all_closing_facets(const Mesh& mesh, const std::vector<int>& closing) {
  std::vector<long long> mine;
  for (int f = 0; f < mesh.num_facets(); ++f)
    if (std::find(closing.begin(), closing.end(), mesh.facet_marker[f]) != closing.end()) {
      const Key key = facet_key(mesh, &mesh.facets[static_cast<std::size_t>(f) * mesh.dim]);
      mine.insert(mine.end(), key.begin(), key.end());
    }
  int n = static_cast<int>(mine.size()), size = mesh.size();
  std::vector<int> counts(size), offsets(size, 0);
  MPI_Allgather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, mesh.comm);
  for (int r = 1; r < size; ++r) offsets[r] = offsets[r - 1] + counts[r - 1];
  std::vector<long long> all(offsets[size - 1] + counts[size - 1]);
  MPI_Allgatherv(mine.data(), n, MPI_LONG_LONG, all.data(), counts.data(), offsets.data(), MPI_LONG_LONG, mesh.comm);
  std::set<Key> keys;
  for (std::size_t i = 0; i + 2 < all.size(); i += 3) keys.insert({all[i], all[i + 1], all[i + 2]});
  return keys;
}

}  // namespace

double facet_group_measure(const Mesh& mesh, const std::vector<int>& markers) {
  double local = 0.0, global = 0.0;
  for (int f = 0; f < mesh.num_facets(); ++f)
    if (std::find(markers.begin(), markers.end(), mesh.facet_marker[f]) != markers.end())
      local += mesh.facet_measure(f);
  MPI_Allreduce(&local, &global, 1, MPI_DOUBLE, MPI_SUM, mesh.comm);
  return global;
}

ValveContact::ValveContact(const Mesh& mesh, ContactSettings settings)
    : mesh_(&mesh), settings_(std::move(settings)), eikonal_(mesh, settings_.exact_layers) {
  if (settings_.leaflets.size() < 2) throw std::invalid_argument("contact: needs at least two leaflets");
  if (!(settings_.threshold > 0.0)) throw std::invalid_argument("contact: the threshold must be positive");
  std::set<long long> on_surface;  // the closing surface's vertices, by global number
  for (const Key& key : all_closing_facets(mesh, settings_.closing))
    for (long long gid : key)
      if (gid >= 0) on_surface.insert(gid);
  const int d = mesh.dim, nv = d + 1;
  for (int c = 0; c < mesh.num_cells(); ++c) {
    if (settings_.solid_cell[c]) continue;
    const int* v = mesh.cell_vertices(c);
    int touching = -1;
    for (int i = 0; i < nv && touching < 0; ++i)
      if (on_surface.count(mesh.vertex_gid[v[i]])) touching = v[i];
    if (touching < 0) continue;
    // Under the surface: the centroid lies on the side `under` points to.
    double side = 0.0;
    for (int a = 0; a < d; ++a) {
      double centroid = 0.0;
      for (int i = 0; i < nv; ++i) centroid += mesh.vertex(v[i])[a] / nv;
      side += (centroid - mesh.vertex(touching)[a]) * settings_.under[a];
    }
    if (side > 0.0) cells_.push_back(c);
  }
  long long local = static_cast<long long>(cells_.size());
  MPI_Allreduce(&local, &num_cells_, 1, MPI_LONG_LONG, MPI_SUM, mesh.comm);
  if (num_cells_ == 0) throw std::invalid_argument("contact: no cell lies under the closing surface");
}

ValveContact::Event ValveContact::after_step(UnifiedContinuum& uc, double t) {
  d_min_ = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < settings_.leaflets.size(); ++i)
    for (std::size_t j = i + 1; j < settings_.leaflets.size(); ++j)
      d_min_ = std::min(d_min_, eikonal_.minimal_distance(settings_.leaflets[i], settings_.leaflets[j]).distance);
  const double T = settings_.cycle_period;
  const long cycle = T > 0.0 ? static_cast<long>(std::floor(t / T + 1e-9)) : 0;
  if (closed_ && T > 0.0 && cycle > closed_cycle_) {
    uc.switch_phase(cells_, Phase::fluid);
    closed_ = false;
    armed_ = false;
    return Event::released;
  }
  if (!closed_ && !armed_ && d_min_ > 2.0 * settings_.threshold) armed_ = true;
  if (!closed_ && armed_ && d_min_ < settings_.threshold) {
    uc.switch_phase(cells_, Phase::contact_closed);
    closed_ = true;
    closed_cycle_ = cycle;
    closed_at_ = t;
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

void ValveContact::restore(const std::vector<double>& state) {
  if (state.size() != 4) throw std::invalid_argument("contact: a checkpoint's contact state has 4 entries");
  closed_ = state[0] != 0.0;
  armed_ = state[1] != 0.0;
  closed_cycle_ = static_cast<long>(state[2]);
  closed_at_ = state[3];
}

}  // namespace fsilab::unified
