#pragma once
/// The unified continuum (paper §3.3–3.5, DESIGN §3.4): one P1 velocity/pressure field over
/// fluid and solid on one moving mesh, a phase per cell (theta = 1 fluid, 0 solid).
///
/// Per step t^{n-1} -> t^n, in the midpoint velocity Ū (as the fluid solver, fluid/gls_cell.hpp):
///  * fluid cells: the fluid's P1–P1 GLS cG(1)cG(0) cell, on the mesh at t^n, with the mesh
///    velocity M of the step;
///  * solid cells: the solid's momentum balance on the reference cell with the stress state
///    F (unified/solid_cell.hpp); the mesh moves with the material, x^n = x^{n-1} + k Ū at
///    every vertex of a solid cell (so M = Ū there, and U − M = 0 on the interface);
///  * the fluid part of the mesh follows by the linear smoother (continuum_mesh_motion.hpp).
/// One nonlinear iteration per step treats all three at once: Newton in (Ū, P) with the
/// solid's consistent tangent and the fluid's Newton (or Picard) convection, the mesh moved
/// from each iterate (a fixed point in the geometry, which the tangent leaves out); it stops
/// when the relative increments of velocity and pressure both fall below the tolerance. The
/// pressure is the fluid's: its equation holds on the fluid cells, and at a vertex with no
/// fluid cell it is zero — the solid's volumetric response is its law's. With
/// `solid_incompressible` the pressure and its constraint hold in the solid cells as well, and
/// the solid's stress is deviatoric minus p I (solid_pressure.hpp); its deviatoric part is a
/// law at F or, with `rate_form`, the paper's rate equation (7) (rate_form_cell.hpp).
///
/// A step that does not converge (or inverts a cell) is redone as two half steps, down to
/// `max_cut_backs` halvings; then the run stops with the cause (Diverged). Never accepted
/// silently.
///
/// The parts, each in its own file: the phase per cell and its cell kernel (phase.hpp,
/// phase_kernel.hpp: fluid_kernel.hpp, elastic_solid_kernel.hpp), the solid cells' stress
/// state (solid_state.hpp), the cut-backs (step_controller.hpp), the mesh motion
/// (continuum_mesh_motion.hpp) and the material probe (material_probe.hpp). This class holds
/// them together: the step's nonlinear iteration, its Dirichlet conditions, the acceptance.
///
/// Forces on a body: minus the residual of the cells whose kernel carries the fluid's load
/// (the fluid cells), summed over the velocity rows of the body's vertices — the same residual form as the fluid
/// solver's and the partitioned coupling's interface forces, so that every strategy measures drag and lift alike.

#include "core/assembler.hpp"
#include "core/checkpoint.hpp"
#include "core/factorization_reuse.hpp"
#include "core/function_space.hpp"
#include "core/linear_solver.hpp"
#include "core/nonlinear_solver.hpp"
#include "fluid/backflow_stabilization.hpp"
#include "fluid/fluid_parameters.hpp"
#include "fluid/navier_stokes.hpp"
#include "fluid/quality_smoother.hpp"
#include "solid/material.hpp"
#include "unified/boundary_traction.hpp"
#include "unified/continuum_mesh_motion.hpp"
#include "unified/elastic_solid_parameters.hpp"
#include "unified/material_probe.hpp"
#include "unified/phase.hpp"
#include "unified/solid_state.hpp"
#include "unified/split_iteration.hpp"
#include "unified/split_relaxation.hpp"
#include "unified/step_controller.hpp"

#include <Eigen/Dense>
#include <Teuchos_ParameterList.hpp>

