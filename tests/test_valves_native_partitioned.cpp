// The native valve in 2D (benchmarks/cases/valves/native-2d.yaml) under the partitioned
// IQN-ILS coupling on a very coarse mesh, a few steps of the cardiac inflow's rise: the coupling
// converges each step, the leaflets open further with the flow, and the valve
// quantities of the unified run are in each step's row with their meaning (d_min no more than
// the closing segment's length, the inflow through the inlet, a positive pressure drop). With
// a contact threshold larger than the orifice the valve closes after the first step: the
// fluid cells under the closing segment are then held at rest, nothing flows across it, and
// the solid's tips stay where they were when it closed.
#include "core/case_file.hpp"
#include "core/run_record.hpp"
#include "coupling/partitioned_stepper.hpp"
#include "fluid/boundary_conditions.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>

using namespace fsilab;
using coupling::InterfaceVector;

namespace {

// The case's cardiac inflow rises as sin(pi t / (2 peak_time)) to its peak at 0.1 s.
constexpr double kPeriod = 0.2;  // s: 2 peak_time
constexpr double kDt = 0.002;    // s

CaseFile coarse_case(const std::string& name, const std::string& threshold) {
  const std::string dir = std::string(FSILAB_TEST_OUTPUT_DIR) + "/" + name;
  return load_case(std::string(FSILAB_SOURCE_DIR) + "/benchmarks/cases/valves/native-2d.yaml",
                   {{"strategy", "iqn-ils", "test"},
                    {"geometry.parameters.h", "0.004", "test"},
                    {"geometry.parameters.h_valve", "0.003", "test"},
                    {"geometry.parameters.h_leaflet", "0.0008", "test"},
                    {"fem.degree", "1", "test"},
                    {"time.dt", std::to_string(kDt), "test"},
                    {"valve.contact_threshold", threshold, "test"},
                    {"coupling.convergence.relative_tolerance", "1e-6", "test"},
                    {"output.directory", dir, "test"}});
}

std::map<std::string, double> by_name(const StepQuantities& q) {
  std::map<std::string, double> m;
  for (const auto& [name, value] : q) m[name] = value;
  return m;
}

/// The mean outward displacement of the solid's interface vertices, u_y sign(Y): the upper
/// leaflet (Y > 0) opening upwards, the lower one downwards (collective).
double mean_opening_displacement(const coupling::PartitionedProblem& p) {
  InterfaceVector x = p.interface->new_vector();
  p.structure->interface_motion(x);
  const std::vector<int>& vertices = p.interface->solid_vertices();
  double sum[2] = {0.0, 0.0}, all[2] = {0.0, 0.0};
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    sum[0] += x.local()[static_cast<Eigen::Index>(2 * i + 1)] * std::copysign(1.0, p.solid_mesh.vertex(vertices[i])[1]);
    sum[1] += 1.0;
  }
  MPI_Allreduce(sum, all, 2, MPI_DOUBLE, MPI_SUM, p.fluid_mesh.comm);
  return all[0] / all[1];
}

}  // namespace

TEST(ValvesNativePartitioned, IqnIlsConvergesAndTheLeafletsOpenWithTheFlow) {
  const CaseFile c = coarse_case("open", "5e-4");
  RunRecord record(MPI_COMM_WORLD, c.settings.at("output").at("directory").get<std::string>());
  coupling::PartitionedProblem problem(c.settings, record);
  coupling::PartitionedStepper stepper(problem, record);
  const int max_iterations = c.settings.at("coupling").at("convergence").value("max_iterations", 100);
  const std::vector<int> inlet = fluid::facet_tags(problem.fluid_mesh, {"inlet"});
  double previous_opening = 0.0;
  for (long n = 1; n <= 3; ++n) {
    const double t = n * kDt;
    StepReport row;
    StepQuantities quantities;
    stepper.advance(n, t, kDt, row, quantities);  // throws Diverged when the coupling fails
    EXPECT_LT(row.iterations.coupling, max_iterations);
    auto q = by_name(quantities);
    for (const char* name :
         {"d_min", "contact", "opening_area", "flow_rate", "pressure_drop", "von_mises_1", "von_mises_2"})
      ASSERT_TRUE(q.count(name)) << name << " missing from step " << n;
    // The plug inflow through the 40 mm inlet, less its corner nodes' share (held by the walls).
    const double plug = 0.04 * std::sin(M_PI * t / kPeriod);
    EXPECT_GT(q["flow_rate"], 0.85 * plug) << "step " << n;
    EXPECT_LE(q["flow_rate"], plug * (1.0 + 1e-9)) << "step " << n;
    EXPECT_GT(q["pressure_drop"], 0.0) << "the accelerating flow is driven from the ventricle, step " << n;
    EXPECT_EQ(q["contact"], 0.0);
    EXPECT_LE(q["d_min"], q["opening_area"] + 1e-12) << "the tips are leaflet vertices, step " << n;
    EXPECT_GT(q["d_min"], 0.03);  // open: about 2 R_S apart
    EXPECT_GT(q["von_mises_1"], 0.0);
    EXPECT_GT(q["von_mises_2"], 0.0);
    // The pressure drop across each leaflet (ventricle inside, sinus outside) opens it further.
    const double opening = mean_opening_displacement(problem);
    EXPECT_GT(opening, previous_opening) << "the leaflets open with the flow, step " << n;
    previous_opening = opening;
    EXPECT_NEAR(-problem.fluid->flow_rate(inlet), q["flow_rate"], 1e-15);
  }
}

