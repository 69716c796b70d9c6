// Contact in the unified continuum (unified/contact.hpp, the valve paper §3.6) on a coarse
// native-2d valve (benchmarks/geometry/native_valve_2d.geo), on 1 and 2 ranks:
// * the cells under the closing segment: every fluid cell touching it, on its upstream side;
// * switched to the contact-closed phase they are incompressible solid: they, and the leaflets,
//   keep their area (so every phase its mass) while the closed valve is loaded;
// * the closed valve holds a pressure difference: under the same backflow through the inlet
//   the transvalvular pressure difference is far larger than the open valve's, because no
//   fluid passes the orifice (the closed bridge only deflects);
// * releasing the cells restores the phases and the solid vertices of the valve as built;
// * with a crush ratio, a fluid cell flattened against a leaflet while the valve is closed joins
//   the closed cells (exactly the cells the rule names), is held with them and released with them.
#include "core/gmsh_io.hpp"
#include "core/partition.hpp"
#include "fluid/boundary_conditions.hpp"
#include "core/facet_measures.hpp"
#include "unified/contact.hpp"
#include "unified/unified_continuum.hpp"

#include "support/world.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace fsilab;
using test::sum_over;

namespace {

const std::string valve_geo = std::string(FSILAB_SOURCE_DIR) + "/benchmarks/geometry/native_valve_2d.geo";

Mesh coarse_valve() {
  GlobalMesh global;
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  if (rank == 0)
    global = mesh_geo(valve_geo, 0,
                      {{"h", 0.005}, {"h_valve", 0.002}, {"h_leaflet", 0.0005}, {"L_in", 0.02}, {"L_ao", 0.03}});
  return distribute(global, MPI_COMM_WORLD);
}

struct Valve {
  Mesh mesh = coarse_valve();
  std::vector<char> solid;
  std::unique_ptr<unified::UnifiedContinuum> uc;
  std::unique_ptr<unified::ValveContact> contact;

  /// The valve with a backflow of `u_back` m/s pulled out through the inlet (ramped over 5 ms).
  /// The leaflets (and the closed cells) have the paper's shear modulus, 3.3e3 MPa: a closed
  /// valve of soft tissue gives way to a few pascals in 2D, a stiff one holds.
  explicit Valve(double u_back) {
    const int solid_tag = mesh.names.cell_tag("solid");
    for (int c = 0; c < mesh.num_cells(); ++c) solid.push_back(mesh.cell_marker[c] == solid_tag);
    fluid::FluidParameters fp;
    fp.rho = 1060.0;
    fp.mu = 0.0027;
    fp.inflow.boundaries = {"inlet"};
    fp.inflow.profile = fluid::InflowProfile::plug;
    fp.inflow.mean_velocity = -u_back;
    fp.inflow.waveform = fluid::Waveform::cosine_ramp;
    fp.inflow.period = 0.005;
    unified::UnifiedSettings settings;
    settings.solid_incompressible = true;
    settings.tolerance = 1e-8;
    const unified::SolidMaterial leaflet{solid::NearlyIncompressibleNeoHookean{3.3e9, 0.0}, 1060.0, {}};
    Teuchos::ParameterList solver;
    solver.set("type", "direct");
    uc = std::make_unique<unified::UnifiedContinuum>(
        mesh, solid, fp, leaflet, settings, fluid::facet_tags(mesh, {"inlet", "outlet", "wall", "annulus"}), solver);
    uc->add_velocity_condition(fluid::inflow_condition(mesh, fp.inflow));
    uc->add_velocity_condition(fluid::no_slip_condition(mesh, {"wall", "annulus"}));
    unified::ContactSettings cs;
    cs.leaflets = {fluid::facet_tags(mesh, {"leaflet_1"}), fluid::facet_tags(mesh, {"leaflet_2"})};
    cs.closing = fluid::facet_tags(mesh, {"closing"});
    cs.threshold = 1e-3;
    cs.cycle_period = 1.0;
    cs.solid_cell = solid;
    contact = std::make_unique<unified::ValveContact>(mesh, cs);
  }

