#pragma once
/// Incompressible Navier–Stokes on a moving mesh: P1–P1, cG(1)cG(0), simplified GLS — the
/// paper's eq. (13)–(14) (DESIGN §3.1).
///
/// For each step k = t^n - t^{n-1}, find U^n, P^n (P1 in space, U linear and P constant in time):
///   (rho (U^n - U^{n-1})/k + rho ((Ū - M).grad) Ū, v) + (2 mu eps(Ū) - P I, grad v) + (div Ū, q)
///   + (delta1 (rho (Ū - M).grad Ū + grad P), rho (Ū - M).grad v + grad q) + (delta2 div Ū, div v) = 0
/// with Ū = (U^n + U^{n-1})/2 (Crank–Nicolson by the midpoint rule in time), M the mesh
/// velocity, delta1 = kappa1/rho (k^-2 + |U^{n-1} - M|^2 h^-2)^(-1/2), delta2 = kappa2 rho h |U^{n-1}|,
/// h the cell's longest edge. The unknown solved for is Ū itself (then U^n = 2 Ū - U^{n-1}),
/// which makes the scheme one nonlinear problem per step in (Ū, P): its Dirichlet data are
/// (g^n + g^{n-1})/2, and the steady mode is the same problem without the time derivative.
///
/// The nonlinear iteration is Newton on the convection (Galerkin and GLS residual; delta and
/// the GLS test function frozen) or Picard, each linear system one fully coupled (U, P) solve
/// through the LinearSolver facade (UMFPACK direct, or BiCGStab + block-Jacobi ILU(0) as in the
/// paper), on core's NonlinearSolver: each factored step solves A(w) w_new = b(w) for the new
/// iterate, a chord step (FactorizationReuse) solves for the increment on the new residual.
/// It stops when the relative increments of U and P both fall below the tolerance; a step
/// that does not converge throws Diverged — never accepted silently.
///
/// The discrete residual r = A(x) x - b(x) of the last accepted iterate is kept: it is exactly
/// the nonlinear residual (the linearization is exact at its own point), and its rows on the
/// nodes of a body give the force on that body (forces.hpp).
///
/// The mesh is held by reference and may move between steps (ALE): every geometric quantity
/// is recomputed from the current coordinates at each assembly. Nodal values are carried from
/// one mesh configuration to the next unchanged (the ALE map), which with M entering only
/// through U - M makes a uniform flow stay uniform under any mesh motion.
///
/// A prescribed pressure p on a boundary enters as the traction -p n (add_traction_condition):
/// the facet term -(p n, v)_Gamma on the right-hand side, p taken as the mean of p(t - k) and
/// p(t) like the Dirichlet data. It is the natural condition of the viscous form, so with the
/// symmetric form it means sigma n = -p n and with the laplacian form mu du/dn - p n = -p n;
/// a do-nothing boundary is p = 0. A Windkessel outlet (add_windkessel_outlet) is such a
/// pressure, p_out from the 0D model held over each step (windkessel_outlet.hpp).
///
/// Not implemented yet: body forces, the split (pressure / momentum) iteration of Unicorn.

#include "core/assembler.hpp"
#include "core/factorization_reuse.hpp"
#include "core/function_space.hpp"
#include "core/linear_solver.hpp"
#include "core/nonlinear_solver.hpp"
#include "fluid/backflow_stabilization.hpp"
#include "fluid/fluid_parameters.hpp"
#include "fluid/velocity_conditions.hpp"
#include "fluid/windkessel_outlet.hpp"

#include <Teuchos_ParameterList.hpp>

#include <array>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace fsilab::fluid {

/// The traction -pressure(t) n on the facets of `markers` (n the outward normal of the current
/// configuration).
struct TractionCondition {
  std::vector<int> markers;
  std::function<double(double t)> pressure;
};

/// What one step (or the steady solve) did.
struct StepResult {
  int iterations = 0;          ///< nonlinear iterations (= linear solves)
  int factorizations = 0;      ///< of the Jacobian (one per iteration unless it is reused)
  long linear_iterations = 0;  ///< Krylov iterations, summed
  double velocity_increment = 0.0, pressure_increment = 0.0;  ///< last relative increments
  double residual_norm = 0.0;                                 ///< ||r|| on the free dofs at the accepted iterate
  double assembly_seconds = 0.0, solve_seconds = 0.0;
  double setup_seconds = 0.0;  ///< of solve_seconds: the factorizations or preconditioner builds
};

class NavierStokes {
 public:
  NavierStokes(Mesh& mesh, const FluidParameters& parameters, const Teuchos::ParameterList& solver);

  const FunctionSpace& space() const { return space_; }  ///< P1, dim+1 components (u, p)
  const Mesh& mesh() const { return *mesh_; }
  const FluidParameters& parameters() const { return parameters_; }
  int dim() const { return mesh_->dim; }

