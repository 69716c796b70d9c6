// Restart of the unified continuum solver (DESIGN §7: "restart is broken in almost every
// peer"): Turek–Hron FSI1 on the level-0 mesh during the inflow ramp, where every step
// changes the state. N steps in one run must equal N/2 steps, a checkpoint, and N/2 more
// steps resumed from it — to round-off on the same rank count, and to solver tolerance when
// the second half runs on another rank count (2 ranks written, 1 rank resumed). With the
// rate form (7) the carried solid stress is part of the state: its resumed run must also
// match, drift from mu (B - I) included.
#include "core/case_file.hpp"
#include "core/run_record.hpp"
#include "unified/run_unified.hpp"
#include "support/fsi1_coarse.hpp"
#include "support/json_file.hpp"
#include "support/world.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

using namespace fsilab;
using test::world_rank;

namespace {

const char* names[] = {"ux_A", "uy_A", "drag", "lift"};

const std::vector<Override> rate_form = {{"unified.solid_incompressible", "true", "test"},
                                         {"unified.solid_stress", "rate", "test"}};

std::vector<double> run(const std::string& tag, const std::string& end, MPI_Comm comm, const std::string& restart = "",
                        const std::vector<Override>& extra = {}) {
  const std::string dir = std::string(FSILAB_TEST_OUTPUT_DIR) + "/" + tag;
  std::vector<Override> overrides = test::fsi1_coarse_march();
  overrides.insert(overrides.end(), {{"strategy", "unified", "test"},
                                     {"time.dt", "0.25", "test"},
                                     {"time.end", end, "test"},
                                     {"output.fields", "false", "test"},
                                     {"output.directory", dir, "test"}});
  if (!restart.empty()) overrides.push_back({"unified.restart", restart, "test"});
  overrides.insert(overrides.end(), extra.begin(), extra.end());
  const CaseFile c = load_case(std::string(FSILAB_SOURCE_DIR) + "/benchmarks/cases/turek-hron/fsi1.yaml", overrides);
  RunRecord record(comm, dir);
  unified::run_unified(c, record);
  const nlohmann::json s = record.summary(RunStatus::completed, "");
  record.finish(RunStatus::completed);
  std::vector<double> values;
  for (const char* name : names) values.push_back(s["quantities"][name]["value"]);
  values.push_back(s["quantities"]["nonlinear_iterations"]["total"]);
  if (s["quantities"].contains("rate_stress_drift")) values.push_back(s["quantities"]["rate_stress_drift"]["value"]);
  return values;
}

}  // namespace

TEST(UnifiedRestart, HalfRunCheckpointAndResumeEqualsTheWholeRun) {
  int size = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  const std::string np = "np" + std::to_string(size);
  const auto whole = run(np + "-whole", "2", MPI_COMM_WORLD);
  run(np + "-first-half", "1", MPI_COMM_WORLD);
  const std::string checkpoint = std::string(FSILAB_TEST_OUTPUT_DIR) + "/" + np + "-first-half/checkpoint.h5";
  const auto resumed = run(np + "-resumed", "2", MPI_COMM_WORLD, checkpoint);
  {
    // The resumed run's summary speaks for the whole run (steps, iterations, cost so far).
    MPI_Barrier(MPI_COMM_WORLD);  // rank 0 wrote the summaries
    auto summary = [](const std::string& tag) {
      return test::read_json(std::string(FSILAB_TEST_OUTPUT_DIR) + "/" + tag + "/summary.json");
    };
    const auto w = summary(np + "-whole"), f = summary(np + "-first-half"), r = summary(np + "-resumed");
    EXPECT_EQ(r["steps"], w["steps"]);
    EXPECT_EQ(r["iterations"]["nonlinear"], w["iterations"]["nonlinear"]);
    EXPECT_EQ(r["resumed"], (nlohmann::json{{"after_step", 4}, {"whole_run", true}}));
    EXPECT_GT(r["cost"]["cpu_seconds"].get<double>(), f["cost"]["cpu_seconds"].get<double>());
  }
  for (std::size_t i = 0; i < whole.size(); ++i) {
    const char* name = i < 4 ? names[i] : "nonlinear iterations";
    if (world_rank() == 0) std::printf("  %s: whole %.15e, resumed %.15e\n", name, whole[i], resumed[i]);
    EXPECT_NEAR(whole[i], resumed[i], 1e-12 * std::abs(whole[i])) << name;
  }
  if (size > 1 && world_rank() == 0) {
    // The 2-rank checkpoint resumed on one rank: the same state up to the solver's round-off.
    const auto serial = run("np1-resumed-from-np2", "2", MPI_COMM_SELF, checkpoint);
    for (std::size_t i = 0; i < 4; ++i) {
      std::printf("  %s: 2 ranks throughout %.15e, resumed on 1 rank %.15e\n", names[i], whole[i], serial[i]);
      EXPECT_NEAR(whole[i], serial[i], 1e-9 * std::abs(whole[i])) << names[i];
    }
  }
  MPI_Barrier(MPI_COMM_WORLD);
}

