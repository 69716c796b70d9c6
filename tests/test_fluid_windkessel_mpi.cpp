// The three-element Windkessel outlet (fluid/windkessel.hpp, fluid/windkessel_outlet.hpp).
//
// The 0D model against its exact solution. With y = p_c - p_distal and lambda = 1/(R_d C),
// C y' + y/R_d = Q is linear and first order; for Q = Q0 sin(w t) and y(0) = y0,
//   y(t) = (y0 - B) e^(-lambda t) + A sin(w t) + B cos(w t),
//   A = (Q0/C) lambda / (lambda^2 + w^2),  B = -(Q0/C) w / (lambda^2 + w^2),
// and p_out = p_distal + y + R_p Q. The trapezoidal steps converge to it at order 2; for a
// constant Q the steady state (R_p + R_d) Q + p_distal is a fixed point of every step.
//
// The outlet on a flow: a channel of height H with plug inflow U(t) and symmetry lines as
// walls, whose exact flow is uniform, u = U(t) e_x, so that the outlet's flow rate is U(t) H.
// The Windkessel closes the outlet: the pressure it imposes each step is the 0D model fed with
// the flow rates the solver computed, to round-off, and with a steady inflow the outlet's
// pressure (the model's and the fluid's own at the outlet nodes) tends to (R_p + R_d) U H + p_distal.
#include "core/gmsh_io.hpp"
#include "core/partition.hpp"
#include "fluid/boundary_conditions.hpp"
#include "fluid/navier_stokes.hpp"
#include "fluid/windkessel.hpp"
#include "fluid/windkessel_outlet.hpp"

#include "support/distributed_square.hpp"
#include "support/windkessel_channel.hpp"
#include "support/world.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

using namespace fsilab;
using namespace fsilab::fluid;

namespace {

WindkesselSettings model_settings() {
  WindkesselSettings s;
  s.R_p = 0.1;
  s.C = 0.2;
  s.R_d = 1.0;
  s.p_distal = 0.5;
  s.p0 = 2.0;
  return s;
}

// The exact p_out of Q = Q0 sin(w t) from p_c(0) = p0.
double exact_outlet_pressure(const WindkesselSettings& s, double Q0, double w, double t) {
  const double lambda = 1.0 / (s.R_d * s.C), den = lambda * lambda + w * w;
  const double A = Q0 / s.C * lambda / den, B = -Q0 / s.C * w / den;
  const double y = (s.p0 - s.p_distal - B) * std::exp(-lambda * t) + A * std::sin(w * t) + B * std::cos(w * t);
  return s.p_distal + y + s.R_p * Q0 * std::sin(w * t);
}

// Largest |p_out - exact| at the step points of N steps over [0, 1].
double model_error(int N) {
  const WindkesselSettings s = model_settings();
  const double Q0 = 1.0, w = 3.0 * M_PI, k = 1.0 / N;
  Windkessel model(s, 0.0);
  double error = std::abs(model.outlet_pressure() - exact_outlet_pressure(s, Q0, w, 0.0));
  for (int n = 1; n <= N; ++n) {
    const double t = n * k;
    error = std::max(error, std::abs(model.advance(Q0 * std::sin(w * t), k) - exact_outlet_pressure(s, Q0, w, t)));
  }
  return error;
}

constexpr double H = test::channel_H, L = test::channel_L, U = test::channel_U;

Mesh channel(double h) { return test::windkessel_channel(h); }

FluidParameters valve_flow(Waveform waveform) { return test::windkessel_flow(waveform, true); }

// What each step of a channel run gives: its end time, the outlet's flow rate, the pressure
// the step imposed, the Windkessel's p_out after it, and the largest distance of the fluid's
// pressure at the outlet nodes from the imposed one.
struct Series {
  std::vector<double> t, Q, imposed, p_out, fluid_offset;
};

double outlet_pressure_offset(const NavierStokes& ns, int outlet, double imposed) {
  const Mesh& mesh = ns.mesh();
  la::Vector ghosted(ns.space().overlap_map());
  ns.space().to_ghosted(ns.solution(), ghosted);
  auto x = ghosted.getData(0);
  double offset = 0.0;
  for (int f = 0; f < mesh.num_facets(); ++f)
    if (mesh.facet_marker[f] == outlet)
      for (int i = 0; i < mesh.dim; ++i) {
        const int node = ns.space().vertex_node(mesh.facets[static_cast<std::size_t>(f) * mesh.dim + i]);
        offset = std::max(offset, std::abs(x[node * (mesh.dim + 1) + mesh.dim] - imposed));
      }
  return test::max_over(offset);
}

// With `initial_flow`, the run starts from the uniform flow U e_x (the Windkessel from its flow
// rate), else from rest.
Series march(const FluidParameters& p, double dt, int steps, bool initial_flow = false) {
  Mesh mesh = channel(0.25);  // the uniform flow is exact on any mesh
  NavierStokes ns(mesh, p, test::direct_solver());
  if (initial_flow) {
    auto x = ns.solution().getDataNonConst(0);
    for (int n = 0; n < ns.space().num_owned_nodes(); ++n) x[n * 3] = U;
  }
  add_case_conditions(ns);
  const std::vector<int> outlet = facet_tags(mesh, {"right"});
  Series s;
  for (int n = 1; n <= steps; ++n) {
    const double t = n * dt, imposed = ns.windkessel()->outlet_pressure();
    ns.step(t, dt);
    s.t.push_back(t);
    s.Q.push_back(ns.flow_rate(outlet));
    s.imposed.push_back(imposed);
    s.p_out.push_back(ns.windkessel()->outlet_pressure());
    s.fluid_offset.push_back(outlet_pressure_offset(ns, outlet[0], imposed));
  }
  return s;
}

}  // namespace

