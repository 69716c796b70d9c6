#include "coupling/rigid_leaflet_participant.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

namespace fsilab::coupling {

namespace {

RigidLeafletGeometry checked(RigidLeafletGeometry g) {
  if (g.opening_sense != 1 && g.opening_sense != -1)
    throw std::invalid_argument("rigid leaflet: opening_sense must be +1 (counterclockwise) or -1 (clockwise)");
  if (g.dim != 2 && g.dim != 3) throw std::invalid_argument("rigid leaflet: dim must be 2 or 3");
  const std::size_t d = static_cast<std::size_t>(g.dim);
  if (g.motion_points.size() % d != 0 || g.load_points.size() % d != 0)
    throw std::invalid_argument(fmt::format("rigid leaflet: point lists hold {} coordinates per vertex", d));
  const double norm = std::sqrt(g.axis[0] * g.axis[0] + g.axis[1] * g.axis[1] + g.axis[2] * g.axis[2]);
  if (g.dim == 3 && !(std::abs(norm - 1.0) < 1e-12))
    throw std::invalid_argument(fmt::format("rigid leaflet: the axis must be a unit vector, its length is {}", norm));
  return g;
}

}  // namespace

RigidLeafletParticipant::RigidLeafletParticipant(MPI_Comm comm, const solid::HingeSettings& settings,
                                                 RigidLeafletGeometry geometry, double angle0, double angular_velocity0,
                                                 double t0)
    : comm_(comm),
      geometry_(checked(std::move(geometry))),
      leaflet_(
          settings, [](double, double, double) { return 0.0; }, angle0, angular_velocity0, t0),
      saved_(leaflet_.state()),
      t_(t0) {}

void RigidLeafletParticipant::begin_step(long, double t, double) {
  saved_ = leaflet_.state();
  t_ = t;
  report_ = {};
}

void RigidLeafletParticipant::redo_step() { leaflet_.restore(saved_); }

solid::HingeAxis RigidLeafletParticipant::hinge_axis() const { return {geometry_.hinge, geometry_.axis}; }

void RigidLeafletParticipant::set_interface_load(const InterfaceLoad& load) {
  if (load.size() != static_cast<Eigen::Index>(geometry_.load_points.size()))
    throw std::invalid_argument("rigid leaflet: the load has another length than its points");
  double sums[2] = {0.0, 0.0};
  if (geometry_.dim == 2) {
    const double hx = geometry_.hinge[0], hy = geometry_.hinge[1];
    for (Eigen::Index j = 0; j + 1 < load.size(); j += 2) {
      const double rx = geometry_.load_points[j] - hx, ry = geometry_.load_points[j + 1] - hy;
      sums[0] += rx * load[j + 1] - ry * load[j];
      sums[1] += rx * load[j] + ry * load[j + 1];
    }
  } else {
    const solid::HingeAxis axis = hinge_axis();
    for (Eigen::Index j = 0; j + 2 < load.size(); j += 3) {
      const solid::Vector3 r = axis.lever(&geometry_.load_points[j], 3), f{load[j], load[j + 1], load[j + 2]};
      const solid::Vector3 across = axis.across(r);
      sums[0] += axis.moment(r, f);
      sums[1] += across[0] * f[0] + across[1] * f[1] + across[2] * f[2];
    }
  }
  double global[2] = {0.0, 0.0};
  MPI_Allreduce(sums, global, 2, MPI_DOUBLE, MPI_SUM, comm_);
  torque_ = global[0];
  radial_ = global[1];
  leaflet_.set_moment([this](double, double angle, double) { return moment_at(angle); });
}

void RigidLeafletParticipant::set_load_points(std::vector<double> points) {
  if (points.size() != geometry_.load_points.size())
    throw std::invalid_argument("rigid leaflet: the load points changed in number");
  geometry_.load_points = std::move(points);
}

double RigidLeafletParticipant::moment_at(double angle) const {
  if (geometry_.follower_load) return geometry_.opening_sense * torque_;
  const double phi = turn(angle);
  return geometry_.opening_sense * (std::cos(phi) * torque_ - std::sin(phi) * radial_);
}

void RigidLeafletParticipant::solve() {
  const auto timer = report_.time("leaflet");
  leaflet_.advance_to(t_);
}

void RigidLeafletParticipant::interface_motion(InterfaceVector& x) const {
  const double phi = turn(leaflet_.angle()), c = std::cos(phi), s = std::sin(phi);
  const double hx = geometry_.hinge[0], hy = geometry_.hinge[1];
  const std::vector<double>& X = geometry_.motion_points;
  Eigen::VectorXd& d = x.local();
  if (d.size() != static_cast<Eigen::Index>(X.size()))
    throw std::invalid_argument("rigid leaflet: the motion vector has another length than its points");
  if (geometry_.dim == 3) {
    const solid::HingeAxis axis = hinge_axis();
    for (std::size_t i = 0; i + 2 < X.size(); i += 3) {
      const solid::Vector3 r = axis.lever(&X[i], 3), q = axis.turned(r, phi);
      for (std::size_t a = 0; a < 3; ++a) d[static_cast<Eigen::Index>(i + a)] = q[a] - r[a];
    }
    return;
  }
  for (std::size_t i = 0; i + 1 < X.size(); i += 2) {
    const double rx = X[i] - hx, ry = X[i + 1] - hy;
    d[static_cast<Eigen::Index>(i)] = c * rx - s * ry - rx;
    d[static_cast<Eigen::Index>(i) + 1] = s * rx + c * ry - ry;
  }
}

}  // namespace fsilab::coupling
