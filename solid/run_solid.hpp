#pragma once
/// `problem: solid`: the hyperelastic solid alone (Turek–Hron CSM1-3), static or dynamic.

#include "core/case_file.hpp"
#include "core/run_record.hpp"

namespace fsilab::solid {

void run_solid(const CaseFile& case_file, RunRecord& record);

}  // namespace fsilab::solid
