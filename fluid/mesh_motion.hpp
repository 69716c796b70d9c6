#pragma once
/// Mesh motion for ALE (paper §3.5.1): the linear smoother. The displacement d of the fluid
/// mesh from its reference configuration X solves, per component, the Laplace problem
///   -div(E grad d) = 0,  E = 1/|K| (stiffer in small cells, so that the small cells near a
///   body move almost rigidly and the large ones far away absorb the deformation),
/// with d prescribed on moving boundaries and zero on the other marked boundaries. The
/// problem lives on the reference mesh and its prescribed dofs never change, so its matrix is
/// assembled, eliminated and factored once; each move is the lifting and one solve (a coupling
/// iteration moves the mesh every time: one factorization per run, not per iteration). The
/// mesh velocity is M = (x^n - x^{n-1}) / k, exactly the discrete rate of the vertex
/// positions, so that the sum of k M over the steps is the displacement.
///
/// The nonlinear quality-based smoother of §3.5.2 is fluid/quality_smoother.hpp.

#include "core/assembler.hpp"
#include "core/dirichlet_elimination.hpp"
#include "core/function_space.hpp"
#include "core/linear_solver.hpp"

#include <Teuchos_ParameterList.hpp>

#include <array>
#include <functional>
#include <memory>
#include <vector>

namespace fsilab::fluid {

/// d = displacement(X, t) on the facets of `markers` (X the reference position); or, where
/// `vertex_displacement` is set, d at each local vertex v read from it at v * dim (Mesh::x
/// layout): data that a coupling fills vertex by vertex, `displacement` then unused.
struct BoundaryMotion {
  std::vector<int> markers;
  std::function<std::array<double, 3>(const std::array<double, 3>& X, double t)> displacement;
  const std::vector<double>* vertex_displacement = nullptr;
};

/// The smoother's matrix, per component sum over cells of (1/|K|) (grad phi_i, grad phi_j)_K,
/// into A of a P1 vector space (not finished). Shared with the unified continuum's mesh motion.
void assemble_mesh_stiffness(const Mesh& mesh, const Assembler& assembler, la::FECrsMatrix& A);

class LinearSmoother {
 public:
  /// `fixed`: marked facets that do not move. The mesh's current coordinates are the reference.
  LinearSmoother(Mesh& mesh, std::vector<BoundaryMotion> moving, const std::vector<int>& fixed,
                 const Teuchos::ParameterList& solver);

  /// Where a move starts: the reference mesh (x = X + d, the mesh a function of the boundary
  /// alone), or the current mesh (x += the lifting of the boundary's increment, so that what a
  /// quality smoother did to the mesh since stays).
  enum class Start { reference, current };
  /// Moves the vertices to their positions at time t and writes M = (x(t) - x(t - k)) / k
  /// at every local vertex (Mesh::x layout), the current mesh being x(t - k). Collective.
  void move_to(double t, double k, std::vector<double>& mesh_velocity, Start start = Start::reference);
  /// X, the mesh the displacements are measured from (Mesh::x layout).
  const std::vector<double>& reference() const { return reference_; }

 private:
  Mesh* mesh_;
  std::vector<BoundaryMotion> moving_;
  std::vector<double> reference_;  ///< X, Mesh::x layout
  FunctionSpace space_;            ///< P1 vector
  Assembler assembler_;
  Teuchos::RCP<la::FECrsMatrix> matrix_;
  std::unique_ptr<DirichletElimination> elimination_;  ///< of the moving and the fixed dofs
  LinearSolver solver_;
  std::vector<int> moving_dofs_;
  std::vector<std::size_t> moving_offsets_;
};

}  // namespace fsilab::fluid
