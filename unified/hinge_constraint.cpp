#include "unified/hinge_constraint.hpp"

#include "unified/phase.hpp"
#include "solid/hinge_axis.hpp"
#include "unified/unified_continuum.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace fsilab::unified {

namespace {

using nlohmann::json;

constexpr double kDegree = M_PI / 180.0;

double sum_over(double local, MPI_Comm comm) {
  double global = 0.0;
  MPI_Allreduce(&local, &global, 1, MPI_DOUBLE, MPI_SUM, comm);
  return global;
}

bool owned(const UnifiedContinuum& uc, int v) { return uc.space().vertex_node(v) < uc.space().num_owned_nodes(); }

/// The velocity dof of component a at local vertex v (owned).
int velocity_dof(const UnifiedContinuum& uc, int v, int a) {
  return uc.space().vertex_node(v) * (uc.mesh().dim + 1) + a;
}

/// The index of the hinge (axis, in 3D) nearest to x.
std::size_t nearest(const std::vector<solid::HingeAxis>& hinges, const double* x, int dim) {
  std::size_t best = 0;
  for (std::size_t k = 1; k < hinges.size(); ++k)
    if (hinges[k].distance(x, dim) < hinges[best].distance(x, dim)) best = k;
  return best;
}

}  // namespace

HingeConstraint::HingeConstraint(UnifiedContinuum& uc, const json& hinges, double t0)
    : uc_(&uc),
      mesh_angle_(hinges.at("mesh_angle")),
      closed_angle_(hinges.at("closed_angle")),
      open_angle_(hinges.at("open_angle")),
      cycle_period_(hinges.at("cycle_period")) {
  const Mesh& mesh = uc.mesh();
  const int dim = mesh.dim;
  if (!(closed_angle_ < open_angle_))
    throw std::runtime_error(
        fmt::format("hinges.open_angle: expected more than closed_angle ({} deg), got {}", closed_angle_, open_angle_));
  const double angle0 = hinges.value("initial_angle", mesh_angle_);
  if (!(closed_angle_ <= angle0 && angle0 <= open_angle_))
    throw std::runtime_error(
        fmt::format("hinges.initial_angle: expected an angle in [closed_angle, open_angle] = [{}, {}] deg, got {}",
                    closed_angle_, open_angle_, angle0));
  const auto names = hinges.at("leaflets").get<std::vector<std::string>>();
  const auto points = solid::hinge_axes_from_json(hinges, dim);
  const auto sense = hinges.at("opening_sense").get<std::vector<double>>();
  if (sense.size() != names.size())
    throw std::runtime_error(fmt::format("hinges.opening_sense: expected one value (+1 or -1) per leaflet ({}), got {}",
                                         names.size(), sense.size()));
  leaflets_.resize(names.size());
  for (std::size_t k = 0; k < names.size(); ++k) {
    if (sense[k] != 1.0 && sense[k] != -1.0)
      throw std::runtime_error(fmt::format("hinges.opening_sense: expected +1 or -1, got {}", sense[k]));
    leaflets_[k].name = names[k];
    leaflets_[k].hinge = points[k].point;
    leaflets_[k].axis = points[k];
    leaflets_[k].sense = static_cast<int>(sense[k]);
  }

  // Each plate: the solid vertices nearest its hinge (axis).
  std::vector<char> solid(mesh.num_cells(), 0);
  for (int c = 0; c < mesh.num_cells(); ++c) solid[c] = is_solid(uc.phase(c));
  const std::vector<char> solid_vertex = vertices_of_cells(mesh, solid);
  for (int v = 0; v < mesh.num_vertices(); ++v) {
    if (!solid_vertex[v]) continue;
    Leaflet& l = leaflets_[nearest(points, mesh.vertex(v), dim)];
    l.vertices.push_back(v);
    l.drawn.insert(l.drawn.end(), mesh.vertex(v), mesh.vertex(v) + dim);
  }
  if (dim == 3) {
    for (Leaflet& l : leaflets_) find_axis_vertices(l);
    for (Leaflet& l : leaflets_) start(l, angle0, t0);
    hold();
    return;
  }

  // The axis: the plate's vertex on the hinge point, on the rank that owns it.
  for (Leaflet& l : leaflets_) {
    struct {
      double distance;
      int rank;
    } mine{std::numeric_limits<double>::max(), mesh.rank()}, best{};
    int local = -1;
    double extent = 0.0;
    for (int v : l.vertices) {
      const double d = std::hypot(mesh.vertex(v)[0] - l.hinge[0], mesh.vertex(v)[1] - l.hinge[1]);
      extent = std::max(extent, d);
      if (owned(uc, v) && d < mine.distance) mine.distance = d, local = v;
    }
    MPI_Allreduce(MPI_IN_PLACE, &extent, 1, MPI_DOUBLE, MPI_MAX, mesh.comm);
    MPI_Allreduce(&mine, &best, 1, MPI_DOUBLE_INT, MPI_MINLOC, mesh.comm);
    if (!(best.distance <= 1e-6 * extent))
      throw std::runtime_error(fmt::format(
          "hinges.points: the hinge ({}, {}) of {} is no vertex of its plate (the nearest is {:.3e} m away); the "
          "geometry must put a mesh vertex there (gmsh: embed the point in the plate's surface)",
          l.hinge[0], l.hinge[1], l.name, best.distance));
    l.hinge_vertex = best.rank == mesh.rank() ? local : -1;
  }

  for (Leaflet& l : leaflets_) start(l, angle0, t0);
  hold();
}