  /// U^n, P^n (owned map; dof = node * (dim+1) + component, pressure last).
  la::Vector& solution() { return *solution_; }
  const la::Vector& solution() const { return *solution_; }
  /// Mesh velocity M at each local vertex (dim values per vertex, Mesh::x layout); zero unless set.
  std::vector<double>& mesh_velocity() { return mesh_velocity_; }

  /// Imposes the listed velocity components of the condition (all when empty).
  void add_velocity_condition(VelocityCondition condition, const std::vector<int>& components = {});
  /// u = M on the facets of `markers`, each dof taking the mesh velocity at its own vertex: a
  /// wall that moves with the mesh (the interface of a coupled run, whose motion the mesh
  /// follows). It wins over every velocity condition at shared nodes.
  void add_mesh_velocity_condition(const std::vector<int>& markers);
  void add_traction_condition(TractionCondition condition);
  /// The traction -p_out n on the facets of `markers`, p_out from the Windkessel of `settings`,
  /// which every step() begins at its start time and advances with the step's outward flow
  /// rate through those facets.
  void add_windkessel_outlet(std::vector<int> markers, const WindkesselSettings& settings);
  /// The backflow stabilization on the facets of `markers` with the parameters' beta
  /// (backflow_stabilization.hpp).
  void stabilize_backflow(const std::vector<int>& markers);
  /// The outlet's Windkessel, or nullptr.
  const WindkesselOutlet* windkessel() const { return windkessel_.get(); }
  /// u = 0 at the local vertices `vertices` (their owned nodes), over every other velocity
  /// condition: a region held at rest (a closed valve's plug in the partitioned model). Replaces
  /// the previous set; an empty list releases them.
  void hold_at_rest(const std::vector<int>& vertices);
  /// Fixes P at the mesh vertex nearest to `point` (for enclosed flows, where P is otherwise
  /// determined only up to a constant).
  void pin_pressure(const std::array<double, 3>& point, double value);

  /// Advances from t - k to t. Throws Diverged if the iteration does not converge.
  StepResult step(double t, double k);
  /// The steady state (boundary data at time t).
  StepResult solve_steady(double t = 0.0);

  /// Residual of the accepted iterate (owned map), for forces.
  const la::Vector& residual() const { return *residual_; }
  /// Force exerted by the fluid on the facets of `markers`: minus the residual summed over the
  /// rows of their velocity dofs (the residual form with v = 1 on the body). Collective.
  std::array<double, 3> force_on(const std::vector<int>& markers) const;
  /// Volume flow rate of U^n through the facets of `markers`: int U.n ds with n outward, on
  /// the current configuration (per unit depth in 2D). Collective.
  double flow_rate(const std::vector<int>& markers) const;
  /// The solver's description ("direct KLU2"), for summaries.
  std::string solver_description() const { return solver_.description(); }

 private:
  StepResult iterate(double t, double k, bool steady);
  /// The assembly at the iterate w for the nonlinear solver: the residual into residual_, and
  /// with `jacobian` the Picard-form system A(w) w_new = b(w) as well.
  nonlinear::Linearization linearize(const la::Vector& w, const la::Vector& old_ghosted, la::Vector& w_ghosted,
                                     double t, double k, bool steady, bool jacobian);
  DirichletBC dirichlet(double t, double k, bool steady) const;
  /// The linearization at the iterate: A(w) into A and b(w) into b; with no A, b - A(w) w
  /// (minus the residual) into b.
  template <int D>
  void assemble(la::FECrsMatrix* A, la::FEMultiVector& b, const la::Vector& iterate_ghosted,
                const la::Vector& previous_ghosted, double k, bool steady) const;
  /// Adds -(p n, v) over the traction facets to b (local values, owned + shared).
  void add_tractions(double* b, double t, double k, bool steady) const;

  Mesh* mesh_;
  FluidParameters parameters_;
  FunctionSpace space_;
  Assembler assembler_;
  LinearSolver solver_;
  Teuchos::RCP<la::Vector> solution_, residual_;
  std::vector<double> mesh_velocity_;
  FactorizationReuse reuse_;  ///< of the factorization in solver_
  VelocityConditions conditions_;
  std::vector<int> mesh_velocity_dofs_;  ///< where u = M (add_mesh_velocity_condition)
  std::vector<int> rest_dofs_;           ///< where u = 0 (hold_at_rest)
  std::vector<TractionCondition> tractions_;
  BackflowStabilization backflow_;
  std::shared_ptr<WindkesselOutlet> windkessel_;  ///< shared with its traction condition
  std::vector<int> windkessel_markers_;
  int pinned_dof_ = -1;  ///< owned local dof of the pinned pressure, or -1
  double pinned_value_ = 0.0;
};

}  // namespace fsilab::fluid