#include <array>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace fsilab::unified {
struct UnifiedSettings {
  double tolerance = 1e-6;  ///< relative increments of velocity and pressure
  int max_iterations = 25;
  int max_cut_backs = 3;  ///< halvings of a failed step before the run stops
  /// The nonlinear quality smoother (paper §3.5.2) runs `quality_steps` pseudo-steps after the
  /// linear one whenever the fluid cells' minimum quality has fallen below this fraction of
  /// its initial value (Unicorn: 0.75, with 2 steps); 0 leaves it off.
  double quality_threshold = 0.0;
  int quality_steps = 2;
  /// Each nonlinear iteration one coupled (U, P) solve, or Unicorn's split: pressure, then
  /// momentum (split_iteration.hpp).
  bool split = false;
  /// The split sweep's relaxation (split_relaxation.hpp); the coupled solve ignores it.
  SplitRelaxationSettings split_relaxation;
  /// The coupled solve's Jacobian reuse. 0: Newton, a new factorization every iteration. In
  /// (0, 1): keep the factorization (of an earlier iteration or step, same k) while each
  /// iteration shrinks the increment by at least this factor, and refactor once it does not —
  /// a chord iteration that trades a few more back-substitutions for far fewer
  /// factorizations where the Jacobian moves slowly (small steps, FSI2/FSI3).
  double refactor_contraction = 0.0;
  /// A step's iteration starts from the last step's trend (U^n + k/2 dU/dt for the mean
  /// velocity, P^n + k dP/dt), dU/dt and dP/dt the last step's difference quotients, instead
  /// of from (U^n, P^n): the start is then second-order close to Ū where the motion is smooth,
  /// and the iteration has less to do. Off: the constant start.
  bool extrapolate = false;
  /// The solid cells share the continuum's pressure and its constraint div u = 0 (the
  /// paper's incompressible leaflets): their stress is the incompressible neo-Hookean of the
  /// law's shear modulus minus p I (solid_pressure.hpp). Off: the law's own stress, the
  /// pressure zero where no fluid cell reaches.
  bool solid_incompressible = false;
  /// With solid_incompressible: the bulk modulus kappa of a penalty kappa/2 (J - 1)^2 added to
  /// the solid's energy. The P1 constraint holds one weighted sum of cell volumes per vertex,
  /// and at the interface that sum is shared with the fluid's cells, so a leaflet one or two
  /// cells thick, all of whose vertices are on the interface, has no constraint of its own
  /// and its cells' volumes drift; the penalty holds each cell's. It vanishes where J = 1, so
  /// it leaves an incompressible motion, and with it the continuous problem, unchanged.
  double solid_volume_penalty = 0.0;
  /// The solid stress as the paper's rate form (7), tau carried per cell (rate_form_cell.hpp),
  /// instead of a law evaluated at F (path (b)). Needs solid_incompressible: (7) is the
  /// deviatoric neo-Hookean response of the law's shear modulus, the pressure the rest.
  bool rate_form = false;
};

struct SolidMaterial {
  solid::Material law;
  double rho = 1000.0;
  std::vector<double> gravity;  ///< per unit mass; empty: none
};

/// What one step did (summed over its cut-back sub-steps).
struct UnifiedStepResult {
  int iterations = 0;  ///< nonlinear iterations
  long linear_iterations = 0;
  int sub_steps = 1;  ///< 2^cuts when the step was cut back
  int cut_backs = 0;
  int factorizations = 0;                    ///< of the coupled Jacobian (Newton: one per iteration)
  int rest_starts = 0;                       ///< attempts begun again from rest (attempt())
  std::vector<std::string> cut_back_causes;  ///< why each failed attempt failed, in order
  double velocity_increment = 0.0, pressure_increment = 0.0, residual_norm = 0.0;
  double assembly_seconds = 0.0, solve_seconds = 0.0, mesh_seconds = 0.0;
  double setup_seconds = 0.0;      ///< of solve_seconds: the factorizations or preconditioner builds
  double smoothing_seconds = 0.0;  ///< of mesh_seconds: the quality smoother's pseudo-steps
};

