// The case-file keys of the unified continuum solver (unified/unified_continuum.hpp): its
// section of the schema. The method is DESIGN §3.4; the case's fluid, solid and coupling
// sections (regions, interface, fixed facets) are shared with the partitioned solver.
#include "core/case_schema.hpp"

namespace fsilab {

namespace {

void add_unified_iteration_keys(Schema& s) {
  s.section("unified")
      .only_when("problem", {"fsi"})
      .describe("the monolithic unified-continuum solver (strategy unified)");
  s.number("unified.tolerance")
      .default_to(1e-6)
      .greater_than(0)
      .describe("relative increments of velocity and pressure at which a step's iteration stops");
  s.integer("unified.max_iterations")
      .default_to(25)
      .at_least(1)
      .describe("nonlinear iterations per step before a cut-back");
  s.integer("unified.max_cut_backs")
      .default_to(3)
      .at_least(0)
      .at_most(10)
      .describe("halvings of a step that failed to converge, before the run stops as diverged");
  s.string("unified.iteration")
      .default_to("coupled")
      .one_of({"coupled", "split"})
      .describe("per nonlinear iteration one coupled (U, P) solve, or Unicorn's split: pressure, then momentum");
  s.string("unified.split_relaxation")
      .default_to("iqn-ils")
      .one_of({"none", "constant", "aitken", "iqn-ils"})
      .describe(
          "the coupling scheme that updates the split sweep's iterate (the sweep as a fixed-point map): "
          "none (w += dw, which diverges next to a compliant solid at low density ratio), constant omega, "
          "Aitken, IQN-ILS");
  s.number("unified.split_omega")
      .default_to(0.5)
      .greater_than(0)
      .at_most(1)
      .describe("the constant omega; Aitken's first omega and IQN-ILS's first relaxation of each step");
  s.number("unified.refactor_contraction")
      .default_to(0.0)
      .at_least(0)
      .below(1)
      .describe(
          "0: Newton, a new factorization each iteration; in (0, 1): reuse the coupled Jacobian's "
          "factorization (across iterations and steps of the same dt) while each iteration shrinks the "
          "increment by this factor, refactor when it does not (a restart then equals the whole run to the "
          "iteration's tolerance, not to round-off)");
  s.string("unified.start")
      .default_to("constant")
      .one_of({"constant", "extrapolated"})
      .describe(
          "where a step's iteration starts: the last step's velocity and pressure, or their last trend "
          "extrapolated over the step (closer where the motion is smooth: fewer iterations, the same state to "
          "the iteration's tolerance)");
  s.number("unified.quality_threshold")
      .default_to(0.0)
      .at_least(0)
      .below(1)
      .describe(
          "run the nonlinear quality smoother when the fluid cells' minimum quality falls below this "
          "fraction of its initial value (0: never; Unicorn uses 0.75)");
  s.integer("unified.quality_steps").default_to(2).at_least(1).describe("pseudo-time steps of the nonlinear smoother");
  s.boolean("unified.solid_incompressible")
      .default_to(false)
      .describe(
          "incompressible solid (the paper's leaflets): the solid cells share the pressure and div u = 0, "
          "their stress the incompressible neo-Hookean of solid.mu minus p I (the law's volumetric part and "
          "lambda or nu dropped); false: the law's own stress, compressible, the pressure the fluid's");
  s.number("unified.solid_volume_penalty")
      .default_to(0.0)
      .at_least(0)
      .describe(
          "with solid_incompressible: the bulk modulus kappa [Pa] of a penalty kappa/2 (J-1)^2 on each solid "
          "cell, which holds the cells' volumes where the P1 constraint, shared with the fluid at the "
          "interface, does not (leaflets one or two cells thick); zero at J = 1 (0: none)");
  s.string("unified.solid_stress")
      .default_to("deformation-gradient")
      .one_of({"deformation-gradient", "rate"})
      .describe(
          "the solid stress state: F per cell and the law's stress at F, or the paper's rate form (7) with "
          "the stress carried per cell (needs solid_incompressible: true)");
}

void add_unified_restart_keys(Schema& s) {
  s.integer("unified.checkpoint_interval")
      .default_to(0)
      .at_least(0)
      .describe(
          "write <output>/checkpoint.h5 every this many steps (0: none; it is written besides every "
          "output.checkpoint_minutes, at the end and on SIGINT/SIGTERM)");
  s.string("unified.restart")
      .optional()
      .describe("resume from this checkpoint.h5 (relative to the working directory); the case must be the same");
  s.boolean("unified.restart_new_dt")
      .default_to(false)
      .describe(
          "let a restart go on with the case's dt when the checkpoint was written with another (a time-step "
          "study from a settled periodic state); otherwise a different dt is an error");
}

}  // namespace

void add_unified_keys(Schema& s) {
  add_unified_iteration_keys(s);
  add_unified_restart_keys(s);
}

}  // namespace fsilab
