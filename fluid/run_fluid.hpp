#pragma once
/// `fsilab run` entry point of problem "fluid": the flow around a body in a channel (the
/// Turek–Hron CFD cases, the Schäfer–Turek cylinder), steady or marched in time, reported as
/// drag and lift (and c_D, c_L, dp where asked) against the case's reference values.

#include "core/case_file.hpp"
#include "core/run_record.hpp"

#include <nlohmann/json.hpp>

namespace fsilab::fluid {

void run_fluid(const CaseFile& case_file, RunRecord& record);

}  // namespace fsilab::fluid