class UnifiedContinuum {
 public:
  /// `solid_cell`: per local cell, 1 for solid (theta = 0). `fixed`: facet tags the mesh does
  /// not move (the channel's walls, the cylinder). The current coordinates are the reference.
  UnifiedContinuum(Mesh& mesh, std::vector<char> solid_cell, const fluid::FluidParameters& fluid, SolidMaterial solid,
                   UnifiedSettings settings, const std::vector<int>& fixed, const Teuchos::ParameterList& solver);
  ~UnifiedContinuum();

  const FunctionSpace& space() const { return space_; }  ///< P1, (u, p) per vertex
  const Assembler& assembler() const { return assembler_; }
  /// U, P at the last accepted step with this rank's ghosts.
  la::Vector ghosted_solution() const;
  /// The shear modulus of the solid's law (the incompressible stress's mu).
  double solid_shear_modulus() const { return solid_.shear_modulus; }
  const Mesh& mesh() const { return *mesh_; }
  int dim() const { return mesh_->dim; }
  double theta(int cell) const { return unified::theta(phase_[cell]); }

  la::Vector& solution() { return *solution_; }
  const la::Vector& solution() const { return *solution_; }

  /// Imposes the listed velocity components of the condition (all when `only` is empty).
  void add_velocity_condition(fluid::VelocityCondition condition, const std::vector<int>& only = {});
  /// The do-nothing outflow boundaries, where the split iteration anchors its pressure block
  /// (alone a Neumann problem); the coupled solve does not need them.
  void set_outflow(const std::vector<int>& markers);
  /// The fluid's backflow stabilization on the facets of `markers` (its beta from the fluid's
  /// parameters; fluid/backflow_stabilization.hpp).
  void stabilize_backflow(const std::vector<int>& markers);
  /// Zero velocity at these owned velocity dofs from the next step on, beside the conditions:
  /// a vertex set that no facet group names (a hinge's axis, a leaflet locked at its stop, a
  /// valve closed rigidly). Each holder (`by`) has its own set, which replaces its set before.
  void hold_velocity(const std::string& by, std::vector<int> dofs);
  /// The owned velocity dofs of the vertices of these local cells.
  std::vector<int> velocity_dofs_of_cells(const std::vector<int>& cells) const;
  /// Between steps, moves the listed local solid vertices to `x` (dim coordinates each): a
  /// rigid placement of a solid part (a leaflet turned to its start, or back onto its stop).
  /// The fluid part of the mesh follows by the smoother, each solid cell's state follows its
  /// geometry (exact for a rigid motion). Collective.
  void place_solid(const std::vector<int>& vertices, const std::vector<double>& x);
  /// The fluid cells' residual at the last iterate (owned dofs): minus the fluid's nodal forces.
  const la::Vector& fluid_residual() const { return *fluid_residual_; }

  /// The traction -pressure n on the facets of `markers` (n outward, on the current mesh) in
  /// the steps from now on, until set again (boundary_traction.hpp): an outlet's pressure.
  void set_boundary_pressure(const std::vector<int>& markers, double pressure);
  /// Volume flow rate of U^n through the facets of `markers`, int U.n ds with n outward on the
  /// current mesh (per unit depth in 2D). Collective.
  double flow_rate(const std::vector<int>& markers) const;

  /// Advances from t - k to t, cutting the step back if it must. Throws Diverged.
  UnifiedStepResult step(double t, double k);
  /// The steady state with the boundary data of time t, from the present state: one Newton
  /// iteration on the steady system (steady_state.cpp). Throws Diverged.
  UnifiedStepResult solve_steady(double t);

  /// The cells (local indices) become `to` in their present configuration, between steps:
  /// a cell that turns solid starts stress-free with the material of its phase, a released one
  /// is fluid again, and the mesh motion and the quality smoother hold the new solid vertices.
  /// Collective (every rank calls it, with its own cells, possibly none).
  void switch_phase(const std::vector<int>& cells, Phase to);
  /// The contact-closed cells' material (contact.hpp): the leaflets' law with the fluid's
  /// density, so that closing a cell keeps its mass.
  void set_closed_material(SolidMaterial closed);
  /// A first Piola–Kirchhoff stress per local cell added to the elastic solid's (empty: none).
  void set_prestress(std::vector<Eigen::Matrix3d> prestress);
  Phase phase(int cell) const { return phase_[cell]; }
  /// The reference configuration of the mesh motion (the mesh as built or as last switched).
  const std::vector<double>& motion_reference() const { return motion_->reference(); }

