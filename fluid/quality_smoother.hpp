#pragma once
/// Mesh motion for ALE (paper §3.5.2): the nonlinear smoother. Where the linear smoother has
/// left cells badly shaped, the free vertices are moved to lower
///   E(x) = sum_K (Q_K / d)^p,   Q_K = ||F||_F^2 / det(F)^(2/d)   (fluid/mesh_quality.hpp),
/// F the map from the unit equilateral simplex to K, by a bounded number of pseudo-time steps
/// (the paper stops well before a stationary mesh, to bound the cost). A step moves every
/// free vertex at once by Newton's step for that vertex alone (a nonlinear Jacobi step):
///   x_v <- x_v - alpha H_v^-1 grad_v E,
/// H_v the d x d block of the Hessian of E at v, from dQ/dF = 2F/det^(2/d) - (2/d) Q F^-T and
/// its derivative. H_v scales as 1/h^2 and stiffens near a degenerate cell, which makes the
/// step local and short where it must be; alpha, halved from 1 until E decreases by a fraction
/// of the predicted amount (Armijo), is global, so every rank takes the same decision. E is
/// infinite on an inverted cell: no step inverts a cell, and E never increases.
///
/// p = 1 minimises the plain sum of Q; a larger p puts the effort on the worst cells (the
/// gradient of Q_K is weighted by (Q_K/d)^(p-1) = 1/q^(p-1), q = d/Q). Unicorn weights by
/// 1/q^4, i.e. p = 5. The default p = 3 sits between the two failure modes: a large p spends
/// the few pseudo-time steps on the single worst cell and recovers isolated pinched cells
/// slowly, p = 1 spreads them evenly and neglects the worst cells of a globally sheared 3D
/// mesh (benchmarks/RESULTS.md, "Notes moved out of the code").
///
/// Vertices on the marked facets given as fixed, and the listed local vertices (e.g. those of
/// the solid), stay where they are; every other vertex is free to move, so a boundary vertex
/// that is on no fixed facet will leave the boundary.
///
/// The smoother only moves vertices. An ALE caller recomputes the mesh velocity afterwards
/// from the final positions, M = (x^n - x^{n-1}) / k, so that the sum of k M stays the
/// displacement (geometric conservation). Note that LinearSmoother::move_to sets x = X + d(t)
/// from the reference configuration, which discards a previous smoothing: call smooth()
/// after each move_to, before M is formed.

#include "core/function_space.hpp"
#include "fluid/mesh_quality.hpp"

#include <vector>

namespace fsilab::fluid {

struct QualitySmoothingReport {
  int steps = 0;         ///< pseudo-time steps taken (accepted)
  bool stalled = false;  ///< stopped early: no step length decreased E enough
  MeshQuality before, after;
  double objective_before = 0.0, objective_after = 0.0;
};

class QualitySmoother {
 public:
  /// `fixed_markers`: facet markers whose vertices stay; `fixed_vertices`: local vertex
  /// indices (owned or ghost) that stay as well. A vertex listed on any rank stays on all.
  QualitySmoother(Mesh& mesh, const std::vector<int>& fixed_markers, const std::vector<int>& fixed_vertices = {},
                  double exponent = 3.0);

  /// At most `max_steps` pseudo-time steps. A mesh with an inverted cell is left as it is
  /// (E is infinite there; report.before.min_volume <= 0 says so). Collective.
  QualitySmoothingReport smooth(int max_steps);

  /// E at the current coordinates (collective); infinite if a cell is inverted.
  double objective() const;
  /// grad E on the owned dofs of a P1 vector space (dof = vertex * d + component), fixed
  /// vertices included; the mesh must be valid (collective).
  la::Vector gradient() const;

 private:
  /// grad E, and the d x d diagonal blocks of its Hessian (one per vertex), summed into the
  /// owners.
  void assemble(la::Vector& grad, la::Vector& hessian) const;

  Mesh* mesh_;
  double exponent_;
  FunctionSpace space_;        ///< P1 vector: positions and gradients
  FunctionSpace block_space_;  ///< P1 with d^2 components: Hessian blocks
  Teuchos::RCP<const la::Export> to_owner_, block_to_owner_;
  std::vector<char> fixed_;  ///< per owned vertex
};

}  // namespace fsilab::fluid
