#pragma once
/// The mesh motion of the unified continuum (paper §3.5, DESIGN §3.4): every vertex of a solid
/// cell moves with the material; the fluid part of the mesh follows by the linear smoother of
/// fluid/mesh_motion.hpp — per component, -div(E grad d) = 0 with E = 1/|K| on the reference
/// mesh — with the solid vertices' displacements and zero on the fixed facet groups as its
/// Dirichlet data.
///
/// The set of prescribed vertices never changes, so the eliminated matrix is built and handed
/// to the solver (a KLU2 factorization, or an AMG hierarchy) once; a move is then the lifting
/// b = -A g and one solve. A step's nonlinear iteration moves the mesh at every iterate, which
/// makes this the difference between one factorization per step and one per run.
///
/// An iterative solve starts from the last move's displacement: a step's iterates move the
/// solid by little, and from one step to the next the displacement from the step's start changes
/// by little too, so the guess is close; the tolerance is relative to ||b||, so a closer guess
/// means fewer iterations and the same accuracy. A direct solve ignores the guess.

#include "core/assembler.hpp"
#include "core/dirichlet_elimination.hpp"
#include "core/function_space.hpp"
#include "core/linear_solver.hpp"

#include <Teuchos_ParameterList.hpp>

#include <memory>
#include <vector>

namespace fsilab::unified {

class ContinuumMeshMotion {
 public:
  /// `solid_vertex`: per local vertex, whether it belongs to a solid cell. `fixed`: facet tags
  /// that do not move. The mesh's current coordinates are the reference X.
  ContinuumMeshMotion(Mesh& mesh, const std::vector<char>& solid_vertex, const std::vector<int>& fixed,
                      const Teuchos::ParameterList& solver);

  /// Moves every fluid vertex to X + d(X), d from the solid vertices' current displacements
  /// x - X (which the caller has set); the solid vertices stay where they are. Collective.
  void smooth() { smooth_from(reference_); }
  /// The same from another configuration B (Mesh::x layout, e.g. the start of the step): every
  /// fluid vertex moves to B + d, d from the solid vertices' x - B. Where B itself came from
  /// this map, the result is smooth()'s to round-off; where the nonlinear quality smoother has
  /// moved B's fluid vertices, its corrections are kept instead of being undone. Collective.
  void smooth_from(const std::vector<double>& base);

  const std::vector<double>& reference() const { return reference_; }
  /// The last move's Krylov iterations (0 for a direct solve).
  int last_iterations() const { return last_iterations_; }
  /// The P1 vector space of the displacement (on the mesh).
  const FunctionSpace& space() const { return space_; }

 private:
  Mesh* mesh_;
  std::vector<double> reference_;  ///< X, Mesh::x layout
  FunctionSpace space_;            ///< P1 vector
  Assembler assembler_;
  Teuchos::RCP<la::FECrsMatrix> matrix_;
  std::unique_ptr<DirichletElimination> elimination_;  ///< of the solid and the fixed dofs
  LinearSolver solver_;
  std::vector<int> solid_dofs_;  ///< owned dofs
  la::Vector displacement_;      ///< the last move's, the next solve's guess
  int last_iterations_ = 0;
};

}  // namespace fsilab::unified
