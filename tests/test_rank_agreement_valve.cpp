// The 2D native valve (benchmarks/cases/valves/native-2d.yaml) on a coarse mesh, a window of
// 6 steps of 2 ms through contact: a contact threshold larger than the open valve's gap closes
// it after the first step (the closing cells switch phase, the tips are held), and a cycle
// shortened to 10 ms releases it at the fifth. Under the unified solver and IQN-ILS (a P1
// solid, as valves_native_partitioned), 1, 2 and 3 ranks give the same history to the solver
// tolerance (support/rank_agreement.hpp), the contact in the same steps.
// Runs the fsilab binary (FSILAB_BINARY), so CMake builds it first.
#include "support/native2d_window.hpp"
#include "support/rank_agreement.hpp"

using fsilab::test::expect_ranks_agree;

namespace {

std::string window(const std::string& strategy) {
  return fmt::format(
      "{}/benchmarks/cases/valves/native-2d.yaml --strategy {} --dt 0.002 --end 0.012 {} "
      "--set fem.degree=1 --set output.fields=false",
      FSILAB_SOURCE_DIR, strategy, fsilab::test::native2d_window_sets());
}

const std::vector<std::string> valve_quantities = {
    "contact", "d_min", "opening_area", "flow_rate", "pressure_drop", "von_mises_1", "von_mises_2", "drag", "lift"};

}  // namespace

TEST(RankAgreement, NativeValveThroughContactUnified) {
  expect_ranks_agree({"valve-unified", window("unified"), valve_quantities});
}

TEST(RankAgreement, NativeValveThroughContactIqnIls) {
  expect_ranks_agree({"valve-iqn-ils", window("iqn-ils"), valve_quantities});
}