  /// Force of the fluid on the facets of `markers` (collective).
  std::array<double, 3> force_on(const std::vector<int>& markers) const;
  /// Displacement of the material point X (reference configuration), interpolated (collective).
  std::array<double, 3> displacement_at(const std::array<double, 3>& X) const;
  /// Largest |F^n - F(geometry)| over the solid cells: the state and the mesh agree (collective).
  double stress_state_drift() const { return solid_state_.geometry_drift(); }
  /// With rate_form: the largest |tau - mu (F F^T - I)| / mu over the solid cells, how far the
  /// integrated rate form (7) has drifted from the neo-Hookean stress it integrates (collective).
  double rate_stress_drift() const { return solid_state_.rate_drift(); }
  /// The carried stress tau per local cell (zero unless rate_form), top-left D x D used.
  const std::vector<Eigen::Matrix3d>& solid_stresses() const { return solid_state_.stresses(); }
  const std::vector<Eigen::Matrix3d>& deformation_gradients() const { return solid_state_.deformation_gradients(); }
  /// How far the solid is from keeping its volume: the relative change of its total volume,
  /// and the largest |det F - 1| of a cell (collective).
  using VolumeChange = SolidVolumeChange;
  VolumeChange solid_volume_change() const { return solid_state_.volume_change(); }
  std::string solver_description() const { return solver_.description(); }

  /// Everything a step needs (DESIGN §7): U and P, the mesh coordinates, F per cell, the
  /// phase, and the mesh motion's reference (the mesh as it stood at the last phase change: a
  /// contact, a release; the mesh this solver was built on before any); `state` carries time,
  /// step and the caller's counters (unified_checkpoint.cpp). A restart builds the solver from
  /// the same case first.
  void write_checkpoint(const std::string& path, const CheckpointState& state) const;
  /// Restores what write_checkpoint saved (on any rank count), the mesh motion rebuilt on its
  /// reference; throws naming the file if its phase is not this case's.
  CheckpointState read_checkpoint(const std::string& path);

  /// Times the nonlinear smoother ran (over all iterations of all steps so far).
  long quality_smoothings() const { return quality_smoothings_; }
  /// Minimum quality of the fluid cells (collective).
  double fluid_min_quality() const;
  /// Where the worst fluid cell is and how many of its vertices move with the solid, for the
  /// message of a run that stops on an inverted mesh (collective).
  std::string worst_fluid_cell() const;

