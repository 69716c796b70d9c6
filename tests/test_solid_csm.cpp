// Turek–Hron CSM1 through the whole path a user takes (case file, schema, reference file,
// run, summary quantities) on the case's own coarse P2 mesh (level 0: 544 cells, 2474 dofs).
// Tolerance: the benchmark target, 0.5 % on ux_A and uy_A; level 0 measures
// -0.20 % and -0.12 % (benchmarks/RESULTS.md has the mesh study that converges to the
// reference).
#include "core/case_file.hpp"
#include "core/run_record.hpp"
#include "solid/run_solid.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

using namespace fsilab;

namespace {

nlohmann::json run_case(const std::string& name, const std::vector<Override>& extra = {}) {
  const std::string out = std::string(FSILAB_TEST_OUTPUT_DIR) + "/" + name;
  std::vector<Override> overrides = {{"output.fields", "false", "test"}, {"output.directory", out, "test"}};
  overrides.insert(overrides.end(), extra.begin(), extra.end());
  const CaseFile c =
      load_case(std::string(FSILAB_SOURCE_DIR) + "/benchmarks/cases/turek-hron/" + name + ".yaml", overrides);
  RunRecord record(MPI_COMM_WORLD, out);
  record.set_case(name, "solid", c.settings);
  solid::run_solid(c, record);
  const auto summary = record.summary(RunStatus::completed, "");
  record.finish(RunStatus::completed);
  return summary.at("quantities");
}

}  // namespace

TEST(SolidCsm, Csm1CoarseP2WithinHalfAPercent) {
  const auto q = run_case("csm1");
  for (const char* name : {"ux_A", "uy_A"}) {
    const double value = q.at(name).at("value"), reference = q.at(name).at("reference").at("value");
    const double relative = q.at(name).at("error").at("relative");
    std::printf("  %s = %.5e (reference %.5e, error %+.3f %%)\n", name, value, reference, 100 * relative);
    EXPECT_NEAR(relative, (value - reference) / std::abs(reference), 1e-14);
    EXPECT_LT(std::abs(relative), 0.005);
  }
}
