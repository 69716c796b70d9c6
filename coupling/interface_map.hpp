#pragma once
/// The fluid–solid interface of a conforming mesh: the fluid and solid meshes are the two
/// regions of one parent mesh (core/mesh_region.hpp), so an interface vertex of one is an
/// interface vertex of the other, matched through the parent's vertex number.
///
/// Serial for now: the whole fluid and solid meshes live on one rank (the constructor throws
/// on more). With several ranks the match needs the parent ids of every rank's interface
/// vertices exchanged; not implemented.
///
/// Transfers:
///  * displacement solid -> fluid: nodal values at the matched vertices (a P2 solid's vertex
///    nodes carry the nodal values exactly);
///  * force fluid -> solid: the fluid's residual-form nodal forces (the same rows that its
///    drag/lift sums) become a traction per unit reference length of the solid, lumped:
///    t_v = F_v / m_v with m_v = half the reference length of the interface facets at v, linear
///    along each facet (a P2 edge node gets the mean of its ends). The integral of that
///    traction is exactly the sum of the nodal forces, so the solid gets the total force the
///    fluid reports.

#include "core/mesh.hpp"
#include "core/function_space.hpp"

#include <Eigen/Core>

#include <array>
#include <vector>

namespace fsilab::coupling {

class InterfaceMap {
 public:
  /// `fluid_parent`, `solid_parent`: restrict_to_regions's vertex_parent of each region
  /// (indexed by the region's vertex_original_id). `tag_fluid`, `tag_solid`: the interface's
  /// facet tag in each mesh.
  InterfaceMap(const Mesh& fluid, const std::vector<int>& fluid_parent, int tag_fluid, const Mesh& solid,
               const std::vector<int>& solid_parent, int tag_solid, const FunctionSpace& solid_space);

  int size() const { return static_cast<int>(fluid_vertices_.size()); }  ///< matched vertices
  int dim() const { return dim_; }
  const std::vector<int>& fluid_vertices() const { return fluid_vertices_; }
  const std::vector<int>& solid_vertices() const { return solid_vertices_; }

  /// Interface values (vertex-major, dim per vertex) of a solid nodal vector (owned map).
  void gather_solid(const FunctionSpace& space, const la::Vector& u, Eigen::Ref<Eigen::VectorXd> out) const;
  /// Nodal forces on the solid (vertex-major, dim per vertex) into a traction field of the
  /// solid's space (owned map, zero off the interface).
  void forces_to_traction(const Eigen::VectorXd& forces, la::Vector& traction) const;

 private:
  int dim_;
  const FunctionSpace* solid_space_;
  std::vector<int> fluid_vertices_, solid_vertices_;
  std::vector<double> lumped_length_;  ///< m_v per matched vertex
  /// P2: (edge node, matched index a, matched index b) per interface facet.
  std::vector<std::array<int, 3>> edge_nodes_;
};

}  // namespace fsilab::coupling
