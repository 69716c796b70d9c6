// The added-mass stress test as a real FSI case (benchmarks/cases/added-mass/pressure-wave.yaml:
// a pressure pulse into a 2D planar channel with an elastic wall as light as the fluid), run
// through the whole partitioned pipeline on the case's level-0 mesh (700 cells) for short
// windows. What the test asserts is what Causin, Gerbeau & Nobile (2005) predict and this
// solver measured:
//  * explicit coupling is unstable at the reference density ratio rho_s/rho_f = 1.2 — the
//    interface displacement grows by over an order of magnitude per step, alternating in sign,
//    until the fluid or solid solve fails and the run ends as diverged — and, on this case, at
//    ratio 100 (the wall's mass rho_s h = 100 kg/m^2 against an added mass of the order
//    rho_f L^2/(pi^2 R) = 51 kg/m^2; the extrapolating predictor makes it stricter still);
//  * it is stable at ratio 1000, where it completes with a bounded wall displacement close to
//    the converged (Aitken) solution;
//  * Aitken and IQN-ILS converge every step at ratio 1.2, to the same state.
#include "core/case_file.hpp"
#include "core/run_record.hpp"
#include "coupling/partitioned_fsi.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <utility>
#include <sstream>
#include <string>
#include <vector>

using namespace fsilab;

namespace {

struct Outcome {
  bool diverged = false;
  std::string reason;
  nlohmann::json quantities;
  std::map<std::string, std::vector<double>> history;  ///< a value per completed step

  const std::vector<double>& column(const std::string& name) const { return history.at(name); }
  std::size_t steps() const { return history.at("step").size(); }
};

Outcome run(const std::string& tag, const std::string& strategy, const std::string& rho_s, const std::string& end) {
  const std::string dir = std::string(FSILAB_TEST_OUTPUT_DIR) + "/" + tag;
  const CaseFile c = load_case(std::string(FSILAB_SOURCE_DIR) + "/benchmarks/cases/added-mass/pressure-wave.yaml",
                               {{"strategy", strategy, "test"},
                                {"solid.rho", rho_s, "test"},
                                {"time.end", end, "test"},
                                {"output.directory", dir, "test"}});
  Outcome r;
  {
    RunRecord record(MPI_COMM_WORLD, dir);
    try {
      coupling::run_fsi(c, record);
      r.quantities = record.summary(RunStatus::completed, "")["quantities"];
      record.finish(RunStatus::completed);
    } catch (const Diverged& e) {
      r.diverged = true;
      r.reason = e.what();
      record.finish(RunStatus::diverged, e.what());
    }
  }
  r.history = read_history(dir + "/history.csv");
  std::printf("  %s: %s after %zu steps%s%s\n", tag.c_str(), r.diverged ? "diverged" : "completed", r.steps(),
              r.diverged ? ": " : "", r.reason.substr(0, 160).c_str());
  return r;
}

void print_growth(const Outcome& r) {
  std::string line;
  for (double u : r.column("u_interface_max")) line += " " + std::to_string(u);
  std::printf("    largest interface displacement per step [m]:%s\n", line.c_str());
}

}  // namespace

TEST(CouplingPressureWave, ExplicitCouplingDivergesAtDensityRatio1p2And100) {
  for (const char* rho_s : {"1200", "1e5"}) {
    const Outcome r = run(std::string("explicit-") + rho_s, "explicit", rho_s, "2e-3");
    print_growth(r);
    EXPECT_TRUE(r.diverged) << "rho_s " << rho_s;
    // Measured: the run stops in step 3 at ratio 1.2 (u_interface_max 6.2e-6 -> 1.3e-4 m), in
    // step 10 at ratio 100 (x1.1 to x5.5 per step, 4.4e-7 -> 7.6e-4 m).
    EXPECT_LE(r.steps(), 12u) << rho_s;
    ASSERT_GE(r.steps(), 2u) << rho_s;
    const auto u = r.column("u_interface_max");
    EXPECT_GT(u.back() / u.front(), 10.0) << rho_s;
    // The displacement at A alternates in sign from step to step: the added-mass instability.
    const auto a = r.column("uy_A");
    EXPECT_LT(a[a.size() - 1] * a[a.size() - 2], 0.0) << rho_s;
  }
}

TEST(CouplingPressureWave, ExplicitCouplingIsStableAtDensityRatio1000) {
  const Outcome loose = run("explicit-1e6", "explicit", "1e6", "5e-3");
  const Outcome strong = run("aitken-1e6", "aitken", "1e6", "5e-3");
  ASSERT_FALSE(loose.diverged) << loose.reason;
  ASSERT_FALSE(strong.diverged) << strong.reason;
  ASSERT_EQ(loose.steps(), 50u);
  const auto u = loose.column("u_interface_max");
  const auto v = strong.column("u_interface_max");
  double largest = 0.0;
  for (double x : u) largest = std::max(largest, x);
  std::printf("    explicit: largest interface displacement %.4e m (Aitken %.4e m at the end)\n", largest, v.back());
  EXPECT_LT(largest, 1e-4);  // 2 % of the half-height: bounded, no growth
  // Explicit coupling is a first-order splitting: close to the converged solution, not equal.
  EXPECT_NEAR(u.back(), v.back(), 0.01 * v.back());  // measured 0.04 %
}

TEST(CouplingPressureWave, AitkenAndIqnIlsConvergeAtDensityRatio1p2) {
  const Outcome a = run("aitken-1200", "aitken", "1200", "1e-3");
  const Outcome b = run("iqn-ils-1200", "iqn-ils", "1200", "1e-3");
  ASSERT_FALSE(a.diverged) << a.reason;
  ASSERT_FALSE(b.diverged) << b.reason;
  for (const Outcome* r : {&a, &b}) {
    const double mean = r->quantities["coupling_iterations"]["mean"];
    const long max = r->quantities["coupling_iterations"]["max"];
    std::printf("    coupling iterations: mean %.2f, max %ld\n", mean, max);
    EXPECT_EQ(r->steps(), 10u);
    EXPECT_GE(mean, 3.0);  // a strongly coupled case: never one pass
    EXPECT_LT(max, 100);   // each step converged below the cap
  }
  // The same fixed point, to the coupling tolerance (1e-6 relative to the whole interface
  // displacement, whose largest entry is 270 times the displacement at A, near the inlet).
  for (const auto& [name, tolerance] : {std::pair<const char*, double>{"u_interface_max", 1e-5}, {"uy_A", 1e-3}}) {
    const double ua = a.quantities[name]["value"], ub = b.quantities[name]["value"];
    std::printf("    %s: aitken %.9e, iqn-ils %.9e\n", name, ua, ub);
    EXPECT_NEAR(ua, ub, tolerance * std::abs(ua)) << name;
  }
}
