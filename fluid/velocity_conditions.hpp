#pragma once
/// The Dirichlet velocity data of a P1 (u, p) space, dof = node * (dim+1) + component, and the
/// residual-form force on a boundary: what the fluid solver and the unified continuum impose
/// and measure alike.

#include "core/assembler.hpp"
#include "core/function_space.hpp"

#include <array>
#include <functional>
#include <map>
#include <vector>

namespace fsilab::fluid {

/// u = value(x, t) on the facets of `markers`, in the steps that end at a t where `imposed`
/// holds (always when it is empty); in the others the boundary is left natural (do-nothing).
struct VelocityCondition {
  std::vector<int> markers;
  std::function<std::array<double, 3>(const std::array<double, 3>& x, double t)> value;
  std::function<bool(double t)> imposed = nullptr;
};

class VelocityConditions {
 public:
  /// Imposes the listed velocity components of the condition (all when `only` is empty).
  void add(const Assembler& assembler, int dim, VelocityCondition condition, const std::vector<int>& only = {});

  /// Dof -> value at time t (steady), or the mean of t - k and t: the unknown of the
  /// cG(1)cG(0) step is Ū = (U^n + U^{n-1})/2. Later conditions win at shared nodes (a
  /// no-slip wall over the inlet's corner node).
  std::map<int, double> values(const FunctionSpace& space, double t, double k, bool steady) const;

 private:
  std::vector<VelocityCondition> conditions_;
  std::vector<int> dofs_;  ///< per condition, flattened with offsets below
  std::vector<std::size_t> offsets_ = {0};
};

/// Force on the facets of `markers`: minus the residual summed over the rows of their
/// velocity dofs (the residual form with v = 1 on the body). Collective.
std::array<double, 3> residual_force(const Assembler& assembler, const la::Vector& residual,
                                     const std::vector<int>& markers, int dim, MPI_Comm comm);

}  // namespace fsilab::fluid
