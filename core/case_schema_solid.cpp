// The case-file keys of the solid solver (solid/): its section of the schema.
// Read by solid/solid_parameters.cpp; the method is DESIGN §3.2.
#include "core/case_schema.hpp"

namespace fsilab {

void add_solid_keys(Schema& s) {
  using nlohmann::json;
  s.section("solid")
      .only_when("problem", {"solid", "fsi"})
      .describe("total Lagrangian hyperelastic solid (P1/P2 displacement, Newton, load steps, dynamics)");
  s.string("solid.law")
      .default_to("stvk")
      .one_of({"stvk", "neo-hookean", "incompressible-neo-hookean"})
      .describe(
          "stvk: St. Venant-Kirchhoff (the Turek-Hron law); neo-hookean: compressible; "
          "incompressible-neo-hookean: isochoric neo-Hookean with the volumetric penalty "
          "kappa/2 (J-1)^2, kappa = lambda + 2 mu / 3 (nearly incompressible, displacement only)");
  s.number("solid.rho").default_to(1000.0).greater_than(0).in_unit("kg/m^3").describe("reference density");
  s.number("solid.mu").require().greater_than(0).in_unit("Pa").describe("shear modulus");
  s.number("solid.nu").at_least(0).below(0.5).describe("Poisson's ratio (or give lambda)");
  s.number("solid.lambda").at_least(0).in_unit("Pa").describe("first Lame parameter (or give nu)");
  s.exactly_one_of("solid", {"nu", "lambda"});
  s.number_list("solid.gravity")
      .in_unit("m/s^2")
      .describe("gravity vector, dim components; the body force is rho g per reference volume");
  s.string_list("solid.clamped").default_to(json::array({"clamp"})).describe("facet groups where u = 0");
  s.integer("solid.load_steps")
      .at_least(1)
      .default_to(1)
      .describe("static: the loads are applied in this many equal increments");
  s.string("solid.scheme")
      .default_to("static")
      .one_of({"static", "newmark", "midpoint", "generalized-alpha"})
      .describe(
          "static equilibrium, or a time scheme (needs time.dt, time.end): newmark = trapezoidal "
          "(beta 1/4, gamma 1/2), midpoint = generalized-alpha with rho_infinity 1 (forces at "
          "t_n+1/2), both energy-conserving in the linear case; generalized-alpha: Chung-Hulbert "
          "with numerical dissipation set by rho_infinity");
  // Not conditional on the scheme, so that --set solid.scheme=newmark works on a case that
  // names rho_infinity.
  s.number("solid.rho_infinity")
      .at_least(0)
      .at_most(1)
      .default_to(0.9)
      .describe("generalized-alpha only: spectral radius at infinite frequency (1: no dissipation)");
  s.section("solid.newton").describe("Newton's method for each load or time step");
  s.number("solid.newton.tolerance")
      .greater_than(0)
      .default_to(1e-10)
      .describe("relative residual, against the largest residual of the step (reactions included)");
  s.number("solid.newton.absolute_tolerance").at_least(0).default_to(0.0).describe("absolute residual");
  s.integer("solid.newton.max_iterations").at_least(1).default_to(25).describe("iteration cap (then: diverged)");
  s.number_list("solid.probe")
      .describe("reference coordinates of point A, whose displacement is reported as ux_A, uy_A (uz_A)");
  s.section("solid.reference").optional().describe("reference values of the quantities, from a YAML file");
  s.path("solid.reference.file")
      .require()
      .with_extensions({".yaml"})
      .describe("file of reference values, relative to the case file");
  s.string("solid.reference.case").require().describe("key of the case in that file (e.g. CSM1)");
}

}  // namespace fsilab
