#pragma once
/// The partitioned Dirichlet–Neumann FSI problem ("fsi" in app/problems.cpp; DESIGN §2, §3.3).
///
/// One step t^{n-1} -> t^n: the predictor gives x^0, the interface displacement; the scheme
/// (fixed_point/factory.hpp, the case's `strategy`) iterates x = H(x) by solve_step, with
///   H(x): fluid mesh back to x^{n-1}, fluid state back to U^{n-1}, solid back to its state at
///         t^{n-1} (after the first pass of the step) ->
///         fluid mesh motion (LinearSmoother) with the interface at x, mesh velocity M ->
///         fluid step with u = M on the interface (the discrete interface rate, which the
///         Crank–Nicolson mean of the interface data equals exactly) ->
///         interface forces: the fluid's residual-form nodal forces on the interface rows
///         (consistent with its drag/lift) -> lumped traction (interface_map.hpp) ->
///         solid step with that traction -> x̃ = its interface displacement.
/// Recorded per step: coupling iterations (history.csv "coupling"), fluid Newton and solid
/// Newton iterations (summed into "nonlinear", and separately as columns), the final coupling
/// residual, Aitken's last ω, and wall time per sub-solver (phases fluid, mesh_motion, solid,
/// acceleration). A step whose coupling does not converge ends the run as diverged.
/// The quantities are those the case defines: ux_A, uy_A where solid.probe is given, drag and
/// lift where fluid.body is, Q_<group> for each fluid.flow_rate group, and always the largest
/// interface displacement u_interface_max with the reference x of its vertex
/// (x_interface_max); each in summary.json with its value at the end of the window (against
/// coupling.reference) and its max/min over the run.
///
/// Restart (coupling/partitioned_checkpoint.hpp): <output>/checkpoint.h5 every
/// coupling.checkpoint_interval steps and at the end; coupling.restart resumes one, on any
/// number of ranks, with the totals and series of the summary, and history.csv goes on from
/// the step after the checkpoint's.
///
/// Runs on any number of ranks: the fluid and solid meshes are partitioned independently and
/// the interface transfers cross ranks (interface_map.hpp); every quantity and every decision
/// to stop (coupling divergence, an inverted fluid cell) is reached on all ranks together.

#include "core/case_file.hpp"
#include "core/run_record.hpp"

namespace fsilab::coupling {

void run_fsi(const CaseFile& case_file, RunRecord& record);

}  // namespace fsilab::coupling
