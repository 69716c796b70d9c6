#pragma once
/// The partitioned Dirichlet–Neumann FSI problem ("fsi" in app/problems.cpp; DESIGN §2, §3.3).
///
/// run_fsi is the setup (partitioned_problem.hpp: the regions of the one conforming mesh, the
/// fluid and the elastic solid on them, the interface map, the two participants, the scheme)
/// and the time loop over a PartitionedStepper (partitioned_stepper.hpp). One step t^{n-1} ->
/// t^n: the predictor gives x^0, the interface displacement; the scheme (fixed_point/factory.hpp,
/// the case's `strategy`) iterates x = H(x) by solve_step, with H the Dirichlet–Neumann map
/// (dirichlet_neumann.hpp) over
///   the flow (fluid_participant.hpp): mesh motion (LinearSmoother) with the interface at x,
///         mesh velocity M, fluid step with u = M on the interface, and as its load the fluid's
///         residual-form nodal forces on the interface rows (consistent with its drag/lift);
///   the structure (solid_participant.hpp): the lumped traction of that load (interface_map.hpp),
///         a solid step with it, and x̃ = its interface displacement.
/// Recorded per step: coupling iterations (history.csv "coupling"), fluid Newton and solid
/// Newton iterations (summed into "nonlinear", and separately as columns), the final coupling
/// residual, Aitken's last ω, and wall time per sub-solver (phases fluid, mesh_motion, solid,
/// acceleration). A step whose coupling does not converge ends the run as diverged.
/// The quantities and their summary entries: partitioned_stepper.hpp.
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
