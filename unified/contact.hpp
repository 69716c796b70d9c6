#pragma once
/// Contact of a valve's leaflets in the unified continuum (paper §3.6): the leaflets' minimal
/// distance d_min from an Eikonal equation on the mesh (eikonal_distance.hpp: fast marching,
/// from each leaflet to the others, on the moved mesh every step); when it falls
/// below a threshold, every cell directly attached under the closing surface (a facet group
/// across the orifice, embedded in the fluid) switches to the contact-closed phase — solid,
/// stress-free in its configuration at the switch, with the fluid's density, so that the
/// switch keeps the mass — which seals the orifice at once: the closing moment of a healthy
/// valve is short, so the whole opening closes in one step, as the paper argues. The closed
/// cells are released to the fluid at the start of the next cycle (systole).
///
/// After a release the leaflets still touch, so the contact is armed again only once d_min has
/// grown past twice the threshold: the valve must open before it can close again.
///
/// The closed cells are rigid by default: their vertices, the leaflets' tips among them, are
/// held at rest, which is the closed state of the partitioned strategies too
/// (coupling/partitioned_valve.hpp), so that every strategy closes onto the same physics. The
/// paper's elastic closure (`rigid` false) leaves the closed cells a solid of the leaflets'
/// law; one cell thick in 2D, that bridge buckles under the leaflets' ringing after the
/// closure (RESULTS.md, "Valves in 2D").
///
/// A closed leaflet, pressed back towards the ventricle, swings about its attachment, and the
/// fluid cells in the wedge between it and the root's wall — cells whose vertices lie on the
/// leaflet and the fixed wall, which no mesh smoother can move — are crushed flat: the leaflet
/// meets the wall. With `crush_ratio` set, such contact is handled as the leaflets' own: while
/// the valve is closed, a fluid cell touching a leaflet whose volume has fallen below that
/// fraction of its volume as built joins the closed cells (held with them, released with them).
///
/// "Under" is the side of the closing surface that `under` points to (upstream, towards the
/// ventricle), decided once on the mesh as built. A cell is attached to the surface when it
/// has a vertex on it, not only a facet: a fluid cell that touched the surface at one vertex
/// would carry the whole pressure jump of the closed valve across it, and the pressure
/// stabilization of the fluid (delta1 ~ k/rho) would let the flow leak through it at a rate
/// delta1 |grad p| — a closed valve held only a few pascals so. With every touching cell
/// closed, the jump lies inside the closed cells, whose delta1 is the stiff solid's.

#include "core/mesh.hpp"
#include "unified/eikonal_distance.hpp"

#include <array>
#include <limits>
#include <vector>

namespace fsilab::unified {

class UnifiedContinuum;

struct ContactSettings {
  std::vector<std::vector<int>> leaflets;  ///< facet tags of each leaflet; d_min is over pairs
  std::vector<int> closing;                ///< facet tags of the closing surface
  double threshold = 0.0;                  ///< d_min [m] below which the valve closes
  double cycle_period = 0.0;               ///< release at t = k T (0: never)
  std::array<double, 3> under{-1.0, 0.0, 0.0};
  std::vector<char> solid_cell;  ///< per local cell: the leaflets' (never closed or released)
  /// Cell layers around a leaflet whose distance to it is exact (eikonal_distance.hpp): the
  /// threshold is a few cells, and within the band d_min carries no marching error.
  int exact_layers = 2;
  /// How far from a leaflet d is marched (eikonal_distance.hpp); beyond, d_min is infinite.
  double band = std::numeric_limits<double>::infinity();
  bool rigid = true;  ///< the closed cells' vertices are held at rest
  /// While closed: a fluid cell touching a leaflet below this fraction of its volume as built
  /// closes too (0: never).
  double crush_ratio = 0.0;
};

class ValveContact {
 public:
  /// Finds the cells under the closing surface (collective).
  ValveContact(const Mesh& mesh, ContactSettings settings);

  enum class Event { none, closed, released };
  /// After the step that ended at t was accepted: measures d_min and closes or releases the
  /// cells of `uc` (collective).
  Event after_step(UnifiedContinuum& uc, double t);

  double minimal_distance() const { return d_min_; }
  bool closed() const { return closed_; }
  /// When the valve last closed.
  double closed_at() const { return closed_at_; }
  /// The open measure of the closing surface (2D: its length, 3D: its area) on the current
  /// mesh; 0 while closed (collective).
  double opening(const Mesh& mesh) const;
  /// This rank's cells under the closing surface, and how many there are on all ranks. A
  /// closure also takes the fluid cells they enclose (closed_cells).
  const std::vector<int>& closing_cells() const { return cells_; }
  long long num_closing_cells() const { return num_cells_; }
  /// The cells the valve holds closed now (this rank's); empty while open.
  const std::vector<int>& closed_cells() const { return closed_cells_; }

  /// The fluid cells the last after_step found crushed and closed (on all ranks).
  long long crushed_now() const { return crushed_now_; }
  /// The switch's state for a checkpoint, and back: closed, armed, the cycle it closed in, when.
  std::vector<double> state() const;
  /// Also holds the closed cells of `uc` again when the state is closed and rigid.
  void restore(UnifiedContinuum& uc, const std::vector<double>& state);

 private:
  const Mesh* mesh_;
  ContactSettings settings_;
  std::vector<int> cells_;
  long long num_cells_ = 0;
  bool closed_ = false, armed_ = true;
  long closed_cycle_ = -1;
  double closed_at_ = 0.0;
  double d_min_ = 0.0;
  std::vector<int> closed_cells_;  ///< this closure's: cells_ and the fluid cells they enclosed
  /// The fluid cells that the closing cells leave with every vertex a solid one: nothing but
  /// the solid would move them, so they close with the valve rather than be crushed between a
  /// leaflet and the closed cells. Collective.
  std::vector<int> enclosed_fluid_cells(const UnifiedContinuum& uc) const;
  /// The fluid cells touching a leaflet that have shrunk below crush_ratio of their volume as
  /// built (this rank's; the ranks' copies of a cell agree, their coordinates being the same).
  std::vector<int> crushed_fluid_cells(const UnifiedContinuum& uc) const;
  /// Closes the crushed fluid cells with the valve (collective).
  void close_crushed(UnifiedContinuum& uc);
  void hold(UnifiedContinuum& uc) const;
  EikonalDistance eikonal_;
  std::vector<double> built_volume_;  ///< per local cell, the mesh as built (with a crush ratio)
  std::vector<char> leaflet_vertex_;  ///< per local vertex: on a leaflet's cells (with a crush ratio)
  long long crushed_now_ = 0;
};

}  // namespace fsilab::unified
