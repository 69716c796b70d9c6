// The bileaflet mechanical valve in 3D (benchmarks/cases/valves/bmhv-3d.yaml) on a very coarse
// mesh, a few steps of forward flow under each model:
// * rigid discs under IQN-ILS: each step's angular acceleration is the fluid's moment about the
//   hinge axis over the inertia (I theta'' = M, the moment from the fluid's own residual-form
//   forces at its moved mesh), the inertia is rho_s times the half disc's second moment about
//   the axis, the discs open, and the interface vertices on each axis stay where they are;
// * stiff elastic discs in the unified continuum: the vertices on each hinge chord do not move,
//   each disc turns as a rigid body about its axis (its vertices keep their distances to the
//   axis and their positions along it to 1e-6 of the disc), and the discs open.
#include "core/case_file.hpp"
#include "core/linear_solver.hpp"
#include "core/mesh_source.hpp"
#include "core/run_record.hpp"
#include "coupling/hinged_stepper.hpp"
#include "fluid/boundary_conditions.hpp"
#include "solid/hinge_axis.hpp"
#include "solid/solid_case.hpp"
#include "unified/hinge_constraint.hpp"
#include "unified/unified_continuum.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using namespace fsilab;

namespace {

constexpr double kDegree = M_PI / 180.0;
constexpr double kDt = 0.002;
constexpr int kSteps = 3;

CaseFile coarse_case(const std::string& strategy) {
  const std::string dir = std::string(FSILAB_TEST_OUTPUT_DIR) + "/bmhv_3d_" + strategy;
  return load_case(std::string(FSILAB_SOURCE_DIR) + "/benchmarks/cases/valves/bmhv-3d.yaml",
                   {{"strategy", strategy, "test"},
                    {"geometry.parameters.h", "0.006", "test"},
                    {"geometry.parameters.h_leaflet", "0.0015", "test"},
                    {"geometry.parameters.h_distance", "0.004", "test"},
                    {"time.dt", std::to_string(kDt), "test"},
                    {"coupling.convergence.relative_tolerance", "1e-8", "test"},
                    {"output.directory", dir, "test"}});
}

solid::HingeAxis axis_of(const coupling::RigidLeafletGeometry& g) { return {g.hinge, g.axis}; }

/// The fluid's moment about leaflet k's axis, positive opening: the nodal forces on its
/// interface vertices (minus the fluid residual's velocity rows) at the fluid mesh's positions.
double fluid_moment(const coupling::HingedProblem& p, int k) {
  const solid::HingeAxis mine = axis_of(p.leaflets->leaflet(k).geometry());
  const solid::HingeAxis other = axis_of(p.leaflets->leaflet(1 - k).geometry());
  auto r = p.fluid->residual().getData(0);
  double m = 0.0;
  for (int v : p.interface->fluid_owned_vertices()) {
    const double* x = p.fluid_mesh.vertex(v);
    if (mine.distance(x, 3) > other.distance(x, 3)) continue;  // the other disc's vertex
    const int node = p.fluid->space().vertex_node(v);
    m += mine.moment(mine.lever(x, 3), {-r[node * 4], -r[node * 4 + 1], -r[node * 4 + 2]});
  }
  double total = 0.0;
  MPI_Allreduce(&m, &total, 1, MPI_DOUBLE, MPI_SUM, p.fluid_mesh.comm);
  return p.leaflets->leaflet(k).geometry().opening_sense * total;
}

}  // namespace

TEST(ValvesBmhv3d, RigidDiscsOpenByTheFluidMomentAboutTheirAxes) {
  const CaseFile c = coarse_case("iqn-ils");
  RunRecord record(MPI_COMM_WORLD, c.settings.at("output").at("directory").get<std::string>());
  coupling::HingedProblem problem(c.settings, record);
  // The half disc's second moment about its axis: about its diameter rho t pi r^4 / 8, moved
  // by the parallel axis rule from the diameter to the centroid (4 r / 3 pi behind it) and on to
  // the axis (r - offset behind it); the arc's chords and the thickness' own t^2/12 aside.
  const double r = 0.0075, t = 0.0008, offset = 0.002, rho = 1000.0;
  const double mass = rho * t * M_PI * r * r / 2, d = 4 * r / (3 * M_PI);
  const double expected = rho * t * M_PI * std::pow(r, 4) / 8 - mass * d * d + mass * std::pow(r - offset - d, 2);
  for (int k = 0; k < 2; ++k) EXPECT_NEAR(problem.inertia[k] / expected, 1.0, 0.03) << "leaflet " << k;

  coupling::HingedStepper stepper(problem, record);
  std::vector<double> previous_angle(2), previous_rate(2, 0.0);
  for (int k = 0; k < 2; ++k) previous_angle[k] = problem.leaflets->leaflet(k).leaflet().angle();
  for (long n = 1; n <= kSteps; ++n) {
    StepReport row;
    StepQuantities quantities;
    stepper.advance(n, n * kDt, kDt, row, quantities);
    for (int k = 0; k < 2; ++k) {
      const solid::HingedLeaflet& l = problem.leaflets->leaflet(k).leaflet();
      ASSERT_EQ(l.stop(), solid::Stop::none) << "leaflet " << k << " step " << n;
      EXPECT_GT(l.angle(), previous_angle[k]) << "leaflet " << k << " does not open at step " << n;
      const double lhs = l.settings().inertia * (l.angular_velocity() - previous_rate[k]) / kDt;
      const double rhs = fluid_moment(problem, k);
      EXPECT_GT(rhs, 0.0);
      EXPECT_NEAR(lhs, rhs, 1e-6 * std::abs(rhs)) << "leaflet " << k << " step " << n;
      previous_angle[k] = l.angle();
      previous_rate[k] = l.angular_velocity();
    }
  }
  // The fluid mesh's interface vertices on an axis have not moved from the drawn mesh.
  int on_axis = 0;
  for (int k = 0; k < 2; ++k) {
    const solid::HingeAxis axis = axis_of(problem.leaflets->leaflet(k).geometry());
    for (int v : problem.interface->fluid_owned_vertices())
      if (axis.distance(problem.fluid_mesh.vertex(v), 3) < 1e-9) ++on_axis;
  }
  EXPECT_GE(on_axis, 4);  // the chords' ends, on each disc's rim
  record.finish(RunStatus::completed);
}

