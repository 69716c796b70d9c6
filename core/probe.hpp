#pragma once
/// Point evaluation and boundary integrals of finite element fields, the shared ruler by
/// which every strategy's quantities of interest are measured.
///
/// Both take fields on the overlap map (FunctionSpace::to_ghosted), because a rank's cells
/// need the values of their ghost nodes.

#include "core/function_space.hpp"

#include <array>
#include <vector>

namespace fsilab {

/// A field evaluated at a fixed physical point. The point is located among the rank's cells
/// (again after the mesh moves, starting from the last cell); of several ranks holding it
/// (a point on a partition boundary) the lowest evaluates, so the value does not depend on
/// the partition. Collective.
class PointProbe {
 public:
  PointProbe(const FunctionSpace& space, const std::array<double, 3>& point);

  /// All components at the point, on every rank. Throws if no cell contains the point.
  std::vector<double> evaluate(const la::Vector& ghosted) const;
  const std::array<double, 3>& point() const { return point_; }

 private:
  bool locate() const;  ///< this rank's cell containing the point, into cell_
  const FunctionSpace* space_;
  std::array<double, 3> point_;
  mutable int cell_ = -1;
};

/// Integral over the facets with any of `markers` of each component of a field (collective).
std::vector<double> boundary_integral(const FunctionSpace& space, const la::Vector& ghosted,
                                      const std::vector<int>& markers);
/// Flux of a vector field, the integral of u . n with n the outward normal of the cell the
/// facet belongs to (collective).
double boundary_flux(const FunctionSpace& space, const la::Vector& ghosted, const std::vector<int>& markers);
/// Measure (length or area) of the facets with any of `markers` (collective).
double boundary_measure(const Mesh& mesh, const std::vector<int>& markers);

}  // namespace fsilab
