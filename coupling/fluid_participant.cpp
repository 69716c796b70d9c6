#include "coupling/fluid_participant.hpp"

#include "core/run_record.hpp"
#include "fluid/mesh_quality.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <climits>

namespace fsilab::coupling {

namespace {

/// Whether the mesh motion inverted a fluid cell on any rank (collective, so that every rank
/// throws together); `first` gets the lowest original number of an inverted cell and `where`
/// its centroid, for the message.
bool any_inverted(const Mesh& mesh, long long& first, std::array<double, 3>& where) {
  long long mine = LLONG_MAX;
  int local = -1;
  for (int c = 0; c < mesh.num_cells(); ++c)
    if (mesh.cell_volume(c) <= 0.0 && mesh.cell_original_id[c] < mine) mine = mesh.cell_original_id[c], local = c;
  MPI_Allreduce(&mine, &first, 1, MPI_LONG_LONG, MPI_MIN, mesh.comm);
  const std::array<double, 3> centroid =
      local >= 0 && mine == first ? mesh.cell_centroid(local) : std::array<double, 3>{0, 0, 0};
  MPI_Allreduce(centroid.data(), where.data(), 3, MPI_DOUBLE, MPI_SUM, mesh.comm);
  return first != LLONG_MAX;
}

/// "(x, y)" or "(x, y, z)": where a cell lies, for a message.
std::string point_text(const std::array<double, 3>& at, int dim) {
  return dim == 2 ? fmt::format("({:.4g}, {:.4g})", at[0], at[1])
                  : fmt::format("({:.4g}, {:.4g}, {:.4g})", at[0], at[1], at[2]);
}

/// The smoother's data: the interface moves by the participant's vertex displacements.
fluid::BoundaryMotion moving_interface(const std::vector<int>& tags, const std::vector<double>& by_vertex) {
  fluid::BoundaryMotion motion;
  motion.markers = tags;
  motion.vertex_displacement = &by_vertex;
  return motion;
}

}  // namespace

FluidParticipant::FluidParticipant(fluid::NavierStokes& fluid, Mesh& mesh, const InterfaceMap& interface,
                                   const std::vector<int>& interface_tags, const std::vector<int>& fixed_tags,
                                   const Teuchos::ParameterList& solver)
    : fluid_(&fluid),
      mesh_(&mesh),
      interface_(&interface),
      interface_displacement_(mesh.x.size(), 0.0),
      smoother_(mesh, {moving_interface(interface_tags, interface_displacement_)}, fixed_tags, solver),
      interface_tags_(interface_tags),
      u_old_(fluid.solution().getMap()) {
  fluid.add_mesh_velocity_condition(interface_tags);
}

void FluidParticipant::hold_at_rest(const std::vector<int>& vertices) {
  const int d = mesh_->dim;
  held_ = vertices;
  held_position_.clear();
  for (int v : held_) held_position_.insert(held_position_.end(), mesh_->vertex(v), mesh_->vertex(v) + d);
  fluid_->hold_at_rest(held_);
  if (quality_smoother_)  // the held vertices stay where they are under it too
    quality_smoother_ = std::make_unique<fluid::QualitySmoother>(*mesh_, quality_fixed_, held_);
  auto w = fluid_->solution().getDataNonConst(0);
  for (int v : held_) {
    const int node = fluid_->space().vertex_node(v);
    if (node < fluid_->space().num_owned_nodes())
      for (int a = 0; a < d; ++a) w[static_cast<std::size_t>(node) * (d + 1) + a] = 0.0;
  }
}

void FluidParticipant::smooth_quality(double threshold, int steps, const std::vector<int>& fixed) {
  quality_fixed_ = fixed;
  quality_fixed_.insert(quality_fixed_.end(), interface_tags_.begin(), interface_tags_.end());
  quality_floor_ = threshold * fluid::mesh_quality(*mesh_).min_quality;
  quality_steps_ = steps;
  quality_smoother_ = std::make_unique<fluid::QualitySmoother>(*mesh_, quality_fixed_, held_);
}

void FluidParticipant::begin_step(long n, double t, double dt) {
  step_ = n;
  t_ = t;
  dt_ = dt;
  x_old_ = mesh_->x;
  u_old_.assign(fluid_->solution());
  report_ = {};
}

void FluidParticipant::redo_step() {
  mesh_->x = x_old_;
  if (!steady_) fluid_->solution().assign(u_old_);  // steady: Newton goes on from the last solution
}

void FluidParticipant::set_interface_motion(const InterfaceVector& x) {
  const auto timer = report_.time("mesh_motion");
  interface_->scatter_to_fluid_vertices(x, interface_displacement_);
  long long cell = 0;
  std::array<double, 3> at{0, 0, 0};
  if (!quality_smoother_) {  // the mesh a function of the interface alone
    smoother_.move_to(t_, dt_, fluid_->mesh_velocity());
    hold_in_place();
    if (steady_) std::fill(fluid_->mesh_velocity().begin(), fluid_->mesh_velocity().end(), 0.0);
    if (any_inverted(*mesh_, cell, at))
      throw Diverged(fmt::format("step {}: fluid cell {} (original number, at {}) inverted by the mesh motion", step_,
                                 cell, point_text(at, mesh_->dim)));
    return;
  }
  // With the quality smoother the interface's increment over the step is taken in 1, 2, 4, 8
  // stages, each a linear move from where the mesh stands and a smoothing: a tip that sweeps
  // across the cells ahead of it in one step inverts them in one linear move, and the smoother
  // repairs only what is not inverted.
  const std::vector<double> target = interface_displacement_;
  for (int stages = 1; stages <= 8; stages *= 2) {
    mesh_->x = x_old_;
    bool inverted = false;
    for (int s = 1; s <= stages && !inverted; ++s) {
      const double f = static_cast<double>(s) / stages;
      for (std::size_t i = 0; i < target.size(); ++i) {
        const double start = x_old_[i] - smoother_.reference()[i];
        interface_displacement_[i] = start + f * (target[i] - start);
      }
      smoother_.move_to(t_, dt_, fluid_->mesh_velocity(), fluid::LinearSmoother::Start::current);
      hold_in_place();
      inverted = any_inverted(*mesh_, cell, at);
      if (!inverted && fluid::mesh_quality(*mesh_).min_quality < quality_floor_)
        quality_smoother_->smooth(quality_steps_);
    }
    if (!inverted) {
      // M from the final positions, so that the sum of k M stays the displacement.
      for (std::size_t i = 0; i < mesh_->x.size(); ++i)
        fluid_->mesh_velocity()[i] = steady_ ? 0.0 : (mesh_->x[i] - x_old_[i]) / dt_;
      return;
    }
  }
  throw Diverged(fmt::format(
      "step {}: fluid cell {} (original number, at {}) inverted by the mesh motion, also in 8 smoothed stages", step_,
      cell, point_text(at, mesh_->dim)));
}

void FluidParticipant::hold_in_place() {
  const int d = mesh_->dim;
  for (std::size_t i = 0; i < held_.size(); ++i)
    for (int a = 0; a < d; ++a) {
      const std::size_t k = static_cast<std::size_t>(held_[i]) * d + a;
      mesh_->x[k] = held_position_[i * d + a];
      fluid_->mesh_velocity()[k] = 0.0;
    }
}

void FluidParticipant::solve() {
  const fluid::StepResult r = [&] {
    const auto timer = report_.time("fluid");
    return steady_ ? fluid_->solve_steady(t_) : fluid_->step(t_, dt_);
  }();
  report_.iterations += r.iterations;
  report_.factorizations += r.factorizations;
  report_.linear_iterations += r.linear_iterations;
  report_.add_seconds("fluid_assembly", r.assembly_seconds);
  report_.add_seconds("fluid_solve", r.solve_seconds);
}

void FluidParticipant::interface_load(InterfaceLoad& load) const {
  const int d = mesh_->dim;
  const std::vector<int>& owned = interface_->fluid_owned_vertices();
  load.resize(static_cast<Eigen::Index>(owned.size()) * d);
  auto r = fluid_->residual().getData(0);
  for (std::size_t i = 0; i < owned.size(); ++i) {
    const int node = fluid_->space().vertex_node(owned[i]);
    for (int a = 0; a < d; ++a) load[static_cast<Eigen::Index>(i) * d + a] = -r[node * (d + 1) + a];
  }
}

}  // namespace fsilab::coupling
