#pragma once
/// The unified-continuum FSI run: problem `fsi` with `strategy: unified` (app/problems.cpp),
/// on the same case files as the partitioned coupling — the whole conforming mesh, the phase
/// from `coupling.solid_regions`, the fluid and solid sections as the partitioned solver reads
/// them, and the unified solver's own settings in `unified:` (core/case_schema_unified.cpp).
/// Records per step: nonlinear and linear iterations, cut-backs, the quantities ux_A, uy_A,
/// drag and lift, the minimum mesh quality; at the end the quantities against the reference.

#include "core/case_file.hpp"
#include "core/run_record.hpp"

namespace fsilab::unified {

void run_unified(const CaseFile& case_file, RunRecord& record);

}  // namespace fsilab::unified