void HingeConstraint::start(Leaflet& l, double angle0, double t0) {
  turn(l, angle0 - mesh_angle_);
  l.angle = measure_angle(l);
  if (angle0 == closed_angle_ || angle0 == open_angle_) {
    // A cycle that starts at t0 counts as started, as the rigid model has it.
    l.stop = angle0 == closed_angle_ ? -1 : 1;
    l.release_gate = l.stop < 0 && cycle_period_ > 0.0 ? std::ceil(t0 / cycle_period_) * cycle_period_
                                                       : -std::numeric_limits<double>::infinity();
    l.events.push_back({{"time", t0}, {"stop", l.stop < 0 ? "closed" : "open"}, {"event", "lock"}});
    if (l.stop < 0 && t0 >= l.release_gate) begin_trial(l, t0);
  }
}

void HingeConstraint::find_axis_vertices(Leaflet& l) {
  const Mesh& mesh = uc_->mesh();
  double extent = 0.0;
  for (int v : l.vertices) extent = std::max(extent, l.axis.distance(mesh.vertex(v), 3));
  MPI_Allreduce(MPI_IN_PLACE, &extent, 1, MPI_DOUBLE, MPI_MAX, mesh.comm);
  // Along the axis, the span of the vertices on it: two at least, apart, make it an axis.
  double lo = std::numeric_limits<double>::max(), hi = -lo;
  for (int v : l.vertices) {
    if (!(l.axis.distance(mesh.vertex(v), 3) <= 1e-6 * extent)) continue;
    if (owned(*uc_, v)) l.axis_vertices.push_back(v);
    const solid::Vector3 r = l.axis.lever(mesh.vertex(v), 3);
    const double along = r[0] * l.axis.direction[0] + r[1] * l.axis.direction[1] + r[2] * l.axis.direction[2];
    lo = std::min(lo, along), hi = std::max(hi, along);
  }
  MPI_Allreduce(MPI_IN_PLACE, &lo, 1, MPI_DOUBLE, MPI_MIN, mesh.comm);
  MPI_Allreduce(MPI_IN_PLACE, &hi, 1, MPI_DOUBLE, MPI_MAX, mesh.comm);
  if (!(hi - lo > 1e-3 * extent))
    throw std::runtime_error(fmt::format(
        "hinges.axes: the axis of {} through ({}, {}, {}) holds {} of its plate's vertices; the geometry must "
        "put a line of mesh vertices on it (gmsh: embed the hinge chord in the disc)",
        l.name, l.hinge[0], l.hinge[1], l.hinge[2], hi >= lo ? "one" : "none"));
}

double HingeConstraint::measure_angle(const Leaflet& l) const {
  const Mesh& mesh = uc_->mesh();
  double cross = 0.0, dot = 0.0;
  if (mesh.dim == 3) {
    for (std::size_t i = 0; i < l.vertices.size(); ++i) {
      if (!owned(*uc_, l.vertices[i])) continue;
      const solid::Vector3 r0 = l.axis.across(l.axis.lever(&l.drawn[3 * i], 3));
      const solid::Vector3 r = l.axis.across(l.axis.lever(mesh.vertex(l.vertices[i]), 3));
      cross += l.axis.moment(r0, r);
      dot += r0[0] * r[0] + r0[1] * r[1] + r0[2] * r[2];
    }
    const double phi = std::atan2(sum_over(cross, mesh.comm), sum_over(dot, mesh.comm));
    return mesh_angle_ + l.sense * phi / kDegree;
  }
  for (std::size_t i = 0; i < l.vertices.size(); ++i) {
    if (!owned(*uc_, l.vertices[i])) continue;
    const double* x = mesh.vertex(l.vertices[i]);
    const double r0x = l.drawn[2 * i] - l.hinge[0], r0y = l.drawn[2 * i + 1] - l.hinge[1];
    const double rx = x[0] - l.hinge[0], ry = x[1] - l.hinge[1];
    cross += r0x * ry - r0y * rx;
    dot += r0x * rx + r0y * ry;
  }
  const double phi = std::atan2(sum_over(cross, mesh.comm), sum_over(dot, mesh.comm));
  return mesh_angle_ + l.sense * phi / kDegree;
}

