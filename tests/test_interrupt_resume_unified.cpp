// SIGINT and SIGTERM to a running unified solver, on 1 and 2 ranks, and SIGUSR1 to mpirun
// (support/interrupted_run.hpp).
// Runs the fsilab binary (FSILAB_BINARY), so CMake builds it first.
#include "support/interrupted_run.hpp"

#include <csignal>

using fsilab::test::expect_resume_equals_whole_run;

TEST(InterruptResume, UnifiedSigintOneRank) {
  expect_resume_equals_whole_run({"unified", "0.1", "2.5", 1, SIGINT}, "unified-np1");
}

TEST(InterruptResume, UnifiedSigtermTwoRanks) {
  expect_resume_equals_whole_run({"unified", "0.1", "2.5", 2, SIGTERM}, "unified-np2");
}

// mpirun forwards SIGUSR1 to its ranks and waits for them (core/interrupt.hpp).
TEST(InterruptResume, UnifiedSigusr1ToMpirunTwoRanks) {
  expect_resume_equals_whole_run({"unified", "0.1", "2.5", 2, SIGUSR1, true}, "unified-np2-usr1");
}
