// The case-file keys of the fluid solver (fluid/): its section of the schema.
// Read by fluid/fluid_parameters.cpp; the method is DESIGN §3.1 (the paper's eq. (13)-(14)).
#include "core/case_schema.hpp"

namespace fsilab {

void add_fluid_keys(Schema& s) {
  using nlohmann::json;
  s.section("fluid")
      .only_when("problem", {"fluid", "fsi"})
      .describe("incompressible Navier-Stokes, P1-P1 GLS, cG(1)cG(0), ALE");
  s.number("fluid.rho").require().greater_than(0).in_unit("kg/m^3").describe("density");
  s.number("fluid.mu").require().greater_than(0).in_unit("Pa s").describe("dynamic viscosity");
  s.string("fluid.viscous_form")
      .default_to("symmetric")
      .one_of({"symmetric", "laplacian"})
      .describe(
          "symmetric: (2 mu eps(u), eps(v)), the paper's (6); laplacian: (mu grad u, grad v), "
          "whose do-nothing outflow is the benchmarks' mu du/dn - p n = 0");
  s.boolean("fluid.steady")
      .default_to(false)
      .describe("solve the steady equations (Newton) instead of marching in time");
  s.number("fluid.steady_k")
      .greater_than(0)
      .default_to(0.01)
      .in_unit("s")
      .describe(
          "steady mode: the time step k in delta1, so that the steady solution is the state "
          "pseudo-time marching with step k converges to");

  s.section("fluid.stabilization")
      .describe(
          "delta1 = kappa1/rho (k^-2 + |U-M|^2/h^2 + (kappa_nu nu/h^2)^2)^-1/2, delta2 = kappa2 rho h |U| (eq. 14)");
  s.number("fluid.stabilization.kappa1").at_least(0).default_to(1.0).describe("GLS (SUPG/PSPG) factor");
  s.number("fluid.stabilization.kappa2").at_least(0).default_to(1.0).describe("grad-div factor");
  s.number("fluid.stabilization.kappa_nu")
      .at_least(0)
      .default_to(0.0)
      .describe(
          "viscous limit in delta1: adds (kappa_nu nu/h^2)^2 under the root; 0 is the paper's "
          "delta1, ~4 restores the optimal rates where viscosity dominates");

  s.section("fluid.nonlinear").describe("the nonlinear iteration of each step");
  s.string("fluid.nonlinear.method")
      .default_to("newton")
      .one_of({"newton", "picard"})
      .describe("newton (convection linearized exactly; delta frozen) or picard (fixed point)");
  s.number("fluid.nonlinear.tolerance")
      .greater_than(0)
      .default_to(1e-8)
      .describe("stop when the relative increments of velocity and pressure are below this");
  s.integer("fluid.nonlinear.max_iterations")
      .at_least(1)
      .default_to(25)
      .describe("a step that has not converged by then stops the run as diverged");
  s.number("fluid.nonlinear.refactor_contraction")
      .default_to(0.0)
      .at_least(0)
      .below(1)
      .describe(
          "0: a new factorization each iteration; in (0, 1): reuse the factorization (across iterations, "
          "coupling passes and steps of the same dt) while each iteration shrinks the increment by this "
          "factor, refactor when it does not (a restart then equals the whole run to the iteration's tolerance, "
          "not to round-off)");

  s.section("fluid.inflow").optional().describe("Dirichlet inflow u = profile(x) waveform(t) e_x");
  s.string_list("fluid.inflow.boundaries").require().describe("facet groups of the inlet");
  s.string("fluid.inflow.profile")
      .default_to("parabolic")
      .one_of({"parabolic", "plug"})
      .describe("parabolic: 1.5 Ubar 4 s(1-s) across the inlet; plug: Ubar");
  s.number("fluid.inflow.mean_velocity").require().in_unit("m/s").describe("mean inflow velocity Ubar");
  s.string("fluid.inflow.waveform")
      .default_to("constant")
      .one_of({"constant", "cosine-ramp", "sine"})
      .describe("cosine-ramp: (1 - cos(pi t/T))/2 for t < T, then 1; sine: sin(pi t/T)");
  s.number("fluid.inflow.period").greater_than(0).default_to(2.0).in_unit("s").describe("T of the waveform");

  s.section("fluid.traction")
      .optional()
      .describe(
          "pressure-driven boundary: the traction -p(t) n (n outward), i.e. sigma n = -p n with "
          "the symmetric viscous form, mu du/dn - p n = -p n with the laplacian one");
  s.string_list("fluid.traction.boundaries").require().describe("facet groups where the pressure acts");
  s.number("fluid.traction.pressure").require().in_unit("Pa").describe("p while the pulse is on");
  s.string("fluid.traction.waveform")
      .default_to("constant")
      .one_of({"constant", "step"})
      .describe("constant: p; step: p for t <= duration, then linearly to 0 over ramp, then 0");
  s.number("fluid.traction.duration")
      .at_least(0)
      .require_when("fluid.traction.waveform", {"step"})
      .in_unit("s")
      .describe("step: how long the full pressure acts");
  s.number("fluid.traction.ramp")
      .at_least(0)
      .default_to(0.0)
      .in_unit("s")
      .describe("step: duration of the linear ramp down after it (0: a jump)");

  s.string_list("fluid.no_slip").require().describe("facet groups with u = 0 (walls, body)");
  s.string_list("fluid.symmetry")
      .default_to(json::array())
      .describe(
          "symmetry lines (planes): straight facet groups normal to a coordinate axis, where "
          "u.n = 0 and the tangential traction is zero");
  s.string_list("fluid.flow_rate")
      .default_to(json::array())
      .describe(
          "facet groups whose volume flow rate int u.n ds (n outward: an inlet's is negative; "
          "per unit depth in 2D) is reported as Q_<group>");
  s.string_list("fluid.outflow")
      .default_to(json::array())
      .describe("do-nothing (natural) boundaries; listed so that a misspelt group is caught");
  s.string_list("fluid.body")
      .default_to(json::array())
      .describe("facet groups of the body whose force (drag, lift) is reported, by the residual form");
  s.number("fluid.body_diameter")
      .only_when("fluid.inflow")
      .greater_than(0)
      .in_unit("m")
      .describe("D, for the coefficients c_D = 2 F_D/(rho Ubar^2 D), c_L (reported when given; Ubar is the inflow's)");
  s.number_list("fluid.pressure_points").describe("x1 y1 [z1] x2 y2 [z2]: report dp = p(x1) - p(x2)");
  s.free_section("fluid.reference")
      .describe(
          "reference values: name: value (steady), name: [mean, amplitude, frequency] "
          "(periodic), name_max / t_name_max (maxima), St; errors are reported against them");
  s.string("fluid.reference_source").default_to("").describe("where the reference values come from");
}

}  // namespace fsilab