TEST(ValvesBmhv3d, StiffDiscsTurnRigidlyAboutTheirHeldAxes) {
  const nlohmann::json settings = coarse_case("unified").settings;
  Mesh mesh = load_mesh(settings.at("geometry"), MPI_COMM_WORLD);
  const int solid_tag = mesh.names.cell_tag("solid");
  std::vector<char> solid;
  for (int c = 0; c < mesh.num_cells(); ++c) solid.push_back(mesh.cell_marker[c] == solid_tag);
  const fluid::FluidParameters fp = fluid::fluid_parameters_from_json(settings.at("fluid"));
  const solid::SolidCase sc = solid::read_solid_case(settings);
  unified::UnifiedSettings us;
  us.solid_incompressible = true;
  unified::UnifiedContinuum uc(mesh, solid, fp, unified::SolidMaterial{sc.material, sc.density, sc.gravity}, us,
                               fluid::facet_tags(mesh, {"inlet", "outlet", "wall"}),
                               solver_parameters_from_json(settings.at("solver")));
  uc.add_velocity_condition(fluid::inflow_condition(mesh, fp.inflow));
  uc.add_velocity_condition(fluid::no_slip_condition(mesh, fp.no_slip));
  unified::HingeConstraint hinges(uc, settings.at("hinges"));

  struct Reference {
    std::vector<double> across, along;
    std::vector<std::array<double, 3>> axis_points;
  };
  auto measure = [&](int k, std::vector<double>& across, std::vector<double>& along) {
    const solid::HingeAxis& a = hinges.axis(k);
    for (int v : hinges.vertices(k)) {
      const solid::Vector3 q = a.lever(mesh.vertex(v), 3);
      across.push_back(a.distance(mesh.vertex(v), 3));
      along.push_back(q[0] * a.direction[0] + q[1] * a.direction[1] + q[2] * a.direction[2]);
    }
  };
  std::vector<Reference> ref(2);
  std::vector<double> previous(2);
  for (int k = 0; k < 2; ++k) {
    EXPECT_NEAR(hinges.angle(k), 30.0, 1e-9) << "leaflet " << k << " does not start closed";
    measure(k, ref[k].across, ref[k].along);
    int global = static_cast<int>(hinges.axis_vertices(k).size());
    MPI_Allreduce(MPI_IN_PLACE, &global, 1, MPI_INT, MPI_SUM, mesh.comm);
    EXPECT_GE(global, 2) << "leaflet " << k << " has no axis to hold";
    for (int v : hinges.axis_vertices(k)) ref[k].axis_points.push_back({mesh.vertex(v)[0], mesh.vertex(v)[1], mesh.vertex(v)[2]});
    previous[k] = hinges.angle(k);
  }
  for (long n = 1; n <= kSteps; ++n) {
    const double t = n * kDt;
    uc.step(t, kDt);
    StepQuantities quantities;
    hinges.after_step(t, kDt, quantities);
    for (int k = 0; k < 2; ++k) {
      const auto& axis = hinges.axis_vertices(k);
      for (std::size_t i = 0; i < axis.size(); ++i)
        for (int a = 0; a < 3; ++a)
          EXPECT_EQ(mesh.vertex(axis[i])[a], ref[k].axis_points[i][a]) << "leaflet " << k << "'s axis moved at step " << n;
      std::vector<double> across, along;
      measure(k, across, along);
      double strain = 0.0;
      for (std::size_t i = 0; i < across.size(); ++i)
        strain = std::max({strain, std::abs(across[i] - ref[k].across[i]), std::abs(along[i] - ref[k].along[i])});
      EXPECT_LT(strain, 1e-6 * 0.0075) << "leaflet " << k << " does not turn as a rigid body at step " << n;
      // Released at the cycle start by the first step's trial (hinge_constraint.hpp), then free.
      EXPECT_EQ(hinges.lock(k), 0) << "leaflet " << k << " step " << n;
      EXPECT_GT(hinges.angle(k), previous[k]) << "leaflet " << k << " does not open at step " << n;
      EXPECT_GT(hinges.rate(k), 0.0);
      previous[k] = hinges.angle(k);
    }
  }
}
