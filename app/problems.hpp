#pragma once
/// The problems `fsilab run` can solve, chosen by the case's `problem` key.
///
/// A problem function gets the resolved case and the run record. It records what it did
/// (record.set_mesh, record.phase(...), record.end_step, record.set_quantity) and returns
/// when the run has completed; it throws fsilab::Diverged (on every rank) when its iteration
/// diverges, and any other exception when it fails. The command finishes the record.

#include "core/case_file.hpp"
#include "core/run_record.hpp"

#include <functional>
#include <map>
#include <string>

namespace fsilab::app {

using ProblemFunction = std::function<void(const CaseFile&, RunRecord&)>;

/// Every registered problem, by name.
const std::map<std::string, ProblemFunction>& problems();

}  // namespace fsilab::app
