// Turek–Hron FSI3 (density ratio 1, the stiff fast flag) under the unified solver for a short
// window on the level-0 mesh: the run completes, no cell inverts, the fluid cells keep their
// quality. Then the same window with the nonlinear quality smoother switched on at a
// threshold so close to 1 that the first motion crosses it: the smoother runs inside every
// nonlinear iteration from then on, the steps still converge without cut-backs, the quality is
// no worse, and the flag's state barely changes (the smoother moves fluid vertices only).
// Last, the window with the Jacobian's factorization reused while the iteration contracts
// (unified.refactor_contraction): Newton's state to the iteration's tolerance, with fewer
// factorizations than half the nonlinear iterations. And the window started from the
// extrapolated trend (unified.start): fewer iterations, the same state to the tolerance.
#include "core/case_file.hpp"
#include "core/run_record.hpp"
#include "unified/run_unified.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

using namespace fsilab;

namespace {

struct Window {
  nlohmann::json quantities;
  double min_quality = 1.0, first_quality = 0.0;
};

Window run(const std::string& tag, const std::string& threshold, const std::string& refactor_contraction = "0",
           const std::string& start = "constant") {
  const std::string dir = std::string(FSILAB_TEST_OUTPUT_DIR) + "/" + tag;
  const CaseFile c = load_case(std::string(FSILAB_SOURCE_DIR) + "/benchmarks/cases/turek-hron/fsi3.yaml",
                               {{"strategy", "unified", "test"},
                                {"time.dt", "0.01", "test"},
                                {"time.end", "0.4", "test"},
                                {"unified.quality_threshold", threshold, "test"},
                                {"unified.refactor_contraction", refactor_contraction, "test"},
                                {"unified.start", start, "test"},
                                {"output.fields", "false", "test"},
                                {"output.directory", dir, "test"}});
  RunRecord record(MPI_COMM_WORLD, dir);
  unified::run_unified(c, record);
  Window w;
  w.quantities = record.summary(RunStatus::completed, "")["quantities"];
  record.finish(RunStatus::completed);
  // The per-step minimum quality from history.csv.
  std::ifstream in(dir + "/history.csv");
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  for (std::stringstream ss(line); std::getline(ss, line, ',');) header.push_back(line);
  const auto column = std::find(header.begin(), header.end(), "min_quality") - header.begin();
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    std::string cell;
    for (long i = 0; std::getline(ss, cell, ','); ++i)
      if (i == column) {
        const double q = std::stod(cell);
        if (w.first_quality == 0.0) w.first_quality = q;
        w.min_quality = std::min(w.min_quality, q);
      }
  }
  return w;
}

}  // namespace

TEST(UnifiedFsi3Window, MeshStaysValidAndTheQualitySmootherRuns) {
  const Window plain = run("plain", "0"), smoothed = run("smoothed", "0.9999999");
  std::printf("  min fluid quality: first step %.6f, window %.6f; with the smoother %.6f (%ld smoothings)\n",
              plain.first_quality, plain.min_quality, smoothed.min_quality,
              smoothed.quantities["quality_smoothings"]["total"].get<long>());
  EXPECT_GT(plain.min_quality, 0.9 * plain.first_quality);
  EXPECT_EQ(plain.quantities["quality_smoothings"]["total"].get<long>(), 0);
  EXPECT_GT(smoothed.quantities["quality_smoothings"]["total"].get<long>(), 0);
  EXPECT_GE(smoothed.min_quality, plain.min_quality - 1e-12);
  EXPECT_EQ(plain.quantities["cut_backs"]["total"].get<long>(), 0);
  EXPECT_EQ(smoothed.quantities["cut_backs"]["total"].get<long>(), 0);
  // Forces on the scale of the drag: the smoothed mesh is another (better shaped) mesh, so
  // the small lift of the ramp changes by a discretization difference, not more.
  const double drag = plain.quantities["drag"]["value"];
  for (const char* name : {"drag", "lift"}) {
    const double a = plain.quantities[name]["value"], b = smoothed.quantities[name]["value"];
    std::printf("  %s: %.6e plain, %.6e smoothed\n", name, a, b);
    EXPECT_NEAR(a, b, 0.01 * std::abs(drag)) << name;
  }
}

TEST(UnifiedFsi3Window, ReusedFactorizationReachesNewtonsState) {
  const Window newton = run("newton", "0"), chord = run("chord", "0", "0.25");
  const long factorizations = chord.quantities["factorizations"]["total"];
  const long iterations = chord.quantities["nonlinear_iterations"]["total"];
  std::printf("  Newton %ld iterations; reuse %ld iterations, %ld factorizations\n",
              newton.quantities["nonlinear_iterations"]["total"].get<long>(), iterations, factorizations);
  EXPECT_LT(2 * factorizations, iterations);
  EXPECT_EQ(chord.quantities["cut_backs"]["total"].get<long>(), 0);
  EXPECT_FALSE(newton.quantities.contains("factorizations"));  // Newton's summary stays as it was
  for (const char* name : {"ux_A", "uy_A", "drag", "lift"}) {
    const double a = chord.quantities[name]["value"], b = newton.quantities[name]["value"];
    std::printf("  %s: %.10e reuse, %.10e Newton\n", name, a, b);
    EXPECT_NEAR(a, b, 1e-5 * std::abs(b)) << name;
  }
}

TEST(UnifiedFsi3Window, ExtrapolatedStartSavesIterationsAndReachesTheSameState) {
  const Window constant = run("constant", "0"), extrapolated = run("extrapolated", "0", "0", "extrapolated");
  const long a = constant.quantities["nonlinear_iterations"]["total"];
  const long b = extrapolated.quantities["nonlinear_iterations"]["total"];
  std::printf("  nonlinear iterations: constant start %ld, extrapolated %ld\n", a, b);
  EXPECT_LT(b, a);
  EXPECT_EQ(extrapolated.quantities["cut_backs"]["total"].get<long>(), 0);
  for (const char* name : {"ux_A", "uy_A", "drag", "lift"}) {
    const double x = extrapolated.quantities[name]["value"], y = constant.quantities[name]["value"];
    std::printf("  %s: %.10e extrapolated, %.10e constant\n", name, x, y);
    EXPECT_NEAR(x, y, 1e-5 * std::abs(y)) << name;
  }
}
