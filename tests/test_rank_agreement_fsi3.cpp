// Turek–Hron FSI3 on its level-0 mesh, a window of 20 steps of 10 ms from rest, under the
// unified solver and IQN-ILS: 1, 2 and 3 ranks give the same history to the solver tolerance
// (support/rank_agreement.hpp); under IQN-ILS the interface displacements, which its
// criterion bounds. Runs the fsilab binary (FSILAB_BINARY), so CMake builds it first.
#include "support/rank_agreement.hpp"

using fsilab::test::expect_ranks_agree;

namespace {

std::string window(const std::string& strategy) {
  return "turek-hron/fsi3 --level 0 --strategy " + strategy + " --dt 0.01 --end 0.2 --set output.fields=false";
}

}  // namespace

TEST(RankAgreement, Fsi3WindowUnified) {
  expect_ranks_agree({"fsi3-unified", window("unified"), {"ux_A", "uy_A", "drag", "lift"}});
}

// The coupling's criterion bounds the interface displacement; measured, the last step took a
// fourth coupling iteration on 2 ranks where 1 rank stopped after three (its residual at the
// threshold), and the lift moved by 1.1e-5 of its scale there (benchmarks/RESULTS.md).
TEST(RankAgreement, Fsi3WindowIqnIls) {
  expect_ranks_agree({"fsi3-iqn-ils", window("iqn-ils"), {"ux_A", "uy_A", "u_interface_max"}, false});
}
