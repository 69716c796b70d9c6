#pragma once
/// The cell kernels of the unified continuum: one per phase (phase.hpp), all behind one
/// interface, so that the continuum's assembly picks each cell's kernel by its phase and a new
/// phase (contact-closed cells, a rigid body) is a new kernel rather than a branch in it.
///
/// A kernel sees one cell at the iterate of a step: Ū and P (the unknowns of the cG(1)cG(0)
/// step) and U^{n-1}, P^{n-1}, each D + 1 values per vertex, and adds the cell's tangent and
/// minus its residual, so that the continuum solves J dw = -r. The kernels are built for one
/// assembly (the step size k, whether the tangent is wanted) and are cheap to build.

#include "core/assembler.hpp"

namespace fsilab::unified {

/// One cell's place in the step's data: ghosted (Ū, P) and (U^{n-1}, P^{n-1}) vectors of the
/// continuum's space, read at the Assembler's dofs of the cell (vertex-major, D + 1 a vertex).
struct CellIterate {
  int cell = -1;
  const int* vertices = nullptr;
  const int* dofs = nullptr;
  const double* w = nullptr;    ///< the iterate Ū, P
  const double* old = nullptr;  ///< U^{n-1}, P^{n-1}
};

template <int D>
class PhaseKernel {
 public:
  static constexpr int N = (D + 1) * (D + 1);
  virtual ~PhaseKernel() = default;

  /// Adds the cell's tangent to Ae and minus its residual to minus_r (both zero on entry).
  /// Returns false when the iterate inverts the cell, which the caller reports for all ranks.
  virtual bool add_cell(const CellIterate& cell, ElementMatrix<N>& Ae, ElementVector<N>& minus_r) const = 0;
  /// Whether the cell's residual belongs to the fluid's load on bodies (the residual form of
  /// the traction, UnifiedContinuum::force_on).
  virtual bool carries_fluid_load() const { return false; }
};

}  // namespace fsilab::unified
