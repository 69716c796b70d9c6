#pragma once
/// `fsilab run` entry points of the verification problems (problem: poisson,
/// linear-elasticity): one steady solve on the case's mesh, reported as quantities
/// (errors against the manufactured solution, a probe at the domain's centre, a boundary
/// integral) with the cost of every phase.

#include "core/case_file.hpp"
#include "core/run_record.hpp"

namespace fsilab::verification {

void run_poisson(const CaseFile& case_file, RunRecord& record);
void run_linear_elasticity(const CaseFile& case_file, RunRecord& record);

}  // namespace fsilab::verification
