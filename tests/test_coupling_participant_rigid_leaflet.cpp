// The rigid hinged leaflet as a Neumann participant: the moment of a prescribed interface load
// drives the hinged-leaflet ODE exactly as that moment given directly does, the interface
// displacement is the exact rotation of the reference vertices, and a redone step repeats
// itself to the bit; in 3D, the plane leaflet carried to a tilted axis (with loads along the
// axis, which have no moment) gives the same moment, angle and carried motion.
#include "coupling/rigid_leaflet_participant.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>

namespace {

using namespace fsilab;
using coupling::InterfaceLoad;
using coupling::InterfaceVector;
using coupling::RigidLeafletGeometry;
using coupling::RigidLeafletParticipant;

solid::HingeSettings free_hinge() {
  solid::HingeSettings s;
  s.inertia = 2e-3;
  s.closed_angle = -3.0;  // far away: no stop is reached in these tests
  s.open_angle = 3.0;
  s.relative_tolerance = 1e-10;
  s.absolute_tolerance = 1e-12;
  return s;
}

constexpr double kAngle0 = 0.3;

/// Three interface vertices on a leaflet drawn at kAngle0, with a load on two of them.
RigidLeafletGeometry leaflet_geometry(int sense) {
  RigidLeafletGeometry g;
  g.hinge = {0.1, -0.05};
  g.reference_angle = kAngle0;
  g.opening_sense = sense;
  g.motion_points = {0.6, 0.2, 0.35, 0.1, 0.1, -0.05};
  g.load_points = {0.6, 0.2, 0.35, 0.1};
  return g;
}

InterfaceLoad leaflet_load() {
  InterfaceLoad f(4);
  f << 0.002, -0.01, -0.004, 0.006;
  return f;
}

/// The same moment written from its definition: each force about the hinge, its point turned
/// with the leaflet.
double direct_moment(const RigidLeafletGeometry& g, const InterfaceLoad& f, double angle) {
  const double phi = g.opening_sense * (angle - g.reference_angle);
  double m = 0.0;
  for (int j = 0; j < 2; ++j) {
    const double rx = g.load_points[2 * j] - g.hinge[0], ry = g.load_points[2 * j + 1] - g.hinge[1];
    const double x = std::cos(phi) * rx - std::sin(phi) * ry, y = std::sin(phi) * rx + std::cos(phi) * ry;
    m += x * f[2 * j + 1] - y * f[2 * j];
  }
  return g.opening_sense * m;
}

TEST(RigidLeafletParticipant, MomentOfTheLoadDrivesTheHingeOde) {
  for (int sense : {1, -1}) {
    const RigidLeafletGeometry g = leaflet_geometry(sense);
    const InterfaceLoad f = leaflet_load();
    RigidLeafletParticipant participant(MPI_COMM_WORLD, free_hinge(), g, kAngle0);
    solid::HingedLeaflet direct(
        free_hinge(), [&](double, double angle, double) { return direct_moment(g, f, angle); }, kAngle0);
    const double dt = 0.05;
    for (long n = 1; n <= 4; ++n) {
      const double t = n * dt;
      participant.begin_step(n, t, dt);
      participant.set_interface_load(f);
      for (double angle : {kAngle0, 0.0, 1.0})
        EXPECT_NEAR(participant.moment_at(angle), direct_moment(g, f, angle), 1e-16);
      participant.solve();
      direct.advance_to(t);
      EXPECT_NEAR(participant.leaflet().angle(), direct.angle(), 1e-10) << "sense " << sense << " step " << n;
      EXPECT_NEAR(participant.leaflet().angular_velocity(), direct.angular_velocity(), 1e-9);
    }
    EXPECT_GT(std::abs(participant.leaflet().angle() - kAngle0), 1e-3);  // it did turn
  }
}

TEST(RigidLeafletParticipant, KnownMomentAtTheReferenceAngle) {
  // A force normal to a lever of length L at the reference angle: M = s L F.
  RigidLeafletGeometry g = leaflet_geometry(1);
  g.load_points = {g.hinge[0] + 0.4, g.hinge[1]};
  RigidLeafletParticipant participant(MPI_COMM_WORLD, free_hinge(), g, kAngle0);
  InterfaceLoad f(2);
  f << 0.0, 0.05;
  participant.begin_step(1, 0.1, 0.1);
  participant.set_interface_load(f);
  EXPECT_DOUBLE_EQ(participant.moment_at(kAngle0), 0.4 * 0.05);
  // A quarter turn later the force pulls along the lever: no moment.
  EXPECT_NEAR(participant.moment_at(kAngle0 + M_PI / 2), 0.0, 1e-17);
}

TEST(RigidLeafletParticipant, DisplacementIsTheExactRotation) {
  for (int sense : {1, -1}) {
    const RigidLeafletGeometry g = leaflet_geometry(sense);
    RigidLeafletParticipant participant(MPI_COMM_WORLD, free_hinge(), g, kAngle0);
    participant.begin_step(1, 0.2, 0.2);
    participant.set_interface_load(leaflet_load());
    participant.solve();
    const double phi = sense * (participant.leaflet().angle() - kAngle0);
    ASSERT_GT(std::abs(phi), 1e-4);
    InterfaceVector x(MPI_COMM_WORLD, 6);
    participant.interface_motion(x);
    for (int i = 0; i < 3; ++i) {
      const double rx = g.motion_points[2 * i] - g.hinge[0], ry = g.motion_points[2 * i + 1] - g.hinge[1];
      const double qx = rx + x.local()[2 * i], qy = ry + x.local()[2 * i + 1];
      const double r = std::hypot(rx, ry);
      EXPECT_NEAR(std::hypot(qx, qy), r, 1e-15);  // rigid: each vertex keeps its distance to the hinge
      if (r == 0.0) {
        EXPECT_EQ(x.local()[2 * i], 0.0);  // the hinge itself stays
        EXPECT_EQ(x.local()[2 * i + 1], 0.0);
        continue;
      }
      // turned by phi: the angle between r and q, from their cross and dot products
      EXPECT_NEAR(std::atan2(rx * qy - ry * qx, rx * qx + ry * qy), phi, 1e-14);
    }
  }
}

TEST(RigidLeafletParticipant, RedoneStepIsBitwiseTheSame) {
  const RigidLeafletGeometry g = leaflet_geometry(1);
  RigidLeafletParticipant participant(MPI_COMM_WORLD, free_hinge(), g, kAngle0);
  participant.begin_step(1, 0.1, 0.1);  // a first step, so that the redone one starts moving
  participant.set_interface_load(leaflet_load());
  participant.solve();
  const double angle_before = participant.leaflet().angle(), rate_before = participant.leaflet().angular_velocity();

  participant.begin_step(2, 0.2, 0.1);
  InterfaceVector first(MPI_COMM_WORLD, 6), second(MPI_COMM_WORLD, 6);
  participant.set_interface_load(leaflet_load());
  participant.solve();
  participant.interface_motion(first);
  const double angle = participant.leaflet().angle(), rate = participant.leaflet().angular_velocity();

  // Another iterate's load, then back to t^{n-1} and the first load again.
  participant.redo_step();
  participant.set_interface_load(2.0 * leaflet_load());
  participant.solve();
  EXPECT_NE(participant.leaflet().angle(), angle);
  participant.redo_step();
  EXPECT_EQ(participant.leaflet().angle(), angle_before);
  EXPECT_EQ(participant.leaflet().angular_velocity(), rate_before);
  participant.set_interface_load(leaflet_load());
  participant.solve();
  participant.interface_motion(second);
  EXPECT_EQ(participant.leaflet().angle(), angle);
  EXPECT_EQ(participant.leaflet().angular_velocity(), rate);
  for (int i = 0; i < 6; ++i) EXPECT_EQ(first.local()[i], second.local()[i]);
}

TEST(RigidLeafletParticipant, RefusesAWrongSenseAndTheFluidsRole) {
  RigidLeafletGeometry g = leaflet_geometry(1);
  g.opening_sense = 0;
  EXPECT_THROW(RigidLeafletParticipant(MPI_COMM_WORLD, free_hinge(), g, kAngle0), std::invalid_argument);
  RigidLeafletParticipant participant(MPI_COMM_WORLD, free_hinge(), leaflet_geometry(1), kAngle0);
  InterfaceVector x(MPI_COMM_WORLD, 6);
  EXPECT_THROW(participant.set_interface_motion(x), std::logic_error);  // it is the Neumann side
}

/// The 2D leaflet carried into 3D by the rotation Q (e_z to a tilted unit axis) and moved along
/// the axis: each point X -> h + Q (X - h) + z_j a, each force F -> Q F + f_j a (a component along
/// the axis, which has no moment).
struct Carried {
  std::array<double, 9> Q{};
  std::array<double, 3> map(const std::array<double, 3>& v) const {
    return {Q[0] * v[0] + Q[1] * v[1] + Q[2] * v[2], Q[3] * v[0] + Q[4] * v[1] + Q[5] * v[2],
            Q[6] * v[0] + Q[7] * v[1] + Q[8] * v[2]};
  }
};

Carried tilted() {
  // Q = rotation by 0.7 rad about the unit vector (1, 2, 2)/3: e_z goes to a tilted axis.
  const double c = std::cos(0.7), s = std::sin(0.7), u[3] = {1.0 / 3, 2.0 / 3, 2.0 / 3};
  Carried q;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const double cross = i == j ? 0.0 : ((j - i + 3) % 3 == 1 ? -1.0 : 1.0) * u[3 - i - j];
      q.Q[3 * i + j] = (i == j ? c : 0.0) + (1 - c) * u[i] * u[j] + s * cross;
    }
  return q;
}