TEST(Windkessel, ConvergesAtSecondOrderToTheExactSolutionOfASineFlow) {
  std::vector<double> errors;
  for (int N : {40, 80, 160, 320}) errors.push_back(model_error(N));
  if (test::world_rank() == 0)
    std::printf("  max |p_out - exact| at N = 40, 80, 160, 320: %.3e %.3e %.3e %.3e\n", errors[0], errors[1], errors[2],
                errors[3]);
  for (std::size_t i = 1; i < errors.size(); ++i) {
    const double order = std::log2(errors[i - 1] / errors[i]);
    EXPECT_GE(order, 1.9) << "N = " << 40 * (1 << i) << ", errors " << errors[i - 1] << " -> " << errors[i];
    EXPECT_LE(order, 2.1) << "N = " << 40 * (1 << i);
  }
  EXPECT_LT(errors.back(), 1e-4);
}

TEST(Windkessel, ConstantFlowHoldsAndReachesTheSteadyPressure) {
  WindkesselSettings s = model_settings();
  const double Q = 3.0, steady = (s.R_p + s.R_d) * Q + s.p_distal;
  // From the steady state every step stays there.
  s.p0 = s.R_d * Q + s.p_distal;
  Windkessel held(s, Q);
  EXPECT_NEAR(held.outlet_pressure(), steady, 1e-15 * steady);
  for (int n = 0; n < 50; ++n) EXPECT_NEAR(held.advance(Q, 0.01), steady, 1e-14 * steady);
  // From p_c = 0 it gets there within the decay of e^(-t / (R_d C)): 10 time constants.
  s.p0 = 0.0;
  Windkessel filling(s, Q);
  double p = 0.0;
  for (int n = 0; n < 200; ++n) p = filling.advance(Q, 0.01);
  EXPECT_NEAR(p, steady, 1e-4 * steady);
  EXPECT_NEAR(p, held.steady_pressure(Q), 1e-4 * steady);
}

