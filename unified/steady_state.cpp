// The unified continuum's steady solve (time.steady): the steady FSI problem itself rather
// than the state a pseudo-time march reaches.
//
// Unknowns: (U, P) at the fluid's vertices; at a vertex of the solid, the displacement d of
// the solve over the scale k (the step's x^n = x^{n-1} + k Ū with k = 1 s, so Ū there is d in
// metres). The velocity is zero on the solid, and so on the interface, in the steady state:
// the fluid cells read zero there (fluid_kernel.hpp). Equations: the fluid's steady GLS cells
// (no time derivative, delta1 with fluid.steady_k), the solid cells' static balance at F^n
// (solid_cell.hpp), and at the interface vertices the sum of the two — the balance of the
// fluid's load with the solid's stress. Newton with the solid's tangent and the fluid's Newton
// convection; the mesh moves from each iterate as when marching (the solid's vertices with
// it, the fluid's by the smoother), a fixed point in the geometry that the tangent leaves out.
// Convergence: the relative increments of velocity, pressure and the solid's displacement.
//
// That fixed point converges slowly on its own: a flag bent by d meets the flow at an angle
// and takes a lift that bends it further (or back), a load of the order of its own stiffness
// times d in FSI1, which Newton's matrix does not see. So the Newton map w -> w + dw is
// accelerated by IQN-ILS on the whole iterate (split_relaxation.hpp, the split sweep's
// accelerator, with omega = 1: its first update is Newton's), whose secants learn the few
// modes the matrix misses.
//
// The alternatives: a march with ever longer steps reaches the same state, but the midpoint
// rule's U^n = 2 Ū - U^{n-1} swings at long steps and the stress is the step's mean, so every
// step has to be accurate in time; a displacement unknown on the solid alongside the velocity
// would double the solid's rows for nothing, since Ū = d / k carries it exactly.

#include "unified/unified_continuum.hpp"

#include <cmath>
#include <stdexcept>

namespace fsilab::unified {

namespace {

/// x^n = x^{n-1} + k Ū on the solid: with k = 1 s the solid's unknown is its displacement in m.
constexpr double displacement_scale = 1.0;

}  // namespace

UnifiedStepResult UnifiedContinuum::solve_steady(double t) {
  if (settings_.split)
    throw std::invalid_argument("time.steady: the steady solve is the coupled Newton, not unified.iteration: split");
  if (settings_.rate_form || settings_.solid_incompressible)
    throw std::invalid_argument(
        "time.steady: the steady solve takes the solid's law at F (unified.solid_stress: deformation-gradient, "
        "unified.solid_incompressible: false)");
  if (!steady_acceleration_)
    steady_acceleration_ =
        std::make_unique<SplitRelaxation>(SplitRelaxationSettings{"iqn-ils", 1.0}, dim(), fluid_.rho, mesh_->comm);
  steady_ = true;
  struct Marching {  // back to the march however the solve ends
    bool& steady;
    ~Marching() { steady = false; }
  } marching{steady_};
  return attempt(t, displacement_scale);
}

void UnifiedContinuum::accept_steady(const double* w) {
  const int d = dim(), nc = d + 1;
  auto u = solution_->getDataNonConst(0);
  for (int n = 0; n < space_.num_owned_nodes(); ++n) {
    const bool at_rest = solid_vertex_[space_.node_vertex(n)] != 0;
    for (int c = 0; c < nc; ++c) {
      const int i = n * nc + c;
      u[i] = c < d && at_rest ? 0.0 : w[i];
    }
  }
}

double UnifiedContinuum::solid_displacement_increment(const la::Vector& dw, const la::Vector& w) const {
  const int d = dim(), nc = d + 1;
  auto a = dw.getData(0);
  auto x = w.getData(0);
  double local[2] = {0.0, 0.0}, global[2] = {0.0, 0.0};
  for (int n = 0; n < space_.num_owned_nodes(); ++n) {
    if (!solid_vertex_[space_.node_vertex(n)]) continue;
    for (int c = 0; c < d; ++c) {
      local[0] += a[n * nc + c] * a[n * nc + c];
      local[1] += x[n * nc + c] * x[n * nc + c];
    }
  }
  MPI_Allreduce(local, global, 2, MPI_DOUBLE, MPI_SUM, mesh_->comm);
  if (global[1] == 0.0) return global[0] == 0.0 ? 0.0 : 1.0;  // no solid, or it has not moved yet
  return std::sqrt(global[0] / global[1]);
}

}  // namespace fsilab::unified
