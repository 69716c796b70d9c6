// The bileaflet mechanical valve (benchmarks/cases/valves/bmhv-2d.yaml) as the paper models it
// (issue 19 D, model (a)): the plates a very stiff incompressible elastic solid in the unified
// continuum, each held at its hinge (unified/hinge_constraint.hpp). A short window of forward
// flow on a coarse mesh, the opening stop lowered to 36 deg so that the window reaches it:
// * the plates start turned from the drawn 57.5 deg to the closed 30 deg;
// * the hinge vertex does not move, and each plate turns as a rigid body (its vertices keep
//   their distances to the hinge to 1e-6, relative);
// * the angle grows under forward flow, and a plate driven past the open stop is locked there:
//   on the stop, at rest, held while the flow still pushes it open.
#include "core/case_file.hpp"
#include "core/linear_solver.hpp"
#include "core/mesh_source.hpp"
#include "fluid/boundary_conditions.hpp"
#include "solid/solid_case.hpp"
#include "unified/hinge_constraint.hpp"
#include "unified/unified_continuum.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using namespace fsilab;

namespace {

constexpr double kOpenStop = 36.0;  // deg

CaseFile coarse_case() {
  return load_case(std::string(FSILAB_SOURCE_DIR) + "/benchmarks/cases/valves/bmhv-2d.yaml",
                   {{"strategy", "unified", "test"},
                    {"geometry.parameters.h", "0.005", "test"},
                    {"geometry.parameters.h_leaflet", "0.0008", "test"},
                    {"hinges.open_angle", std::to_string(kOpenStop), "test"}});
}

struct Valve {
  nlohmann::json settings = coarse_case().settings;
  Mesh mesh = load_mesh(settings.at("geometry"), MPI_COMM_WORLD);
  std::unique_ptr<unified::UnifiedContinuum> uc;
  std::unique_ptr<unified::HingeConstraint> hinges;

  Valve() {
    const int solid_tag = mesh.names.cell_tag("solid");
    std::vector<char> solid;
    for (int c = 0; c < mesh.num_cells(); ++c) solid.push_back(mesh.cell_marker[c] == solid_tag);
    const fluid::FluidParameters fp = fluid::fluid_parameters_from_json(settings.at("fluid"));
    const solid::SolidCase sc = solid::read_solid_case(settings);
    unified::UnifiedSettings us;
    us.solid_incompressible = true;
    const Teuchos::ParameterList solver = solver_parameters_from_json(settings.at("solver"));
    uc = std::make_unique<unified::UnifiedContinuum>(mesh, solid, fp,
                                                     unified::SolidMaterial{sc.material, sc.density, sc.gravity}, us,
                                                     fluid::facet_tags(mesh, {"inlet", "outlet", "wall"}), solver);
    uc->add_velocity_condition(fluid::inflow_condition(mesh, fp.inflow));
    uc->add_velocity_condition(fluid::no_slip_condition(mesh, fp.no_slip));
    hinges = std::make_unique<unified::HingeConstraint>(*uc, settings.at("hinges"));
  }

  double distance_to_hinge(int k, int v) const {
    const auto& h = hinges->hinge(k);
    return std::hypot(mesh.vertex(v)[0] - h[0], mesh.vertex(v)[1] - h[1]);
  }
};

}  // namespace

TEST(ValvesBmhvUnified, StiffPlatesTurnRigidlyAboutTheirHingesAndLockAtTheStop) {
  Valve valve;
  const int n_leaflets = valve.hinges->size();
  ASSERT_EQ(n_leaflets, 2);
  std::vector<std::vector<double>> radius(n_leaflets);
  std::vector<std::array<double, 2>> hinge_x(n_leaflets);
  for (int k = 0; k < n_leaflets; ++k) {
    EXPECT_NEAR(valve.hinges->angle(k), 30.0, 1e-9) << "leaflet " << k << " does not start closed";
    // Locked closed at the start, on trial through the first step (the cycle starts at t0).
    ASSERT_EQ(valve.hinges->events().at(k == 0 ? "leaflet_1" : "leaflet_2").size(), 1u);
    for (int v : valve.hinges->vertices(k)) radius[k].push_back(valve.distance_to_hinge(k, v));
    const int h = valve.hinges->hinge_vertex(k);
    if (h >= 0) hinge_x[k] = {valve.mesh.vertex(h)[0], valve.mesh.vertex(h)[1]};
  }
  const double dt = valve.settings.at("time").at("dt");
  std::vector<double> previous(n_leaflets, 30.0);
  std::vector<bool> locked(n_leaflets, false), opened(n_leaflets, false);
  std::vector<int> lock_before(n_leaflets);
  for (int k = 0; k < n_leaflets; ++k) lock_before[k] = valve.hinges->lock(k);
  for (long n = 1; n <= 16; ++n) {
    const double t = n * dt;
    valve.uc->step(t, dt);
    StepQuantities quantities;
    valve.hinges->after_step(t, dt, quantities);
    for (int k = 0; k < n_leaflets; ++k) {
      const int h = valve.hinges->hinge_vertex(k);
      if (h >= 0) {
        EXPECT_EQ(valve.mesh.vertex(h)[0], hinge_x[k][0]) << "leaflet " << k << "'s hinge moved at step " << n;
        EXPECT_EQ(valve.mesh.vertex(h)[1], hinge_x[k][1]);
      }
      double strain = 0.0;
      const auto& vertices = valve.hinges->vertices(k);
      for (std::size_t i = 0; i < vertices.size(); ++i)
        if (radius[k][i] > 0.0)
          strain = std::max(strain, std::abs(valve.distance_to_hinge(k, vertices[i]) / radius[k][i] - 1.0));
      EXPECT_LT(strain, 1e-6) << "leaflet " << k << " does not turn as a rigid body at step " << n;
      const double angle = valve.hinges->angle(k);
      if (valve.hinges->lock(k) == 1) {
        EXPECT_NEAR(angle, kOpenStop, 1e-9) << "leaflet " << k << " locked off the stop at step " << n;
        EXPECT_EQ(valve.hinges->rate(k), 0.0);
        locked[k] = true;
      } else {
        ASSERT_FALSE(locked[k]) << "leaflet " << k << " left the open stop under forward flow at step " << n;
        if (valve.hinges->lock(k) == 0) {
          if (lock_before[k] == 0) {  // free through the step
            EXPECT_GT(angle, previous[k]) << "leaflet " << k << " does not open at step " << n;
            EXPECT_GT(valve.hinges->rate(k), 0.0);
          }
          opened[k] = true;
        } else {
          ASSERT_FALSE(opened[k]) << "leaflet " << k << " closed again under forward flow at step " << n;
        }
      }
      previous[k] = angle;
      lock_before[k] = valve.hinges->lock(k);
    }
  }
  for (int k = 0; k < n_leaflets; ++k) {
    EXPECT_TRUE(opened[k]) << "leaflet " << k << " was never released from the closed stop";
    EXPECT_TRUE(locked[k]) << "leaflet " << k << " never reached the opening stop";
  }
  const nlohmann::json events = valve.hinges->events();
  for (const auto& name : {"leaflet_1", "leaflet_2"}) {
    ASSERT_EQ(events.at(name).size(), 3u) << name;  // locked closed at the start, released, locked open
    EXPECT_EQ(events.at(name)[1].at("event"), "release");
    EXPECT_EQ(events.at(name)[1].at("time").get<double>(), 0.0);  // at the cycle start
    EXPECT_EQ(events.at(name).back().at("stop"), "open");
    EXPECT_EQ(events.at(name).back().at("event"), "lock");
  }
}
