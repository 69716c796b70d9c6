// The case-file keys of hinged leaflets (a bileaflet mechanical valve, issues 19 D and 23): the hinges,
// their stops and the paper's §4.2.3 rules, read by coupling/hinged_problem.cpp (the rigid
// partitioned model) and unified/hinge_constraint.cpp (the stiff elastic plates). Angles are the plate's angle from the
// valve plane in degrees, as benchmarks/geometry/bmhv_2d.geo draws them.
#include "core/case_schema.hpp"

namespace fsilab {

void add_hinge_keys(Schema& s) {
  using nlohmann::json;
  s.section("hinges")
      .only_when("problem", {"fsi"})
      .optional()
      .describe(
          "leaflets on hinges: under the partitioned strategies rigid (I theta'' = M, ARKODE) and coupled to the "
          "fluid region through their facet groups; under strategy unified the solid region's very stiff plates, "
          "held at a mesh vertex on each hinge point, with the same stops and rules");
  s.string_list("hinges.leaflets").require().describe("facet groups of the plates' boundaries, one per leaflet");
  s.number_list("hinges.points")
      .require()
      .in_unit("m")
      .describe("hinge points, x and y per leaflet (2D: each turns about the z line through it); x, y, z in 3D");
  s.number_list("hinges.axes").describe(
      "3D only: each leaflet's hinge axis through its point, a direction x, y, z per leaflet (default z); "
      "opening_sense +1 turns the leaflet counterclockwise about it when it opens");
  s.number_list("hinges.opening_sense")
      .require()
      .describe("per leaflet: +1 when opening turns it counterclockwise (about z, or its axis in 3D), -1 clockwise");
  s.number("hinges.mesh_angle")
      .require()
      .in_unit("deg")
      .describe("the angle at which the geometry draws the plates (the smoother's reference)");
  s.number("hinges.initial_angle")
      .in_unit("deg")
      .describe("where the run starts (default: mesh_angle); the fluid mesh is moved there before the first step");
  s.number("hinges.closed_angle").require().in_unit("deg").describe("the closing stop");
  s.number("hinges.open_angle").require().in_unit("deg").describe("the opening stop (> closed_angle)");
  s.number("hinges.cycle_period")
      .at_least(0)
      .default_to(0.0)
      .in_unit("s")
      .describe(
          "> 0: a leaflet locked at the closing stop is released at the next cycle start t = k T (the paper's "
          "rule); 0: when the moment pulls it open");
  s.number_list("hinges.inertia")
      .in_unit("kg m^2/m")
      .describe("per leaflet, about its hinge (kg m^2 in 3D); default: solid.rho times the second moment of its "
                "plate cells");
  s.number("hinges.relative_tolerance").greater_than(0).default_to(1e-8).describe("ARKODE's relative tolerance");
  s.number("hinges.absolute_tolerance")
      .greater_than(0)
      .default_to(1e-10)
      .describe("ARKODE's absolute tolerance on theta [rad] and theta' [rad/s]");
  s.number("hinges.max_step").at_least(0).default_to(0.0).in_unit("s").describe("cap on ARKODE's step (0: none)");
  s.boolean("hinges.reset_coupling_at_stops")
      .default_to(false)
      .describe(
          "partitioned: after a step in which a leaflet locks or is released, restart the predictor from that "
          "step's state and forget the coupling scheme's history (the secants of the map before the switch)");
  s.number_list("hinges.pressure_lines")
      .default_to(json::array({-0.025, 0.05}))
      .in_unit("m")
      .describe("x of the upstream and downstream lines whose mean pressures give dp = p_up - p_down");
  s.integer("hinges.pressure_points").at_least(1).default_to(5).describe("probes across the channel on each line");
}

}  // namespace fsilab
