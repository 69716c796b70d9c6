#include "coupling/hinged_leaflets.hpp"

#include <fmt/format.h>

#include <stdexcept>

namespace fsilab::coupling {

namespace {

/// Each of `slots` slots in exactly one part's list.
void check_cover(const std::vector<LeafletPart>& parts, int slots, bool motion) {
  std::vector<int> owner(static_cast<std::size_t>(slots), -1);
  for (std::size_t k = 0; k < parts.size(); ++k)
    for (int v : motion ? parts[k].motion_vertices : parts[k].load_vertices) {
      if (v < 0 || v >= slots || owner[v] != -1)
        throw std::invalid_argument(fmt::format("hinged leaflets: {} slot {} is out of range or on two leaflets",
                                                motion ? "motion" : "load", v));
      owner[v] = static_cast<int>(k);
    }
  for (int v = 0; v < slots; ++v)
    if (owner[v] == -1)
      throw std::invalid_argument(
          fmt::format("hinged leaflets: {} slot {} belongs to no leaflet", motion ? "motion" : "load", v));
}

}  // namespace

HingedLeaflets::HingedLeaflets(MPI_Comm comm, std::vector<LeafletPart> parts, int motion_slots, const Mesh& fluid,
                               std::vector<int> load_vertices, double t0)
    : comm_(comm),
      parts_(std::move(parts)),
      motion_slots_(motion_slots),
      load_slots_(static_cast<int>(load_vertices.size())),
      fluid_(&fluid),
      load_vertices_(std::move(load_vertices)) {
  const int load_slots = load_slots_;
  check_cover(parts_, motion_slots, true);
  check_cover(parts_, load_slots, false);
  for (LeafletPart& p : parts_) {
    p.geometry.follower_load = true;
    p.geometry.dim = fluid.dim;
    leaflets_.push_back(std::make_unique<RigidLeafletParticipant>(comm, p.settings, p.geometry, p.angle0, 0.0, t0));
  }
}

void HingedLeaflets::begin_step(long n, double t, double dt) {
  for (auto& l : leaflets_) l->begin_step(n, t, dt);
  report_ = {};
}

void HingedLeaflets::redo_step() {
  for (auto& l : leaflets_) l->redo_step();
}

void HingedLeaflets::set_interface_load(const InterfaceLoad& load) {
  const int dim = fluid_->dim;
  if (load.size() != Eigen::Index{load_slots_} * dim)
    throw std::invalid_argument("hinged leaflets: the load has another length than the interface");
  for (std::size_t k = 0; k < leaflets_.size(); ++k) {  // every rank calls every leaflet: it reduces
    const std::vector<int>& slots = parts_[k].load_vertices;
    InterfaceLoad mine(static_cast<Eigen::Index>(slots.size()) * dim);
    std::vector<double> points(slots.size() * dim);
    for (std::size_t i = 0; i < slots.size(); ++i)
      for (int a = 0; a < dim; ++a) {
        mine[static_cast<Eigen::Index>(i) * dim + a] = load[slots[i] * dim + a];
        points[i * dim + a] = fluid_->vertex(load_vertices_[slots[i]])[a];
      }
    leaflets_[k]->set_load_points(std::move(points));
    leaflets_[k]->set_interface_load(mine);
  }
}

void HingedLeaflets::solve() {
  const auto timer = report_.time("leaflet");
  for (auto& l : leaflets_) l->solve();
}

void HingedLeaflets::interface_motion(InterfaceVector& x) const {
  const int dim = fluid_->dim;
  Eigen::VectorXd& d = x.local();
  if (d.size() != Eigen::Index{motion_slots_} * dim)
    throw std::invalid_argument("hinged leaflets: the motion vector has another length than the interface");
  for (std::size_t k = 0; k < leaflets_.size(); ++k) {
    const std::vector<int>& slots = parts_[k].motion_vertices;
    InterfaceVector mine(comm_, static_cast<Eigen::Index>(slots.size()) * dim);
    leaflets_[k]->interface_motion(mine);
    for (std::size_t i = 0; i < slots.size(); ++i)
      for (int a = 0; a < dim; ++a) d[slots[i] * dim + a] = mine.local()[static_cast<Eigen::Index>(i) * dim + a];
  }
}

}  // namespace fsilab::coupling