TEST(UnifiedRestart, TheRateFormsStressIsInTheCheckpoint) {
  int size = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  const std::string np = "np" + std::to_string(size);
  const auto whole = run(np + "-rate-whole", "2", MPI_COMM_WORLD, "", rate_form);
  run(np + "-rate-first-half", "1", MPI_COMM_WORLD, "", rate_form);
  const std::string checkpoint = std::string(FSILAB_TEST_OUTPUT_DIR) + "/" + np + "-rate-first-half/checkpoint.h5";
  const auto resumed = run(np + "-rate-resumed", "2", MPI_COMM_WORLD, checkpoint, rate_form);
  ASSERT_EQ(whole.size(), 6u);  // the four quantities, the iterations and the rate form's drift
  for (std::size_t i = 0; i < whole.size(); ++i) {
    if (world_rank() == 0) std::printf("  rate form, value %zu: whole %.15e, resumed %.15e\n", i, whole[i], resumed[i]);
    EXPECT_NEAR(whole[i], resumed[i], 1e-12 * std::abs(whole[i])) << i;
  }
  EXPECT_GT(whole[5], 0.0);  // the drift is there to be carried
  MPI_Barrier(MPI_COMM_WORLD);
}

TEST(UnifiedRestart, ANewTimeStepIsRefusedUnlessAskedForAndThenKeepsTheClock) {
  // A time-step study may go on from a settled state with a smaller step; by accident it is
  // an error, since the resumed run would silently be another discretization.
  int size = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  const std::string np = "np" + std::to_string(size);
  run(np + "-dt-first-half", "1", MPI_COMM_WORLD);
  const std::string checkpoint = std::string(FSILAB_TEST_OUTPUT_DIR) + "/" + np + "-dt-first-half/checkpoint.h5";
  const std::vector<Override> half_step = {{"time.dt", "0.125", "test"}};
  try {
    run(np + "-dt-refused", "2", MPI_COMM_WORLD, checkpoint, half_step);
    ADD_FAILURE() << "a restart with another dt was accepted without unified.restart_new_dt";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("unified.restart_new_dt"), std::string::npos) << e.what();
  }
  std::vector<Override> asked = half_step;
  asked.push_back({"unified.restart_new_dt", "true", "test"});
  run(np + "-dt-halved", "2", MPI_COMM_WORLD, checkpoint, asked);
  MPI_Barrier(MPI_COMM_WORLD);
  const auto s = test::read_json(std::string(FSILAB_TEST_OUTPUT_DIR) + "/" + np + "-dt-halved/summary.json");
  EXPECT_EQ(s["steps"], 4 + 8);  // four steps of 0.25 to t = 1, eight of 0.125 to t = 2
  EXPECT_EQ(s["resumed"]["after_step"], 4);
  MPI_Barrier(MPI_COMM_WORLD);
}
