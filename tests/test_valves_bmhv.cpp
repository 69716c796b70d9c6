// The bileaflet mechanical valve (benchmarks/cases/valves/bmhv-2d.yaml) with rigid hinged
// leaflets under IQN-ILS, a short window of forward flow on a coarse mesh: the leaflets open,
// each step's angular acceleration is the fluid's moment about the hinge over the inertia
// (I theta'' = M, the moment taken from the fluid's own residual-form forces and its moved
// mesh, not from the participant), and a leaflet that reaches the opening stop (lowered here
// to 36 deg so that the window reaches it) is locked there.
#include "core/case_file.hpp"
#include "core/run_record.hpp"
#include "coupling/hinged_stepper.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace fsilab;

namespace {

constexpr double kDegree = M_PI / 180.0;
constexpr double kOpenStop = 36.0;  // deg

CaseFile coarse_case() {
  const std::string dir = std::string(FSILAB_TEST_OUTPUT_DIR) + "/bmhv";
  return load_case(std::string(FSILAB_SOURCE_DIR) + "/benchmarks/cases/valves/bmhv-2d.yaml",
                   {{"strategy", "iqn-ils", "test"},
                    {"geometry.parameters.h", "0.005", "test"},
                    {"geometry.parameters.h_leaflet", "0.0008", "test"},
                    {"hinges.open_angle", std::to_string(kOpenStop), "test"},
                    {"coupling.convergence.relative_tolerance", "1e-8", "test"},
                    {"output.directory", dir, "test"}});
}

/// The fluid's moment about leaflet k's hinge, positive opening: the nodal forces on its
/// interface vertices (minus the fluid residual's velocity rows) at the fluid mesh's positions.
double fluid_moment(const coupling::HingedProblem& p, int k) {
  const coupling::RigidLeafletGeometry& g = p.leaflets->leaflet(k).geometry();
  auto r = p.fluid->residual().getData(0);
  double m = 0.0;
  for (int v : p.interface->fluid_owned_vertices()) {
    const double* x = p.fluid_mesh.vertex(v);
    const double rx = x[0] - g.hinge[0], ry = x[1] - g.hinge[1];
    const double other_x = x[0] - p.leaflets->leaflet(1 - k).geometry().hinge[0];
    const double other_y = x[1] - p.leaflets->leaflet(1 - k).geometry().hinge[1];
    if (std::hypot(rx, ry) > std::hypot(other_x, other_y)) continue;  // the other plate's vertex
    const int node = p.fluid->space().vertex_node(v);
    const double fx = -r[node * 3], fy = -r[node * 3 + 1];
    m += rx * fy - ry * fx;
  }
  double total = 0.0;
  MPI_Allreduce(&m, &total, 1, MPI_DOUBLE, MPI_SUM, p.fluid_mesh.comm);
  return g.opening_sense * total;
}

}  // namespace

TEST(ValvesBmhv, LeafletsOpenByTheFluidMomentAndLockAtTheStop) {
  const CaseFile c = coarse_case();
  RunRecord record(MPI_COMM_WORLD, c.settings.at("output").at("directory").get<std::string>());
  coupling::HingedProblem problem(c.settings, record);
  coupling::HingedStepper stepper(problem, record);
  const double dt = c.settings.at("time").at("dt");
  std::vector<double> previous_angle(2), previous_rate(2, 0.0);
  for (int k = 0; k < 2; ++k) previous_angle[k] = problem.leaflets->leaflet(k).leaflet().angle();
  std::vector<bool> locked(2, false);
  for (long n = 1; n <= 14; ++n) {
    StepReport row;
    StepQuantities quantities;
    stepper.advance(n, n * dt, dt, row, quantities);
    for (int k = 0; k < 2; ++k) {
      const solid::HingedLeaflet& l = problem.leaflets->leaflet(k).leaflet();
      if (l.stop() == solid::Stop::open) {
        // Locked at the stop: exactly there, at rest, and it stays while the flow pushes it open.
        EXPECT_EQ(l.angle(), kOpenStop * kDegree) << "leaflet " << k << " step " << n;
        EXPECT_EQ(l.angular_velocity(), 0.0);
        EXPECT_GT(fluid_moment(problem, k), 0.0);
        locked[k] = true;
        continue;
      }
      ASSERT_FALSE(locked[k]) << "leaflet " << k << " left the open stop under forward flow at step " << n;
      EXPECT_GT(l.angle(), previous_angle[k]) << "leaflet " << k << " does not open at step " << n;
      EXPECT_GT(l.angular_velocity(), previous_rate[k]);
      // I (theta'_n - theta'_n-1) / dt against the fluid's moment at the step's end (the
      // pressure and shear follow the plate, so the step's moment is that of its end
      // configuration); apart by ARKODE's and the coupling's tolerances.
      const double I = l.settings().inertia;
      const double lhs = I * (l.angular_velocity() - previous_rate[k]) / dt, rhs = fluid_moment(problem, k);
      EXPECT_NEAR(lhs, rhs, 1e-6 * std::abs(rhs)) << "leaflet " << k << " step " << n;
      previous_angle[k] = l.angle();
      previous_rate[k] = l.angular_velocity();
    }
  }
  for (int k = 0; k < 2; ++k) {
    EXPECT_TRUE(locked[k]) << "leaflet " << k << " never reached the opening stop";
    const auto& events = problem.leaflets->leaflet(k).leaflet().events();
    ASSERT_FALSE(events.empty());
    EXPECT_EQ(events.back().stop, solid::Stop::open);
    EXPECT_TRUE(events.back().locked);
  }
  record.finish(RunStatus::completed);
}
