#pragma once
/// When a nonlinear iteration (core/nonlinear_solver.hpp) accepts its iterate: the convergence
/// test is a policy of the problem, not of the loop. Two tests cover the solvers:
///  * ResidualTest judges the residual at the iterate (the solid's Newton), relative to the
///    largest full residual of the iteration;
///  * IncrementTest judges the measures of the update that produced the iterate (the fluid's
///    and the unified continuum's relative velocity and pressure increments), so it decides
///    before the iterate's residual is assembled.

#include "core/linalg.hpp"

#include <mpi.h>

#include <vector>

namespace fsilab::nonlinear {

/// What a test sees of the current iterate.
struct IterateState {
  int iteration = 0;                                ///< linear steps taken so far
  const std::vector<double>* increments = nullptr;  ///< measures of the last update; empty at iteration 0
  double free_residual = 0.0;                       ///< ||r|| on the free dofs (residual tests only)
  double full_residual = 0.0;                       ///< ||r|| with the Dirichlet rows (residual tests only)
  bool boundary_reached = true;                     ///< the iterate holds its Dirichlet targets on every rank
};

class ConvergenceTest {
 public:
  virtual ~ConvergenceTest() = default;
  /// A solve begins.
  virtual void begin() {}
  /// Whether accepts() needs the iterate's residual. When it does not, it is asked before the
  /// assembly, and an accepted iterate's assembly gives the residual alone (for the record).
  virtual bool needs_residual() const = 0;
  virtual bool accepts(const IterateState& state) = 0;
};

/// ||r|| <= rtol max_k ||R(x_k)|| or ||r|| <= atol, r the residual on the free dofs and R the
/// full one: the reactions at the Dirichlet dofs are of the size of the internal forces even
/// where the free residual starts at zero, as when only boundary data drive the problem. Only
/// once the boundary is reached.
///
/// Round-off bounds the residual from below by ~eps times the stress scale (F^T F - I cancels
/// digits near F = I), which can exceed rtol times the reference when the motion is small. So a
/// residual already under sqrt(rtol) of the reference that no longer falls (by 2x per
/// iteration, where Newton would square it) has reached that floor: accepted too.
class ResidualTest final : public ConvergenceTest {
 public:
  ResidualTest(double relative_tolerance, double absolute_tolerance)
      : rtol_(relative_tolerance), atol_(absolute_tolerance) {}
  void begin() override;
  bool needs_residual() const override { return true; }
  bool accepts(const IterateState& state) override;

 private:
  double rtol_, atol_;
  double reference_ = 0.0, previous_ = -1.0;
};

/// Every measure of the last update under the tolerance, after at least one update.
class IncrementTest final : public ConvergenceTest {
 public:
  explicit IncrementTest(double tolerance) : tolerance_(tolerance) {}
  bool needs_residual() const override { return false; }
  bool accepts(const IterateState& state) override;

 private:
  double tolerance_;
};

/// ||r|| over the owned dofs that are not Dirichlet, summed in dof order (collective).
double free_norm(const la::Vector& r, const std::vector<char>& is_dirichlet, MPI_Comm comm);

}  // namespace fsilab::nonlinear