TEST(WindkesselOutlet, RedoingAStepStartsAgainFromItsBeginning) {
  WindkesselOutlet outlet(model_settings(), 0.0);
  outlet.begin_step(0.1, 0.1);
  outlet.end_step(5.0);  // a first coupling pass
  const double imposed = outlet.applied_pressure();
  outlet.begin_step(0.1, 0.1);  // the step again
  EXPECT_EQ(outlet.applied_pressure(), imposed);
  outlet.end_step(1.0);
  Windkessel direct(model_settings(), 0.0);
  EXPECT_EQ(outlet.outlet_pressure(), direct.advance(1.0, 0.1));
  outlet.begin_step(0.2, 0.1);  // the next step starts where the last pass ended
  EXPECT_EQ(outlet.applied_pressure(), outlet.outlet_pressure());
  EXPECT_THROW(outlet.begin_step(0.4, 0.1), std::logic_error);
}

TEST(FluidWindkessel, ImposesTheModelDrivenByTheComputedFlowRate) {
  const FluidParameters p = valve_flow(Waveform::cardiac);
  const double dt = 0.01;
  const Series s = march(p, dt, 40);  // one cycle of 0.4 s: ejection, backflow, diastole
  Windkessel model(p.windkessel, 0.0);
  double previous = model.outlet_pressure();
  for (std::size_t n = 0; n < s.t.size(); ++n) {
    // Uniform flow: the outlet's flow rate is the inflow's U(t) H.
    EXPECT_NEAR(s.Q[n], U * H * p.inflow.value(s.t[n]), 1e-9) << "t = " << s.t[n];
    // The step imposed p_out of the step before (explicit), and p_out is the 0D model's.
    EXPECT_EQ(s.imposed[n], previous) << "t = " << s.t[n];
    const double p_model = model.advance(s.Q[n], dt);
    EXPECT_EQ(s.p_out[n], p_model) << "t = " << s.t[n];
    previous = s.p_out[n];
  }
  // The cycle did something: the pressure rose in systole and fell back in diastole.
  const double highest = *std::max_element(s.p_out.begin(), s.p_out.end());
  EXPECT_GT(highest, 1250.0);
  EXPECT_LT(s.p_out.back(), 0.5 * (highest + p.windkessel.p_distal));
}

TEST(FluidWindkessel, SteadyInflowTendsToTheResistancesTimesTheFlowRate) {
  // From the uniform flow itself, which a steady inflow keeps: the discrete solution is u = U,
  // P = the imposed p_out in every step (a started flow, as Crank–Nicolson would oscillate
  // between 2 U and 0 at the inlet from rest under an impulsive inflow).
  const FluidParameters p = valve_flow(Waveform::constant);
  const Series s = march(p, 0.01, 60, true);  // 12 time constants R_d C
  const double steady = (p.windkessel.R_p + p.windkessel.R_d) * U * H + p.windkessel.p_distal;  // 1550 Pa
  for (std::size_t n = 0; n < s.t.size(); ++n) {
    EXPECT_NEAR(s.Q[n], U * H, 1e-10) << "t = " << s.t[n];
    // The fluid's own pressure at the outlet is the imposed one: sigma n = -p_out n holds
    // nodally for the uniform flow.
    EXPECT_LT(s.fluid_offset[n], 1e-9 * steady) << "t = " << s.t[n];
  }
  // p_c relaxes to R_d Q + p_distal by the trapezoid's factor r = (C/k - 1/(2 R_d)) / (C/k +
  // 1/(2 R_d)) per step, r^n ~ e^(-t/(R_d C)).
  const double a = p.windkessel.C / 0.01, b = 0.5 / p.windkessel.R_d, r = (a - b) / (a + b);
  const double start = p.windkessel.p0 - (p.windkessel.R_d * U * H + p.windkessel.p_distal);  // -300 Pa
  for (std::size_t n = 0; n < s.t.size(); ++n)
    EXPECT_NEAR(s.p_out[n], steady + start * std::pow(r, n + 1.0), 1e-11 * steady) << "t = " << s.t[n];
  EXPECT_NEAR(s.p_out.back(), steady, 1e-5 * steady);
}