  /// The area of the leaflets and the closed cells: with the walls fixed and every phase
  /// incompressible, its constancy is the fluid's and the solid's mass conservation at once.
  double solid_area() const {
    double a = 0.0;
    for (int c = 0; c < mesh.num_cells(); ++c)
      if (unified::is_solid(uc->phase(c))) a += mesh.cell_volume(c);
    return sum_over(a, mesh.comm);
  }
  double closed_area() const {
    double a = 0.0;
    for (int c : contact->closing_cells()) a += mesh.cell_volume(c);
    return sum_over(a, mesh.comm);
  }
  double pressure_difference() const {
    const la::Vector w = uc->ghosted_solution();
    return facet_mean(uc->space(), w, fluid::facet_tags(mesh, {"inlet"}), 2) -
           facet_mean(uc->space(), w, fluid::facet_tags(mesh, {"outlet"}), 2);
  }
  void march(int steps, double k, int first = 1) {
    for (int n = first; n < first + steps; ++n) uc->step(n * k, k);
  }
};

long long closing_facets(const Mesh& mesh) {
  const std::vector<int> closing = fluid::facet_tags(mesh, {"closing"});
  long long n = 0;
  for (int f = 0; f < mesh.num_facets(); ++f) n += mesh.facet_marker[f] == closing[0];
  return static_cast<long long>(sum_over(static_cast<double>(n), mesh.comm));
}

}  // namespace

TEST(UnifiedContact, TheCellsTouchingTheClosingSegmentUpstream) {
  Valve v(0.0);
  // At least the one under each facet, and the ones that touch it at a vertex.
  EXPECT_GT(v.contact->num_closing_cells(), closing_facets(v.mesh));
  // The closing segment joins the leaflets' tips at x_tip = sqrt(h_l^2 - (R_S - R_A)^2).
  const double x_tip = std::sqrt(0.024 * 0.024 - 0.002 * 0.002);
  for (int c : v.contact->closing_cells()) {
    double cx = 0.0;
    for (int i = 0; i < 3; ++i) cx += v.mesh.vertex(v.mesh.cell_vertices(c)[i])[0] / 3.0;
    EXPECT_LT(cx, x_tip);
    EXPECT_EQ(v.uc->phase(c), unified::Phase::fluid);
  }
}

TEST(UnifiedContact, ClosedValveKeepsMassAndHoldsThePressure) {
  const double k = 1e-3, u_back = 0.02;
  Valve open(u_back), closed(u_back);
  closed.uc->switch_phase(closed.contact->closing_cells(), unified::Phase::contact_closed);
  const double area_at_switch = closed.closed_area(), solid_at_switch = closed.solid_area();
  open.march(10, k);
  closed.march(10, k);
  // Incompressible: the closed cells, and with them all solid, keep their area, so the switch
  // and the closed steps keep every phase's mass — to the weak P1–P1 constraint, which the
  // interface vertices share with the fluid (measured: 9e-5 of the closed area over these 10
  // steps under the closed valve's load; 5e-4 is the guard).
  EXPECT_NEAR(closed.closed_area(), area_at_switch, 5e-4 * area_at_switch);
  EXPECT_NEAR(closed.solid_area(), solid_at_switch, 5e-4 * solid_at_switch);
  for (int c : closed.contact->closing_cells()) EXPECT_EQ(closed.uc->phase(c), unified::Phase::contact_closed);
  // The open valve lets the backflow through with a small pressure difference; the closed one
  // only deflects, so the ventricle side is sucked down far below the aorta's.
  const double dp_open = std::abs(open.pressure_difference()), dp_closed = std::abs(closed.pressure_difference());
  EXPECT_GT(dp_closed, 50.0 * dp_open) << "open " << dp_open << " Pa, closed " << dp_closed << " Pa";
  EXPECT_LT(closed.pressure_difference(), 0.0);
  if (test::world_rank() == 0) std::cout << "  dp open " << dp_open << " Pa, closed " << dp_closed << " Pa\n";
}

