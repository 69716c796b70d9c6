// The case-file keys of a valve (benchmarks/cases/valves): its leaflets, the contact that
// closes it (paper §3.6: unified/contact.hpp, and for the partitioned strategies
// coupling/partitioned_valve.hpp), the starting configuration (paper §4.1.3, unified only) and
// what a valve run reports.
#include "core/case_schema.hpp"

namespace fsilab {

namespace {

/// What a closed valve is in the unified continuum, and what joins it while closed.
void add_closed_state_keys(Schema& s) {
  s.string("valve.closed_state")
      .default_to("rigid")
      .one_of({"rigid", "elastic"})
      .describe(
          "unified: the contact-closed cells held at rest with the leaflet tips (rigid, the partitioned strategies' "
          "closed state too) or a solid of the leaflets' law (elastic, the paper's; one cell thick in 2D it buckles)");
  s.number("valve.crush_ratio")
      .default_to(0.0)
      .at_least(0)
      .below(1)
      .describe(
          "unified: while the valve is closed, a fluid cell touching a leaflet whose volume falls below this fraction "
          "of its volume as built joins the closed cells (a leaflet pressed onto the wall, where no smoother can move "
          "the cells between; contact.hpp); 0: never");
  s.number("valve.closed_stiffness")
      .default_to(1.0)
      .greater_than(0)
      .describe(
          "unified, elastic closed state: the contact-closed cells' shear modulus as a multiple of the leaflets' (one cell thick, a "
          "bridge as soft as the leaflets buckles while they still close on it)");
}

}  // namespace

void add_valve_keys(Schema& s) {
  using nlohmann::json;
  s.section("valve").only_when("problem", {"fsi"}).optional().describe("a heart valve's leaflets, contact and outputs");
  s.string_list("valve.leaflets").require().describe("facet groups of the leaflets, one group per leaflet");
  s.string_list("valve.closing")
      .default_to(json::array({"closing"}))
      .describe("facet groups of the closing surface across the orifice (its length/area is the opening)");
  s.boolean("valve.contact")
      .default_to(true)
      .describe(
          "close the cells under the closing surface when the leaflets touch (paper §3.6): unified, they switch "
          "to solid; partitioned, they are held rigid with the leaflet tips");
  s.number("valve.contact_threshold")
      .default_to(5e-4)
      .greater_than(0)
      .in_unit("m")
      .describe("d_min, the leaflets' smallest distance, below which the valve closes");
  s.number("valve.distance_band")
      .default_to(0.0)
      .at_least(0)
      .in_unit("m")
      .describe(
          "how far from each leaflet the Eikonal distance is marched (a few thresholds are enough for the switch); "
          "d_min beyond it is recorded as infinite. 0: the whole mesh");
  s.number("valve.cycle")
      .default_to(1.124)
      .greater_than(0)
      .in_unit("s")
      .describe("the heart cycle: the closed cells are released at the start of the next one");
  add_closed_state_keys(s);
  s.number("valve.inflow_stop")
      .default_to(0.005)
      .greater_than(0)
      .in_unit("s")
      .describe(
          "unified: once the valve has closed, the inflow goes to zero over this time (a cosine ramp), the "
          "paper's 'zero in diastole once the valve is closed'; the next cycle restores it");
  s.string("valve.diastole_inlet")
      .default_to("pressure")
      .one_of({"pressure", "velocity"})
      .describe(
          "unified: the inlet once the closed valve's inflow has stopped, until the release: free (pressure, the "
          "ventricle relaxes to the outlet's pressure) or held at zero velocity (velocity, a sealed ventricle)");
  s.number_list("valve.under")
      .default_to(json::array({-1.0, 0.0}))
      .describe("direction from the closing surface to the cells that close (upstream, towards the ventricle)");
  s.number_list("valve.axis")
      .default_to(json::array({0.0, 0.0}))
      .describe("a point on the valve's axis (the axis runs along x): the leaflets' inner side faces it");
  s.number("valve.start_stress")
      .default_to(0.0)
      .at_least(0)
      .in_unit("Pa")
      .describe(
          "the starting configuration (paper §4.1.3): a stress along each leaflet, tension in its half towards "
          "the axis and compression in the other, bends the open leaflets inwards at rest, then is reset (the bent "
          "leaflet becomes stress-free); 0: start from the geometry as built");
  s.number("valve.start_duration")
      .default_to(0.05)
      .greater_than(0)
      .in_unit("s")
      .describe("how long the starting stress acts (the fluid at rest)");
  s.string_list("valve.upstream")
      .default_to(json::array({"inlet"}))
      .describe("facet groups whose mean pressure is the upstream one of the transvalvular pressure drop");
  s.string_list("valve.downstream")
      .default_to(json::array({"outlet"}))
      .describe("facet groups whose mean pressure is the downstream one");
}

}  // namespace fsilab
