// Turek–Hron FSI1 through the whole partitioned pipeline (case file, one conforming mesh split
// into fluid and solid, Dirichlet–Neumann step, coupling/partitioned_fsi.hpp) on the case's
// level-0 mesh for a short window of the inflow ramp: Aitken and IQN-ILS, each converged to a
// tight relative tolerance, must reach the same state (point A's displacement, drag, lift), and
// the coupling iterations per step must lie in a stated window.
#include "core/case_file.hpp"
#include "core/run_record.hpp"
#include "coupling/partitioned_fsi.hpp"

#include "support/fsi1_coarse.hpp"
#include <gtest/gtest.h>

#include <cmath>

using namespace fsilab;

namespace {

nlohmann::json run(const std::string& strategy) {
  const std::string dir = std::string(FSILAB_TEST_OUTPUT_DIR) + "/fsi1-" + strategy;
  std::vector<Override> overrides = test::fsi1_coarse_march();
  overrides.insert(overrides.end(), {{"strategy", strategy, "test"},
                                     {"time.end", "0.5", "test"},
                                     {"coupling.convergence.relative_tolerance", "1e-9", "test"},
                                     {"output.fields", "false", "test"},
                                     {"output.directory", dir, "test"}});
  const CaseFile c = load_case(std::string(FSILAB_SOURCE_DIR) + "/benchmarks/cases/turek-hron/fsi1.yaml", overrides);
  RunRecord record(MPI_COMM_WORLD, dir);
  coupling::run_fsi(c, record);
  nlohmann::json q = record.summary(RunStatus::completed, "")["quantities"];
  record.finish(RunStatus::completed);
  return q;
}

}  // namespace

TEST(CouplingFsi1, AitkenAndIqnIlsReachTheSameState) {
  const auto a = run("aitken"), b = run("iqn-ils");
  for (const char* name : {"ux_A", "uy_A", "drag", "lift"}) {
    const double va = a[name]["value"], vb = b[name]["value"];
    std::printf("  %s: aitken %.9e, iqn-ils %.9e\n", name, va, vb);
    EXPECT_NEAR(va, vb, 1e-5 * std::abs(va) + 1e-12) << name;
  }
  for (const auto* q : {&a, &b}) {
    const double mean = (*q)["coupling_iterations"]["mean"];
    const long max = (*q)["coupling_iterations"]["max"];
    std::printf("  coupling iterations: mean %.2f, max %ld\n", mean, max);
    EXPECT_GE(mean, 2.0);
    EXPECT_LE(max, 30);
  }
}