RigidLeafletGeometry carried_geometry(const RigidLeafletGeometry& g2, const Carried& q) {
  RigidLeafletGeometry g;
  g.dim = 3;
  g.hinge = {g2.hinge[0], g2.hinge[1], 0.3};
  g.axis = q.map({0.0, 0.0, 1.0});
  g.reference_angle = g2.reference_angle;
  g.opening_sense = g2.opening_sense;
  auto carry = [&](const std::vector<double>& xy, std::vector<double>& xyz) {
    for (std::size_t j = 0; 2 * j < xy.size(); ++j) {
      const auto r = q.map({xy[2 * j] - g2.hinge[0], xy[2 * j + 1] - g2.hinge[1], 0.0});
      const double along = 0.01 * static_cast<double>(j + 1);  // off the hinge point along the axis
      for (int a = 0; a < 3; ++a) xyz.push_back(g.hinge[a] + r[a] + along * g.axis[a]);
    }
  };
  carry(g2.motion_points, g.motion_points);
  carry(g2.load_points, g.load_points);
  return g;
}

TEST(RigidLeafletParticipant, InThreeDimensionsIsThePlaneLeafletAboutItsAxis) {
  const Carried q = tilted();
  for (int sense : {1, -1}) {
    const RigidLeafletGeometry g2 = leaflet_geometry(sense), g3 = carried_geometry(g2, q);
    const InterfaceLoad f2 = leaflet_load();
    InterfaceLoad f3(6);
    for (int j = 0; j < 2; ++j) {
      const auto F = q.map({f2[2 * j], f2[2 * j + 1], 0.0});
      for (int a = 0; a < 3; ++a) f3[3 * j + a] = F[a] + (j == 0 ? 0.5 : -0.2) * g3.axis[a];
    }
    RigidLeafletParticipant plane(MPI_COMM_WORLD, free_hinge(), g2, kAngle0);
    RigidLeafletParticipant space(MPI_COMM_WORLD, free_hinge(), g3, kAngle0);
    const double dt = 0.05;
    for (long n = 1; n <= 3; ++n) {
      for (RigidLeafletParticipant* p : {&plane, &space}) p->begin_step(n, n * dt, dt);
      plane.set_interface_load(f2);
      space.set_interface_load(f3);
      for (double angle : {kAngle0, 0.0, 1.0})
        EXPECT_NEAR(space.moment_at(angle), plane.moment_at(angle), 1e-15) << "sense " << sense;
      plane.solve();
      space.solve();
      EXPECT_NEAR(space.leaflet().angle(), plane.leaflet().angle(), 1e-12) << "sense " << sense << " step " << n;
    }
    ASSERT_GT(std::abs(space.leaflet().angle() - kAngle0), 1e-3);
    // The motion: the plane one carried by Q, nothing along the axis.
    InterfaceVector d2(MPI_COMM_WORLD, 6), d3(MPI_COMM_WORLD, 9);
    plane.interface_motion(d2);
    space.interface_motion(d3);
    for (int i = 0; i < 3; ++i) {
      const auto expected = q.map({d2.local()[2 * i], d2.local()[2 * i + 1], 0.0});
      // The angles agree to ARKODE's arithmetic on moments 1e-15 apart; the levers are below 1.
      for (int a = 0; a < 3; ++a) EXPECT_NEAR(d3.local()[3 * i + a], expected[a], 1e-12) << "vertex " << i;
    }
  }
}

TEST(RigidLeafletParticipant, RefusesANonUnitAxisInThreeDimensions) {
  RigidLeafletGeometry g = carried_geometry(leaflet_geometry(1), tilted());
  g.axis = {0.0, 0.0, 2.0};
  EXPECT_THROW(RigidLeafletParticipant(MPI_COMM_WORLD, free_hinge(), g, kAngle0), std::invalid_argument);
  g.axis = {0.0, 0.0, 1.0};
  g.motion_points.pop_back();  // no longer x, y, z per vertex
  EXPECT_THROW(RigidLeafletParticipant(MPI_COMM_WORLD, free_hinge(), g, kAngle0), std::invalid_argument);
}

}  // namespace