TEST(ValvesNativePartitioned, ForcedContactHoldsTheClosingCellsAtRest) {
  const CaseFile c = coarse_case("closed", "1.0");  // m: larger than the orifice, so it closes at once
  RunRecord record(MPI_COMM_WORLD, c.settings.at("output").at("directory").get<std::string>());
  coupling::PartitionedProblem problem(c.settings, record);
  coupling::PartitionedStepper stepper(problem, record);
  const coupling::PartitionedValve& valve = *stepper.valve();
  ASSERT_GT(valve.num_plug_cells(), 0);
  const std::vector<int> closing = fluid::facet_tags(problem.fluid_mesh, {"closing"});
  const Mesh& mesh = problem.fluid_mesh;
  const FunctionSpace& V = problem.fluid->space();
  std::vector<double> plug_at_close, solid_at_close;
  double moved_at_close = 0.0;
  for (long n = 1; n <= 3; ++n) {
    StepReport row;
    StepQuantities quantities;
    stepper.advance(n, n * kDt, kDt, row, quantities);
    auto q = by_name(quantities);
    EXPECT_EQ(q["contact"], 1.0) << "step " << n;
    EXPECT_EQ(q["opening_area"], 0.0);
    std::vector<double> plug;
    for (int v : valve.plug_vertices()) plug.insert(plug.end(), mesh.vertex(v), mesh.vertex(v) + 2);
    InterfaceVector x = problem.interface->new_vector();
    problem.structure->interface_motion(x);
    const std::vector<double> solid(x.local().data(), x.local().data() + x.local().size());
    if (n == 1) {  // it closed at the end of step 1: from here on the plug is held
      plug_at_close = plug;
      solid_at_close = solid;
      moved_at_close = mean_opening_displacement(problem);
      continue;
    }
    EXPECT_EQ(plug, plug_at_close) << "the plug's vertices stay where they were, step " << n;
    auto w = problem.fluid->solution().getData(0);
    for (int v : valve.plug_vertices()) {
      const int node = V.vertex_node(v);
      if (node >= V.num_owned_nodes()) continue;
      EXPECT_EQ(w[node * 3], 0.0) << "step " << n;
      EXPECT_EQ(w[node * 3 + 1], 0.0) << "step " << n;
    }
    EXPECT_EQ(problem.fluid->flow_rate(closing), 0.0) << "nothing crosses the closing segment, step " << n;
    // The interface vertices the plug touches (the tips) are held; the rest of each leaflet moves.
    int held = 0, moving = 0;
    for (std::size_t i = 0; i < solid.size(); i += 2) {
      if (solid_at_close[i] == 0.0 && solid_at_close[i + 1] == 0.0) continue;  // clamped at the annulus
      const bool same = solid[i] == solid_at_close[i] && solid[i + 1] == solid_at_close[i + 1];
      (same ? held : moving) += 1;
    }
    EXPECT_GE(held, 2) << "step " << n;
    EXPECT_GT(moving, held) << "step " << n;
    EXPECT_NE(mean_opening_displacement(problem), moved_at_close);
  }
}