TEST(UnifiedContact, ReleaseRestoresTheFluidCells) {
  const double k = 1e-3;
  Valve v(0.02);
  std::vector<unified::Phase> built;
  for (int c = 0; c < v.mesh.num_cells(); ++c) built.push_back(v.uc->phase(c));
  v.uc->switch_phase(v.contact->closing_cells(), unified::Phase::contact_closed);
  v.march(3, k);
  v.uc->switch_phase(v.contact->closing_cells(), unified::Phase::fluid);
  int differ = 0;
  for (int c = 0; c < v.mesh.num_cells(); ++c) differ += v.uc->phase(c) != built[c];
  EXPECT_EQ(sum_over(differ, v.mesh.comm), 0);
  // Fluid again: the backflow passes the orifice, and the pressure difference falls back to
  // the open valve's order within a few steps.
  Valve open(0.02);
  open.march(8, k);
  v.march(5, k, 4);
  EXPECT_LT(std::abs(v.pressure_difference()), 3.0 * std::abs(open.pressure_difference()) + 1.0);
}

TEST(UnifiedContact, RigidClosureHoldsTheClosedCellsAtRestUntilTheRelease) {
  const double k = 1e-3;
  Valve v(0.02);
  v.march(2, k);
  // A threshold wider than the orifice closes the valve at the first look; the cycle of 5 ms
  // releases it at t = 5 ms.
  unified::ContactSettings cs;
  cs.leaflets = {fluid::facet_tags(v.mesh, {"leaflet_1"}), fluid::facet_tags(v.mesh, {"leaflet_2"})};
  cs.closing = fluid::facet_tags(v.mesh, {"closing"});
  cs.threshold = 1.0;
  cs.cycle_period = 0.005;
  cs.solid_cell = v.solid;
  unified::ValveContact contact(v.mesh, cs);
  ASSERT_EQ(contact.after_step(*v.uc, 2 * k), unified::ValveContact::Event::closed);
  const std::vector<int> held = v.uc->velocity_dofs_of_cells(contact.closing_cells());
  v.march(2, k, 3);
  double largest = 0.0;
  for (int dof : held) largest = std::max(largest, std::abs(v.uc->solution().getData(0)[dof]));
  EXPECT_EQ(sum_over(largest, v.mesh.comm), 0.0);  // held, not merely small
  EXPECT_LT(v.pressure_difference(), 0.0);
  // Released at the next cycle: fluid again and free to move.
  EXPECT_EQ(contact.after_step(*v.uc, 4 * k), unified::ValveContact::Event::none);
  v.march(1, k, 5);
  ASSERT_EQ(contact.after_step(*v.uc, 5 * k), unified::ValveContact::Event::released);
  v.march(2, k, 6);
  largest = 0.0;
  for (int dof : held) largest = std::max(largest, std::abs(v.uc->solution().getData(0)[dof]));
  EXPECT_GT(sum_over(largest, v.mesh.comm), 1e-4);
}

