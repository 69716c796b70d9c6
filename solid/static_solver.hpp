#pragma once
/// The static problem f_int(u) = s f_ext with u = s g on the Dirichlet dofs, solved for the
/// load factors s = 1/n, 2/n, ..., 1 in turn (load stepping): each step starts Newton from
/// the previous equilibrium, inside its quadratic convergence region.

#include "core/assembler.hpp"
#include "solid/newton.hpp"
#include "solid/solid_operator.hpp"

#include <functional>
#include <vector>

namespace fsilab::solid {

struct LoadStep {
  double load_factor = 1.0;
  NewtonReport newton;
  double seconds = 0.0;
};

struct StaticSettings {
  int load_steps = 1;
  NewtonSettings newton;
};

/// u (owned map) holds the initial guess and returns the equilibrium. Calls `on_step` after
/// each load step. Throws fsilab::Diverged (with the residual history) when Newton fails.
std::vector<LoadStep> solve_static(const SolidOperator& op, la::Vector& u, const DirichletBC& bc, LinearSolver& solver,
                                   const StaticSettings& settings,
                                   const std::function<void(const LoadStep&)>& on_step = {});

}  // namespace fsilab::solid
