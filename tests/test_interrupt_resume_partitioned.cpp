// SIGINT and SIGTERM to a running partitioned coupling (IQN-ILS), on 1 and 2 ranks
// Runs the fsilab binary (FSILAB_BINARY), so CMake builds it first.
// (support/interrupted_run.hpp).
#include "support/interrupted_run.hpp"

#include <csignal>

using fsilab::test::expect_resume_equals_whole_run;

TEST(InterruptResume, PartitionedSigtermOneRank) {
  expect_resume_equals_whole_run({"iqn-ils", "0.25", "3", 1, SIGTERM}, "iqn-ils-np1");
}

TEST(InterruptResume, PartitionedSigintTwoRanks) {
  expect_resume_equals_whole_run({"iqn-ils", "0.25", "3", 2, SIGINT}, "iqn-ils-np2");
}
