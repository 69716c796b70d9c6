#pragma once
/// The added-mass model problem ("added-mass-model" in app/problems.cpp) under every strategy:
/// `unified` steps fluid and wall together, a coupling scheme iterates the Dirichlet–Neumann
/// pass of coupling/added_mass_model.hpp with the same predictor, stopping rules and
/// acceleration code as the partitioned FSI solver. The monolithic solution is computed
/// beside every run, so each run's error is its distance from it.
///
/// summary.json: w_mid (the largest |w(L/2)| over the run, against the monolithic one),
/// coupling iterations, and `prediction` — what the model says before
/// anything runs (the slopes σ of H, the critical density ratio at this dt and for dt → 0,
/// the best constant ω and its rate, the explicit step's amplification). The run diverges
/// when the wall reaches the axis (|w| ≥ R) or a step's coupling fails.

#include "core/case_file.hpp"
#include "core/run_record.hpp"

namespace fsilab::coupling {

void run_added_mass_model(const CaseFile& case_file, RunRecord& record);

}  // namespace fsilab::coupling
