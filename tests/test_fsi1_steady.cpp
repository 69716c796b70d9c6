// The steady FSI solve (time.steady) on Turek–Hron FSI1, on the coarse mesh the marching tests
// use (h 0.04, h_body 0.008, level 0) with a P1 solid in every strategy:
// * the unified continuum's steady Newton solve is the state its time march settles to: the
//   march with dt = 0.25 s to t = 12 s (48 steps; the ramp ends at 2 s) against the steady
//   solve whose delta1 takes the same step (fluid.steady_k = 0.25). What is left between them
//   is the march's own distance from its limit at t = 12, hence the tolerances below
//   (measured: drag 2e-6, lift 5e-5, ux_A 4e-4, uy_A 1.5e-4);
// * the steady solve takes a handful of Newton iterations, not 48 steps of them;
// * the partitioned steady coupling — the steady fluid and the static solid under IQN-ILS and
//   under Aitken, one "step" — reaches the unified steady state, as the marching strategies
//   reach each other's (test_unified_fsi1_mpi.cpp): to the coupling tolerance and the
//   partitioned solver's lumped interface traction (measured: drag 6e-9, lift 2.5e-4, ux_A 7e-6,
//   uy_A 1.6e-3, as far apart as the two marches are);
// * the explicit scheme, which makes one pass, is refused for a steady coupling.
#include "core/case_file.hpp"
#include "support/strategy_run.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

using namespace fsilab;

namespace {

nlohmann::json run(const std::string& strategy, const std::string& tag, const std::vector<Override>& extra) {
  const std::string dir = std::string(FSILAB_TEST_OUTPUT_DIR) + "/fsi1-" + strategy + "-" + tag;
  std::vector<Override> overrides = {{"strategy", strategy, "test"},
                                     {"geometry.level", "0", "test"},
                                     {"geometry.parameters.h", "0.04", "test"},
                                     {"geometry.parameters.h_body", "0.008", "test"},
                                     {"geometry.parameters.h_wake", "0.04", "test"},
                                     {"fem.degree", "1", "test"},
                                     {"fluid.steady_k", "0.25", "test"},
                                     {"coupling.convergence.relative_tolerance", "1e-7", "test"},
                                     {"output.fields", "false", "test"},
                                     {"output.directory", dir, "test"}};
  overrides.insert(overrides.end(), extra.begin(), extra.end());
  const CaseFile c = load_case(std::string(FSILAB_SOURCE_DIR) + "/benchmarks/cases/turek-hron/fsi1.yaml", overrides);
  return test::run_strategy(c, strategy, MPI_COMM_WORLD, dir);
}

const std::vector<Override> steady = {{"time.steady", "true", "test"}, {"time.end", "6", "test"}};

void expect_close(const nlohmann::json& a, const char* a_name, const nlohmann::json& b, const char* b_name,
                  const std::vector<std::pair<const char*, double>>& tolerance) {
  for (const auto& [name, tol] : tolerance) {
    const double va = a[name]["value"], vb = b[name]["value"];
    std::printf("  %s: %s %.8e, %s %.8e (relative difference %.1e)\n", name, a_name, va, b_name, vb,
                std::abs(va - vb) / std::abs(vb));
    EXPECT_NEAR(va, vb, tol * std::abs(vb)) << name << ": " << a_name << " against " << b_name;
  }
}

}  // namespace

TEST(Fsi1Steady, UnifiedSteadySolveIsTheLimitOfItsMarch) {
  const auto solved = run("unified", "steady", steady);
  const auto marched = run("unified", "march",
                           {{"time.steady", "false", "test"}, {"time.dt", "0.25", "test"}, {"time.end", "12", "test"}});
  expect_close(solved, "steady", marched, "march", {{"drag", 1e-5}, {"lift", 1e-4}, {"ux_A", 1e-3}, {"uy_A", 1e-3}});
  const int newton = solved["nonlinear_iterations"]["total"];
  std::printf("  Newton iterations: steady %d, march %d\n", newton,
              marched["nonlinear_iterations"]["total"].get<int>());
  EXPECT_GE(newton, 3);
  EXPECT_LE(newton, 12);
}

TEST(Fsi1Steady, PartitionedSteadyCouplingReachesTheUnifiedState) {
  const auto unified = run("unified", "steady", steady);
  for (const char* scheme : {"iqn-ils", "aitken"}) {
    const auto coupled = run(scheme, "steady", steady);
    expect_close(coupled, scheme, unified, "unified", {{"drag", 1e-4}, {"lift", 2e-3}, {"ux_A", 1e-2}, {"uy_A", 1e-2}});
    const int iterations = coupled["coupling_iterations"]["total"];
    std::printf("  %s: %d coupling iterations\n", scheme, iterations);
    EXPECT_LE(iterations, 30) << scheme;
  }
}

TEST(Fsi1Steady, ExplicitCouplingIsRefused) {
  try {
    run("explicit", "steady", steady);
    FAIL() << "a steady explicit coupling ran";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("time.steady"), std::string::npos) << e.what();
  }
}