namespace {

/// The fluid cells touching a leaflet below `ratio` of their volume in `built`: the crush rule
/// of contact.hpp, restated.
std::vector<int> below_ratio(const Valve& v, const std::vector<double>& built, double ratio) {
  const std::vector<char> on_leaflet = unified::vertices_of_cells(v.mesh, v.solid);
  std::vector<int> cells;
  for (int c = 0; c < v.mesh.num_cells(); ++c) {
    const int* vx = v.mesh.cell_vertices(c);
    const bool touches = on_leaflet[vx[0]] || on_leaflet[vx[1]] || on_leaflet[vx[2]];
    if (v.uc->phase(c) == unified::Phase::fluid && touches && v.mesh.cell_volume(c) < ratio * built[c])
      cells.push_back(c);
  }
  return cells;
}

/// Flattens one fluid cell against a leaflet: rank 0 takes the first with two vertices on a
/// leaflet and one off it that it can move to a fifth of the cell's height without inverting a
/// cell, and every rank holding that vertex moves it (by its global number).
void flatten_one_cell(Valve& v) {
  const std::vector<char> on_leaflet = unified::vertices_of_cells(v.mesh, v.solid);
  double move[3] = {-1.0, 0.0, 0.0};  // global vertex, x, y
  for (int c = 0; v.mesh.rank() == 0 && c < v.mesh.num_cells() && move[0] < 0; ++c) {
    const int* vx = v.mesh.cell_vertices(c);
    int off = -1, on = 0;
    for (int i = 0; i < 3; ++i) on_leaflet[vx[i]] ? ++on : off = i;
    if (v.uc->phase(c) != unified::Phase::fluid || on != 2) continue;
    const double* a = v.mesh.vertex(vx[(off + 1) % 3]);
    const double* b = v.mesh.vertex(vx[(off + 2) % 3]);
    double* p = &v.mesh.x[2 * vx[off]];
    const double was[2] = {p[0], p[1]};
    for (int d = 0; d < 2; ++d) p[d] = 0.8 * 0.5 * (a[d] + b[d]) + 0.2 * was[d];
    bool inverted = false;
    for (int e = 0; e < v.mesh.num_cells(); ++e) inverted = inverted || v.mesh.cell_volume(e) <= 0.0;
    if (!inverted) move[0] = static_cast<double>(v.mesh.vertex_gid[vx[off]]), move[1] = p[0], move[2] = p[1];
    p[0] = was[0], p[1] = was[1];
  }
  MPI_Bcast(move, 3, MPI_DOUBLE, 0, v.mesh.comm);
  ASSERT_GE(move[0], 0.0) << "no fluid cell to flatten";
  for (int i = 0; i < v.mesh.num_vertices(); ++i)
    if (static_cast<double>(v.mesh.vertex_gid[i]) == move[0]) v.mesh.x[2 * i] = move[1], v.mesh.x[2 * i + 1] = move[2];
}

}  // namespace

TEST(UnifiedContact, ACrushedFluidCellClosesWithTheValveAndIsReleasedWithIt) {
  const double k = 1e-3;
  Valve v(0.02);
  std::vector<double> built;
  for (int c = 0; c < v.mesh.num_cells(); ++c) built.push_back(v.mesh.cell_volume(c));
  unified::ContactSettings cs;
  cs.leaflets = {fluid::facet_tags(v.mesh, {"leaflet_1"}), fluid::facet_tags(v.mesh, {"leaflet_2"})};
  cs.closing = fluid::facet_tags(v.mesh, {"closing"});
  cs.threshold = 1.0;  // closes at the first look
  cs.cycle_period = 0.005;
  cs.solid_cell = v.solid;
  cs.crush_ratio = 0.25;
  unified::ValveContact contact(v.mesh, cs);
  ASSERT_EQ(contact.after_step(*v.uc, k), unified::ValveContact::Event::closed);
  const std::size_t closed_at_closure = contact.closed_cells().size();
  contact.after_step(*v.uc, 2 * k);
  EXPECT_EQ(contact.crushed_now(), 0);  // nothing has moved

  flatten_one_cell(v);
  const std::vector<int> expected = below_ratio(v, built, 0.25);
  ASSERT_GE(sum_over(static_cast<double>(expected.size()), v.mesh.comm), 1.0);
  contact.after_step(*v.uc, 3 * k);
  EXPECT_EQ(static_cast<double>(contact.crushed_now()), sum_over(static_cast<double>(expected.size()), v.mesh.comm));
  const std::vector<int> added(contact.closed_cells().begin() + static_cast<long>(closed_at_closure),
                               contact.closed_cells().end());
  EXPECT_EQ(added, expected);
  for (int c : expected) EXPECT_EQ(v.uc->phase(c), unified::Phase::contact_closed);
  // Held with the closed cells over two steps, then released with them at the next cycle.
  const std::vector<int> held = v.uc->velocity_dofs_of_cells(expected);
  v.march(2, k, 4);
  double largest = 0.0;
  for (int dof : held) largest = std::max(largest, std::abs(v.uc->solution().getData(0)[dof]));
  EXPECT_EQ(sum_over(largest, v.mesh.comm), 0.0);
  ASSERT_EQ(contact.after_step(*v.uc, 5 * k), unified::ValveContact::Event::released);
  for (int c : expected) EXPECT_EQ(v.uc->phase(c), unified::Phase::fluid);
  EXPECT_EQ(contact.crushed_now(), 0);
}
