#pragma once
/// What makes a checkpoint this case's: the case's keys less those a run may change when it
/// resumes. A checkpoint carries its case's identity, and a restart compares it with the
/// case's before touching any state, so that a checkpoint of another case, mesh or material
/// is refused with the keys that differ instead of being resumed silently (issue 22).
///
/// Left out, free to differ on resume: time (the end and the step count; another dt is the
/// stepper's to allow, by restart_new_dt), output (where and how often the run writes), solver
/// (another linear solver reaches the same state to its tolerance), the description, the
/// references (they grade the statistics and move nothing), and the strategy section's
/// checkpoint_interval, restart, restart_new_dt and start (where an iteration starts changes
/// its state by no more than its tolerance).

#include <nlohmann/json.hpp>

#include <string>

namespace fsilab {

/// The identity of a validated case (its settings with the defaults filled in).
nlohmann::json case_identity(const nlohmann::json& settings);

/// "fluid.mu: checkpoint 1, this case 2; geometry.level: ..." for every key path whose value
/// differs between the two identities (or is present in one only); empty when they agree.
std::string identity_differences(const nlohmann::json& checkpoint, const nlohmann::json& now);

}  // namespace fsilab