double HingeConstraint::measure_rate(const Leaflet& l) const {
  const Mesh& mesh = uc_->mesh();
  const auto u = uc_->solution().getData(0);
  double moment = 0.0, second = 0.0;
  if (mesh.dim == 3) {
    for (int v : l.vertices) {
      if (!owned(*uc_, v)) continue;
      const solid::Vector3 r = l.axis.across(l.axis.lever(mesh.vertex(v), 3));
      const solid::Vector3 w{u[velocity_dof(*uc_, v, 0)], u[velocity_dof(*uc_, v, 1)], u[velocity_dof(*uc_, v, 2)]};
      moment += l.axis.moment(r, w);
      second += r[0] * r[0] + r[1] * r[1] + r[2] * r[2];
    }
    return l.sense * sum_over(moment, mesh.comm) / sum_over(second, mesh.comm) / kDegree;
  }
  for (int v : l.vertices) {
    if (!owned(*uc_, v)) continue;
    const double rx = mesh.vertex(v)[0] - l.hinge[0], ry = mesh.vertex(v)[1] - l.hinge[1];
    moment += rx * u[velocity_dof(*uc_, v, 1)] - ry * u[velocity_dof(*uc_, v, 0)];
    second += rx * rx + ry * ry;
  }
  return l.sense * sum_over(moment, mesh.comm) / sum_over(second, mesh.comm) / kDegree;
}

double HingeConstraint::measure_moment(const Leaflet& l) const {
  const Mesh& mesh = uc_->mesh();
  const auto r = uc_->fluid_residual().getData(0);
  double m = 0.0;
  if (mesh.dim == 3) {
    for (int v : l.vertices) {
      if (!owned(*uc_, v)) continue;
      const solid::Vector3 f{-r[velocity_dof(*uc_, v, 0)], -r[velocity_dof(*uc_, v, 1)], -r[velocity_dof(*uc_, v, 2)]};
      m += l.axis.moment(l.axis.lever(mesh.vertex(v), 3), f);
    }
    return l.sense * sum_over(m, mesh.comm);
  }
  for (int v : l.vertices) {
    if (!owned(*uc_, v)) continue;
    const double rx = mesh.vertex(v)[0] - l.hinge[0], ry = mesh.vertex(v)[1] - l.hinge[1];
    m += rx * -r[velocity_dof(*uc_, v, 1)] - ry * -r[velocity_dof(*uc_, v, 0)];
  }
  return l.sense * sum_over(m, mesh.comm);
}

void HingeConstraint::turn(Leaflet& l, double degrees) {
  const Mesh& mesh = uc_->mesh();
  const double c = std::cos(l.sense * degrees * kDegree), s = std::sin(l.sense * degrees * kDegree);
  std::vector<double> x;
  if (mesh.dim == 3) {
    for (int v : l.vertices) {
      const solid::Vector3 q = l.axis.turned(l.axis.lever(mesh.vertex(v), 3), l.sense * degrees * kDegree);
      for (int a = 0; a < 3; ++a) x.push_back(l.axis.point[a] + q[a]);
    }
    uc_->place_solid(l.vertices, x);
    return;
  }
  for (int v : l.vertices) {
    const double rx = mesh.vertex(v)[0] - l.hinge[0], ry = mesh.vertex(v)[1] - l.hinge[1];
    x.push_back(l.hinge[0] + c * rx - s * ry);
    x.push_back(l.hinge[1] + s * rx + c * ry);
  }
  uc_->place_solid(l.vertices, x);
}

void HingeConstraint::snap(Leaflet& l, int stop) {
  const double limit = stop < 0 ? closed_angle_ : open_angle_;
  turn(l, limit - measure_angle(l));
  auto u = uc_->solution().getDataNonConst(0);
  for (int v : l.vertices)
    if (owned(*uc_, v))
      for (int a = 0; a < uc_->mesh().dim; ++a) u[velocity_dof(*uc_, v, a)] = 0.0;
  l.stop = stop;
  l.angle = measure_angle(l);
  l.rate = 0.0;
}

