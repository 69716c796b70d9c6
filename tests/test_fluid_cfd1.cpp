// Turek–Hron CFD1 (steady, Re = 20) through the whole case pipeline (case file, mesh from the
// .geo, Newton, residual-form forces): drag and lift on level 2 of the case's mesh (about 59k
// dofs) within a stated distance of the featflow reference 14.29 / 1.119 N/m.
// Measured on levels 0, 1, 2: drag 14.841, 14.387, 14.314; lift 0.779, 1.071, 1.111 (errors
// 3.9/0.68/0.17 % and 30/4.3/0.68 %). The bounds are the targets for drag (0.5 %) and
// 1 % for lift on this level (the 2 % target is met).
#include "core/case_file.hpp"
#include "core/run_record.hpp"
#include "fluid/run_fluid.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace fsilab;

TEST(FluidCfd1, DragAndLiftOnLevel2) {
  const std::string dir = std::string(FSILAB_TEST_OUTPUT_DIR) + "/cfd1";
  const CaseFile c = load_case(
      std::string(FSILAB_SOURCE_DIR) + "/benchmarks/cases/turek-hron/cfd1.yaml",
      {{"geometry.level", "2", "test"}, {"output.fields", "false", "test"}, {"output.directory", dir, "test"}});
  RunRecord record(MPI_COMM_WORLD, dir);
  fluid::run_fluid(c, record);
  const auto q = record.summary(RunStatus::completed, "")["quantities"];
  const double drag = q["drag"]["value"], lift = q["lift"]["value"];
  std::printf("  drag %.4f (error %.3f %%), lift %.4f (error %.3f %%)\n", drag, 100 * (drag / 14.29 - 1), lift,
              100 * (lift / 1.119 - 1));
  EXPECT_NEAR(drag, 14.29, 0.005 * 14.29);
  EXPECT_NEAR(lift, 1.119, 0.01 * 1.119);
  EXPECT_DOUBLE_EQ(q["drag"]["reference"]["value"].get<double>(), 14.29);
  record.finish(RunStatus::completed);
}
