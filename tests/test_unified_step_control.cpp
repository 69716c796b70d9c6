// A step of the unified solver that does not converge is never accepted (DESIGN §7, where
// Unicorn's step-halving branch could never run): it is redone as two half steps, and when
// the halvings allowed by the case are spent the run stops with Diverged naming the step, the
// cause and the cut-backs, after writing the last accepted fields.
#include "core/case_file.hpp"
#include "core/run_record.hpp"
#include "unified/run_unified.hpp"

#include "support/fsi1_coarse.hpp"
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

using namespace fsilab;

namespace {

CaseFile fsi1(const std::string& dir, std::vector<Override> more) {
  std::vector<Override> o = test::fsi1_coarse_march();
  o.insert(o.end(), {{"strategy", "unified", "test"},
                     {"time.dt", "0.5", "test"},
                     {"time.end", "3", "test"},
                     {"output.directory", dir, "test"}});
  o.insert(o.end(), more.begin(), more.end());
  return load_case(std::string(FSILAB_SOURCE_DIR) + "/benchmarks/cases/turek-hron/fsi1.yaml", o);
}

nlohmann::json quantities(const CaseFile& c, const std::string& dir) {
  RunRecord record(MPI_COMM_WORLD, dir);
  unified::run_unified(c, record);
  nlohmann::json q = record.summary(RunStatus::completed, "")["quantities"];
  record.finish(RunStatus::completed);
  return q;
}

}  // namespace

TEST(UnifiedStepControl, AStepThatNeedsMoreIterationsIsCutBackAndCompletes) {
  const std::string base = std::string(FSILAB_TEST_OUTPUT_DIR) + "/plain",
                    cut = std::string(FSILAB_TEST_OUTPUT_DIR) + "/cut";
  const auto plain = quantities(fsi1(base, {{"output.fields", "false", "test"}}), base);
  const int needed = plain["nonlinear_iterations"]["max"];
  ASSERT_GE(needed, 3) << "the test needs steps that take at least 3 iterations";
  // Allow one iteration fewer than the hardest step took: that step must be cut back.
  const auto q = quantities(
      fsi1(cut, {{"output.fields", "false", "test"}, {"unified.max_iterations", std::to_string(needed - 1), "test"}}),
      cut);
  const long cut_backs = q["cut_backs"]["total"];
  std::printf("  hardest step: %d iterations; with a cap of %d: %ld cut-back(s), uy_A %.6e vs %.6e\n", needed,
              needed - 1, cut_backs, q["uy_A"]["value"].get<double>(), plain["uy_A"]["value"].get<double>());
  EXPECT_GE(cut_backs, 1);
  // Half steps change the discrete solution a little, not its character.
  for (const char* name : {"drag", "uy_A"})
    EXPECT_NEAR(q[name]["value"].get<double>(), plain[name]["value"].get<double>(),
                0.05 * std::abs(plain[name]["value"].get<double>()))
        << name;
}

TEST(UnifiedStepControl, WhenTheCutBacksAreSpentTheRunStopsWithTheCause) {
  const std::string dir = std::string(FSILAB_TEST_OUTPUT_DIR) + "/diverged";
  std::filesystem::remove_all(dir);
  const CaseFile c = fsi1(dir, {{"output.fields", "true", "test"},
                                {"unified.max_iterations", "1", "test"},
                                {"unified.max_cut_backs", "2", "test"}});
  RunRecord record(MPI_COMM_WORLD, dir);
  std::string message;
  try {
    unified::run_unified(c, record);
  } catch (const Diverged& e) {
    message = e.what();
  }
  record.finish(RunStatus::diverged, message);
  std::printf("  %s\n", message.c_str());
  EXPECT_NE(message.find("step 1 "), std::string::npos) << message;
  EXPECT_NE(message.find("did not converge"), std::string::npos) << message;
  EXPECT_NE(message.find("after 2 cut-backs"), std::string::npos) << message;
  // The initial fields and the last accepted state are on disk for the post-mortem.
  EXPECT_TRUE(std::filesystem::exists(dir + "/fields.xdmf"));
  EXPECT_TRUE(std::filesystem::exists(dir + "/fields.h5"));
}
