#include "unified/hinge_constraint.hpp"

#include "unified/phase.hpp"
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
constexpr int kDim = 2;  // the plates turn in the plane

double sum_over(double local, MPI_Comm comm) {
  double global = 0.0;
  MPI_Allreduce(&local, &global, 1, MPI_DOUBLE, MPI_SUM, comm);
  return global;
}

bool owned(const UnifiedContinuum& uc, int v) { return uc.space().vertex_node(v) < uc.space().num_owned_nodes(); }

/// The velocity dof of component a at local vertex v (owned).
int velocity_dof(const UnifiedContinuum& uc, int v, int a) { return uc.space().vertex_node(v) * (kDim + 1) + a; }

std::vector<std::array<double, 2>> hinge_points(const json& hinges, std::size_t n) {
  const auto xy = hinges.at("points").get<std::vector<double>>();
  if (xy.size() != 2 * n)
    throw std::runtime_error(fmt::format(
        "hinges.points: expected x, y for each of the {} leaflets ({} numbers), got {}", n, 2 * n, xy.size()));
  std::vector<std::array<double, 2>> p;
  for (std::size_t k = 0; k < n; ++k) p.push_back({xy[2 * k], xy[2 * k + 1]});
  return p;
}

/// The index of the hinge nearest to x.
std::size_t nearest(const std::vector<std::array<double, 2>>& hinges, const double* x) {
  std::size_t best = 0;
  for (std::size_t k = 1; k < hinges.size(); ++k)
    if (std::hypot(x[0] - hinges[k][0], x[1] - hinges[k][1]) <
        std::hypot(x[0] - hinges[best][0], x[1] - hinges[best][1]))
      best = k;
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
  if (mesh.dim != kDim) throw std::runtime_error("hinges: the plates turn about their hinges in 2D only");
  if (!(closed_angle_ < open_angle_))
    throw std::runtime_error(
        fmt::format("hinges.open_angle: expected more than closed_angle ({} deg), got {}", closed_angle_, open_angle_));
  const double angle0 = hinges.value("initial_angle", mesh_angle_);
  if (!(closed_angle_ <= angle0 && angle0 <= open_angle_))
    throw std::runtime_error(
        fmt::format("hinges.initial_angle: expected an angle in [closed_angle, open_angle] = [{}, {}] deg, got {}",
                    closed_angle_, open_angle_, angle0));
  const auto names = hinges.at("leaflets").get<std::vector<std::string>>();
  const auto points = hinge_points(hinges, names.size());
  const auto sense = hinges.at("opening_sense").get<std::vector<double>>();
  if (sense.size() != names.size())
    throw std::runtime_error(fmt::format("hinges.opening_sense: expected one value (+1 or -1) per leaflet ({}), got {}",
                                         names.size(), sense.size()));
  leaflets_.resize(names.size());
  for (std::size_t k = 0; k < names.size(); ++k) {
    if (sense[k] != 1.0 && sense[k] != -1.0)
      throw std::runtime_error(fmt::format("hinges.opening_sense: expected +1 or -1, got {}", sense[k]));
    leaflets_[k].name = names[k];
    leaflets_[k].hinge = points[k];
    leaflets_[k].sense = static_cast<int>(sense[k]);
  }

  // Each plate: the solid vertices nearest its hinge.
  std::vector<char> solid(mesh.num_cells(), 0);
  for (int c = 0; c < mesh.num_cells(); ++c) solid[c] = is_solid(uc.phase(c));
  const std::vector<char> solid_vertex = vertices_of_cells(mesh, solid);
  for (int v = 0; v < mesh.num_vertices(); ++v) {
    if (!solid_vertex[v]) continue;
    Leaflet& l = leaflets_[nearest(points, mesh.vertex(v))];
    l.vertices.push_back(v);
    l.drawn.insert(l.drawn.end(), mesh.vertex(v), mesh.vertex(v) + kDim);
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

  for (Leaflet& l : leaflets_) {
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
  hold();
}

double HingeConstraint::measure_angle(const Leaflet& l) const {
  const Mesh& mesh = uc_->mesh();
  double cross = 0.0, dot = 0.0;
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
      for (int a = 0; a < kDim; ++a) u[velocity_dof(*uc_, v, a)] = 0.0;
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
  std::vector<int> dofs;
  for (const Leaflet& l : leaflets_)
    for (int v : l.vertices)
      if (owned(*uc_, v) && (l.stop != 0 || v == l.hinge_vertex))
        for (int a = 0; a < kDim; ++a) dofs.push_back(velocity_dof(*uc_, v, a));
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
