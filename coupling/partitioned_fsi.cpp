#include "coupling/partitioned_fsi.hpp"

#include "core/time_loop.hpp"
#include "coupling/partitioned_problem.hpp"
#include "coupling/partitioned_stepper.hpp"

namespace fsilab::coupling {

void run_fsi(const CaseFile& case_file, RunRecord& record) {
  PartitionedProblem problem(case_file.settings, record);
  PartitionedStepper stepper(problem, record);
  run_time_loop(stepper, time_loop_settings(case_file.settings, "coupling"), record);
}

}  // namespace fsilab::coupling