void HingeConstraint::begin_trial(Leaflet& l, double t) {
  l.stop = 0;
  l.trial = t;
  l.gate_tried = true;
}

void HingeConstraint::lock_at(Leaflet& l, int stop, double t) {
  snap(l, stop);
  l.gate_tried = false;
  l.release_gate = stop < 0 && cycle_period_ > 0.0 ? (std::floor(t / cycle_period_) + 1.0) * cycle_period_
                                                   : -std::numeric_limits<double>::infinity();
  l.events.push_back({{"time", t}, {"stop", stop < 0 ? "closed" : "open"}, {"event", "lock"}});
}

void HingeConstraint::after_step(double t, double dt, StepQuantities& quantities) {
  for (Leaflet& l : leaflets_) {
    const double previous = l.angle;
    l.angle = measure_angle(l);
    l.rate = measure_rate(l);
    l.moment = measure_moment(l);
    if (!std::isnan(l.trial)) {
      // The cycle start's trial: pressed shut, the plate is back on its stop as if it had stayed
      // there (the moment decides from now on); turned open, it was released at the start.
      if (l.angle < closed_angle_) snap(l, -1);
      else l.events.push_back({{"time", l.trial}, {"stop", "closed"}, {"event", "release"}});
      l.trial = std::numeric_limits<double>::quiet_NaN();
    }
    if (l.stop == 0 && (l.angle > open_angle_ || l.angle < closed_angle_)) {
      const double limit = l.angle > open_angle_ ? open_angle_ : closed_angle_;
      lock_at(l, l.angle > open_angle_ ? 1 : -1, t - dt * (l.angle - limit) / (l.angle - previous));
    }
    // Pressing: the moment towards the stop. A cycle start that falls on a step's end counts.
    const double pressing = l.stop * l.moment;
    if (l.stop != 0 && t >= l.release_gate - 1e-9 * dt && pressing < 0.0) {
      l.events.push_back({{"time", t}, {"stop", l.stop < 0 ? "closed" : "open"}, {"event", "release"}});
      l.stop = 0;
    } else if (l.stop < 0 && t >= l.release_gate - 1e-9 * dt && !l.gate_tried) {
      begin_trial(l, t);
    }
  }
  hold();
  for (const Leaflet& l : leaflets_) {
    quantities.push_back({l.name + "_angle", l.angle});
    quantities.push_back({l.name + "_rate", l.rate});
    quantities.push_back({l.name + "_lock", static_cast<double>(l.stop)});
    quantities.push_back({l.name + "_moment", l.moment});
  }
}

void HingeConstraint::hold() {
  const int dim = uc_->mesh().dim;
  std::vector<int> dofs;
  for (const Leaflet& l : leaflets_)
    for (int v : l.vertices)
      if (owned(*uc_, v) && (l.stop != 0 || v == l.hinge_vertex ||
                             std::find(l.axis_vertices.begin(), l.axis_vertices.end(), v) != l.axis_vertices.end()))
        for (int a = 0; a < dim; ++a) dofs.push_back(velocity_dof(*uc_, v, a));
  uc_->hold_velocity("hinges", std::move(dofs));
}

json HingeConstraint::events() const {
  json events = json::object();
  for (const Leaflet& l : leaflets_) events[l.name] = l.events;
  return events;
}

json HingeConstraint::state() const {
  json s = json::object();
  for (const Leaflet& l : leaflets_)
    s[l.name] = {{"stop", l.stop},
                 {"release_gate", std::isfinite(l.release_gate) ? json(l.release_gate) : json(nullptr)},
                 {"angle", l.angle},
                 {"trial", std::isnan(l.trial) ? json(nullptr) : json(l.trial)},
                 {"gate_tried", l.gate_tried},
                 {"events", l.events}};
  return s;
}

void HingeConstraint::restore(const json& state) {
  for (Leaflet& l : leaflets_) {
    const json& s = state.at(l.name);
    l.stop = s.at("stop");
    l.release_gate =
        s.at("release_gate").is_null() ? -std::numeric_limits<double>::infinity() : s.at("release_gate").get<double>();
    l.angle = s.at("angle");
    l.trial = s.at("trial").is_null() ? std::numeric_limits<double>::quiet_NaN() : s.at("trial").get<double>();
    l.gate_tried = s.at("gate_tried");
    l.events = s.at("events");
  }
  hold();
}

}  // namespace fsilab::unified
