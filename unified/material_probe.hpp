#pragma once
/// The displacement of a material point X of the unified continuum, measured with core's
/// PointProbe (the ruler every strategy's point quantities use).
///
/// The mesh moves with the solid, so X is located in the reference configuration, not among
/// the moved cells: the probe works on a copy of the mesh at its reference coordinates, where
/// the cell holding X, once found, holds it for the whole run. The displacement is the P1
/// interpolant there of x - X at the vertices, as a solid solver's probe reads it.

#include "core/function_space.hpp"
#include "core/mesh.hpp"
#include "core/probe.hpp"

#include <array>
#include <vector>

namespace fsilab::unified {

class MaterialProbe {
 public:
  /// `mesh` moves; `reference` holds its vertices' reference coordinates (collective).
  MaterialProbe(const Mesh& mesh, const std::vector<double>& reference, const std::array<double, 3>& X);
  MaterialProbe(const MaterialProbe&) = delete;
  MaterialProbe& operator=(const MaterialProbe&) = delete;

  const std::array<double, 3>& point() const { return probe_.point(); }
  /// x - X at the point (collective). Throws if no reference cell holds it.
  std::array<double, 3> displacement() const;

 private:
  const Mesh* mesh_;
  Mesh reference_;
  FunctionSpace space_;  ///< P1 vectors on reference_
  PointProbe probe_;
  mutable la::Vector field_;  ///< x - X per vertex, ghosted
};

}  // namespace fsilab::unified
