// The case-file keys of the added-mass model problem (coupling/added_mass_model.hpp): a wall
// of sine modes over a potential flow, run under every strategy. Defaults are the 2D
// pressure-wave case's channel and wall (benchmarks/cases/added-mass/pressure-wave.yaml).
#include "core/case_schema.hpp"

namespace fsilab {

void add_model_keys(Schema& s) {
  s.section("model").only_when("problem", {"added-mass-model"}).describe("the channel, its wall and the inlet pulse");
  s.number("model.length").default_to(0.05).greater_than(0).in_unit("m").describe("channel length L");
  s.number("model.height").default_to(0.005).greater_than(0).in_unit("m").describe("channel half-height R");
  s.number("model.wall_thickness").default_to(1e-3).greater_than(0).in_unit("m").describe("wall thickness h_s");
  s.number("model.fluid_density").default_to(1000.0).greater_than(0).in_unit("kg/m^3").describe("rho_f");
  s.number("model.density_ratio").default_to(1.2).greater_than(0).describe("rho_s / rho_f");
  s.number("model.youngs_modulus").default_to(3e5).greater_than(0).in_unit("Pa").describe("the wall's E");
  s.number("model.poisson_ratio").default_to(0.3).at_least(0).below(0.5).describe("the wall's nu");
  s.integer("model.modes").default_to(32).at_least(1).at_most(4096).describe("sine modes of the wall");
  s.number("model.pressure").default_to(1333.2).in_unit("Pa").describe("inlet pulse height");
  s.number("model.duration").default_to(3e-3).greater_than(0).in_unit("s").describe("inlet pulse length");
  s.number("model.ramp").default_to(1e-4).greater_than(0).in_unit("s").describe("rise and fall time of the pulse");
}

}  // namespace fsilab