 private:
  /// The step's Dirichlet conditions on the iterate.
  DirichletBC dirichlet(double t, double k) const;
  /// One try at the step t - k -> t; throws Diverged, leaving the state to be rewound.
  UnifiedStepResult attempt(double t, double k);
  /// The step's nonlinear problem for core's NonlinearSolver: the mesh moved from each iterate
  /// before its assembly, the relative increments, and with the split iteration its sweep
  /// (and relaxation) as the linear step. The vectors are the attempt's, alive while it runs.
  nonlinear::Problem step_problem(la::Vector& w_ghosted, const la::Vector& old_ghosted,
                                  const std::vector<double>& x_old, const DirichletBC& bc, double t, double k);
  /// J dw = rhs = -r at the iterate (J omitted: the residual alone); false if a cell inverted.
  template <int D>
  bool assemble(la::FECrsMatrix* J, la::FEMultiVector& rhs, la::FEMultiVector& fluid_residual,
                const la::Vector& w_ghosted, const la::Vector& old_ghosted, double k) const;
  /// The assembly at the iterate for the nonlinear solver (the fluid cells' residual into
  /// fluid_residual_); throws Diverged if a cell inverted.
  nonlinear::Linearization linearize(const la::Vector& w_ghosted, const la::Vector& old_ghosted, double t, double k,
                                     int iteration, bool jacobian);
  void move_mesh(const la::Vector& w_ghosted, const std::vector<double>& x_old, double k);
  /// The step's start with the Dirichlet values: the last state (extrapolated, if asked), or
  /// the same at rest (no velocity: the mesh stays where the last step left it).
  la::Vector first_iterate(const DirichletBC& bc, double k, bool at_rest) const;
  /// The converged iterate becomes the state at t^n: U^n = 2 Ū - U^{n-1}, P^n, F^n and tau^n.
  void accept(const la::Vector& w, double k);
  /// The steady solve's U and P from its iterate (owned values): the solid at rest.
  void accept_steady(const double* w);
  /// The steady solve's relative increment of the solid's displacement (collective).
  double solid_displacement_increment(const la::Vector& dw, const la::Vector& w) const;
  /// The vertex sets that follow the phases: the solid vertices, the mesh motion and the
  /// quality smoother that hold them, the pressure dofs with no fluid cell.
  void follow_phases();
  void set_pressure_dofs();
  void make_quality_smoother();
  /// The distributed vectors of the checkpoint (unified_checkpoint.cpp), the mesh motion's
  /// reference coordinates in `motion_reference`.
  std::vector<CheckpointVector> vectors(la::Vector& motion_reference) const;
  /// The state a failed attempt is rewound to, saved now.
  StepController::Rewind save();

  Mesh* mesh_;
  std::vector<Phase> phase_;
  std::vector<char> solid_vertex_;
  fluid::FluidParameters fluid_;
  ElasticSolidParameters solid_, closed_;
  std::vector<Eigen::Matrix3d> prestress_;
  UnifiedSettings settings_;
  FunctionSpace space_;
  Assembler assembler_;
  LinearSolver solver_;
  FactorizationReuse reuse_;  ///< of the coupled Jacobian's factorization in solver_
  std::vector<int> fixed_;
  Teuchos::ParameterList solver_list_;
  std::unique_ptr<ContinuumMeshMotion> motion_;
  SolidState solid_state_;
  StepController controller_;
  Teuchos::RCP<la::Vector> solution_, fluid_residual_;
  Teuchos::RCP<la::Vector> rate_;  ///< (U^n - U^{n-1}) / k, (P^n - P^{n-1}) / k: the extrapolated start's
  std::vector<double> mesh_velocity_;
  fluid::VelocityConditions conditions_;
  BoundaryTraction boundary_traction_;
  std::vector<int> solid_pressure_dofs_;  ///< owned pressure dofs with no fluid cell: p = 0
  std::vector<int> outflow_pressure_dofs_;
  std::map<std::string, std::vector<int>> held_velocity_dofs_;
  fluid::BackflowStabilization backflow_;
  std::vector<int> dirichlet_dofs_;  ///< the last step's, to see a condition switch  ///< hold_velocity, by holder
  std::unique_ptr<fluid::QualitySmoother> quality_smoother_;
  std::unique_ptr<SplitIteration> split_;                 ///< when settings_.split
  std::unique_ptr<SplitRelaxation> split_relaxation_;     ///< when settings_.split
  std::unique_ptr<SplitRelaxation> steady_acceleration_;  ///< of the steady solve's Newton map (steady_state.cpp)
  mutable std::unique_ptr<MaterialProbe> probe_;          ///< of the last point asked for
  bool steady_ = false;  ///< within solve_steady: the kernels, conditions and acceptance of the steady system
  double initial_fluid_quality_ = 1.0;
  long quality_smoothings_ = 0;
  double smoothing_seconds_ = 0.0;  ///< in the quality smoother, summed over the run
};

}  // namespace fsilab::unified
