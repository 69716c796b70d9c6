// The Windkessel outlet under the unified continuum (unified/boundary_traction.hpp), on a
// fluid-only mesh (no solid cell), stepped as unified/run_unified.cpp steps it: before each
// step the outlet's pressure p_out of the step before, after it the 0D model advanced with
// the continuum's flow rate through the outlet.
// * with no-slip walls (a developing flow, a pressure field that the outlet traction shapes)
//   the continuum is the fluid solver with its own Windkessel outlet: the two give the same
//   flow and the same outlet pressures, to the iterations' tolerance;
// * the pressures imposed are the 0D model fed with the continuum's flow rates, to round-off;
// * with symmetry walls and a steady inflow from the uniform flow, the continuum's pressure
//   at the outlet nodes is the imposed one and tends to (R_p + R_d) U H + p_distal.
#include "core/gmsh_io.hpp"
#include "core/partition.hpp"
#include "fluid/boundary_conditions.hpp"
#include "fluid/navier_stokes.hpp"
#include "fluid/windkessel_outlet.hpp"
#include "solid/material.hpp"
#include "unified/unified_continuum.hpp"

#include "support/distributed_square.hpp"
#include "support/windkessel_channel.hpp"
#include "support/world.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

using namespace fsilab;
using namespace fsilab::fluid;

namespace {

constexpr double H = test::channel_H, L = test::channel_L, U = test::channel_U;

Mesh channel() { return test::windkessel_channel(0.25); }

FluidParameters valve_flow(Waveform waveform, bool slip) { return test::windkessel_flow(waveform, slip); }

// The fluid-only continuum with the case's conditions and its Windkessel, stepped as
// run_unified steps it.
class ContinuumChannel {
 public:
  ContinuumChannel(const FluidParameters& p, bool initial_flow)
      : mesh_(channel()),
        uc_(mesh_, std::vector<char>(mesh_.num_cells(), 0), p, {solid::make_material("stvk", 1.0, 1.0), 1.0, {}},
            settings(), facet_tags(mesh_, {"left", "right", "bottom", "top"}), test::direct_solver()),
        outlet_tags_(facet_tags(mesh_, {"right"})) {
    uc_.add_velocity_condition(inflow_condition(mesh_, p.inflow));
    for (const std::string& g : p.symmetry) uc_.add_velocity_condition(no_slip_condition(mesh_, {g}), {1});
    uc_.add_velocity_condition(no_slip_condition(mesh_, p.no_slip));
    if (initial_flow) {
      auto x = uc_.solution().getDataNonConst(0);
      for (int n = 0; n < uc_.space().num_owned_nodes(); ++n) x[n * 3] = U;
    }
    outlet_ = std::make_unique<WindkesselOutlet>(p.windkessel, uc_.flow_rate(outlet_tags_));
  }

  /// The step to t; returns the pressure it imposed.
  double step(double t, double k) {
    outlet_->begin_step(t, k);
    const double imposed = outlet_->applied_pressure();
    uc_.set_boundary_pressure(outlet_tags_, imposed);
    uc_.step(t, k);
    outlet_->end_step(uc_.flow_rate(outlet_tags_));
    return imposed;
  }

  double flow_rate() const { return uc_.flow_rate(outlet_tags_); }
  double outlet_pressure() const { return outlet_->outlet_pressure(); }
  const unified::UnifiedContinuum& continuum() const { return uc_; }

  /// Largest |P - p| over the outlet's nodes.
  double outlet_offset(double p) const {
    la::Vector ghosted(uc_.space().overlap_map());
    uc_.space().to_ghosted(uc_.solution(), ghosted);
    auto x = ghosted.getData(0);
    double offset = 0.0;
    for (int f = 0; f < mesh_.num_facets(); ++f)
      if (mesh_.facet_marker[f] == outlet_tags_[0])
        for (int i = 0; i < 2; ++i)
          offset = std::max(offset, std::abs(x[uc_.space().vertex_node(mesh_.facets[2 * f + i]) * 3 + 2] - p));
    return test::max_over(offset);
  }

 private:
  static unified::UnifiedSettings settings() {
    unified::UnifiedSettings s;
    s.tolerance = 1e-11;
    return s;
  }

  Mesh mesh_;
  unified::UnifiedContinuum uc_;
  std::vector<int> outlet_tags_;
  std::unique_ptr<WindkesselOutlet> outlet_;
};

}  // namespace

TEST(UnifiedWindkessel, IsTheFluidSolversOutletAndTheModelOfItsFlowRate) {
  const FluidParameters p = valve_flow(Waveform::cardiac, false);
  ContinuumChannel unified(p, false);
  Mesh mesh = channel();
  NavierStokes ns(mesh, p, test::direct_solver());
  add_case_conditions(ns);
  Windkessel model(p.windkessel, 0.0);
  const double k = 0.01;
  double largest = 0.0;
  for (int n = 1; n <= 40; ++n) {  // one cycle
    const double t = n * k;
    const double imposed = unified.step(t, k);
    ns.step(t, k);
    EXPECT_EQ(imposed, model.outlet_pressure()) << "t = " << t;
    const double p_model = model.advance(unified.flow_rate(), k);
    EXPECT_EQ(unified.outlet_pressure(), p_model) << "t = " << t;
    EXPECT_NEAR(unified.outlet_pressure(), ns.windkessel()->outlet_pressure(), 1e-9 * p_model) << "t = " << t;
    largest = std::max(largest, unified.outlet_pressure());
  }
  // The same flow: the outlet traction means the same in both.
  la::Vector diff(ns.solution(), Teuchos::Copy);
  diff.update(-1.0, unified.continuum().solution(), 1.0);
  const double scale = ns.solution().normInf();
  EXPECT_GT(scale, 500.0);  // the pressure of the Windkessel
  EXPECT_LT(diff.normInf(), 1e-9 * scale);
  EXPECT_GT(largest, p.windkessel.p0 + 20.0);  // systole filled the compliance
}

TEST(UnifiedWindkessel, SteadyInflowTendsToTheResistancesTimesTheFlowRate) {
  const FluidParameters p = valve_flow(Waveform::constant, true);
  ContinuumChannel unified(p, true);
  const double steady = (p.windkessel.R_p + p.windkessel.R_d) * U * H + p.windkessel.p_distal;  // 1550 Pa
  const double k = 0.01;
  for (int n = 1; n <= 60; ++n) {  // 12 time constants R_d C
    const double imposed = unified.step(n * k, k);
    EXPECT_NEAR(unified.flow_rate(), U * H, 1e-10);
    EXPECT_LT(unified.outlet_offset(imposed), 1e-9 * steady) << "t = " << n * k;
  }
  EXPECT_NEAR(unified.outlet_pressure(), steady, 1e-5 * steady);
}
