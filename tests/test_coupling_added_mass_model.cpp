// The added-mass model problem (coupling/added_mass_model.hpp): what the model predicts by
// hand — the slopes σ_i of the Dirichlet–Neumann map, the critical density ratio, the rate of
// the best constant relaxation, the explicit step's amplification — is what the coupling
// schemes then do on it, and the converged schemes reach the monolithic solution.
#include "core/case_file.hpp"
#include "core/run_record.hpp"
#include "coupling/added_mass_model.hpp"
#include "fixed_point/factory.hpp"
#include "coupling/run_added_mass_model.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace fsilab;
using namespace fsilab::coupling;
using namespace fsilab::fixed_point;
namespace fixed_point = fsilab::fixed_point;

namespace {

constexpr double dt = 1e-4;

AddedMassModelParameters at_ratio(double ratio, int modes = 32) {
  AddedMassModelParameters p;
  p.density_ratio = ratio;
  p.modes = modes;
  return p;
}

FixedPointMap map_of(const AddedMassModel& model) {
  return
      [&model](const fixed_point::Vector& x, fixed_point::Vector& x_tilde) { x_tilde.local() = model.pass(x.local()); };
}

// Steps the model `steps` times with `scheme` from the last state (predictor of order 0);
// returns the largest coupling iteration count.
int run_scheme(AddedMassModel& model, Acceleration& scheme, int steps, const ConvergenceCriteria& criteria) {
  int most = 0;
  for (int n = 0; n < steps; ++n) {
    fixed_point::Vector x(MPI_COMM_SELF, model.displacement());
    const fixed_point::IterationReport report = scheme.solve_step(map_of(model), x, criteria);
    EXPECT_TRUE(report.converged()) << scheme.name() << " step " << n << ": " << report.reason;
    most = std::max(most, report.iterations);
    model.advance(x.local());
  }
  return most;
}

nlohmann::json run_case(const std::string& strategy, double ratio) {
  const std::string dir = std::string(FSILAB_TEST_OUTPUT_DIR) + "/added-mass-model-" + strategy;
  const CaseFile c = load_case(std::string(FSILAB_SOURCE_DIR) + "/benchmarks/cases/added-mass/model.yaml",
                               {{"strategy", strategy, "test"},
                                {"model.density_ratio", std::to_string(ratio), "test"},
                                {"output.directory", dir, "test"}});
  RunRecord record(MPI_COMM_SELF, dir);
  try {
    run_added_mass_model(c, record);
  } catch (const Diverged& e) {
    nlohmann::json s = record.summary(RunStatus::diverged, e.what());
    record.finish(RunStatus::diverged, e.what());
    return s;
  }
  nlohmann::json s = record.summary(RunStatus::completed, "");
  record.finish(RunStatus::completed);
  return s;
}

}  // namespace

TEST(CouplingAddedMassModel, UndampedIterationFailsExactlyBelowThePredictedCriticalRatio) {
  const double critical = AddedMassModel(at_ratio(1.0), dt).predict(0).critical_density_ratio;
  // The channel's first mode: rho_f L / (pi tanh(pi R / L)) over rho_f h_s, less the wall's
  // stiffness over one step: 52.3 for dt -> 0.
  EXPECT_NEAR(AddedMassModel(at_ratio(1.0), dt).predict(0).critical_density_ratio_dt0, 52.31, 0.01);
  ConvergenceCriteria criteria;
  criteria.max_iterations = 2000;
  criteria.absolute_tolerance = 0.0;
  auto undamped = make_acceleration("constant", {{"omega", 1.0}});
  for (double factor : {0.98, 1.02}) {
    AddedMassModel model(at_ratio(factor * critical), dt);
    model.advance(model.monolithic_step());  // a state with a load and a motion
    fixed_point::Vector x(MPI_COMM_SELF, model.displacement());
    const fixed_point::IterationReport report = undamped->solve_step(map_of(model), x, criteria);
    if (factor < 1.0) EXPECT_EQ(report.status, fixed_point::IterationStatus::diverged) << report.reason;
    else EXPECT_TRUE(report.converged()) << report.reason;
  }
}

TEST(CouplingAddedMassModel, BestConstantRelaxationContractsAtThePredictedRate) {
  AddedMassModel model(at_ratio(1.2), dt);
  const AddedMassPrediction p = model.predict(0);
  ASSERT_GT(p.sigma_max, 40.0);  // m_a,1 ~ 52 kg/m^2 against m_s = 1.2: the added-mass regime
  ConvergenceCriteria criteria;
  criteria.max_iterations = 2000;
  criteria.absolute_tolerance = 0.0;
  auto relaxed = make_acceleration("constant", {{"omega", p.optimal_omega}});
  model.advance(model.monolithic_step());
  fixed_point::Vector x(MPI_COMM_SELF, model.displacement());
  const fixed_point::IterationReport report = relaxed->solve_step(map_of(model), x, criteria);
  ASSERT_TRUE(report.converged()) << report.reason;
  // The map is diagonal in the modes, so every iteration shrinks |r| by at most the rate.
  const auto& r = report.residual_norms;
  for (std::size_t k = 1; k < r.size(); ++k) EXPECT_LE(r[k], p.optimal_rate * r[k - 1] * (1 + 1e-9)) << k;
  // ...and the slowest mode sets it: the last iterations contract at the rate itself.
  EXPECT_NEAR(r.back() / r[r.size() - 2], p.optimal_rate, 1e-3);
  RecordProperty("constant_optimal_iterations", report.iterations);
}

TEST(CouplingAddedMassModel, AcceleratedSchemesReachTheMonolithicSolution) {
  const int steps = 60, modes = 8;
  AddedMassModel exact(at_ratio(1.2, modes), dt);
  for (int n = 0; n < steps; ++n) exact.advance(exact.monolithic_step());
  ConvergenceCriteria criteria;
  criteria.relative_tolerance = 1e-12;
  criteria.absolute_tolerance = 0.0;
  criteria.max_iterations = 200;
  for (const char* name : {"aitken", "iqn-ils", "anderson"}) {
    AddedMassModel model(at_ratio(1.2, modes), dt);
    auto scheme =
        make_acceleration(name, name == std::string("anderson") ? nlohmann::json{{"m", 10}} : nlohmann::json::object());
    const int most = run_scheme(model, *scheme, steps, criteria);
    EXPECT_LT((model.displacement() - exact.displacement()).norm(), 1e-9 * exact.displacement().norm()) << name;
    // A linear map of 8 unknowns: a quasi-Newton scheme that keeps every residual difference
    // of the step has it exactly after 8 of them, so at most 8 + 2 evaluations (+1 round-off).
    if (std::string(name) == "iqn-ils") {
      EXPECT_LE(most, modes + 3);
    }
    RecordProperty(std::string(name) + "_max_iterations", most);
  }
}

TEST(CouplingAddedMassModel, MonolithicStepConservesEnergyAfterThePulse) {
  AddedMassModel model(at_ratio(1.2), dt);
  while (model.time() < 3.2e-3) model.advance(model.monolithic_step());  // the pulse ends at 3.1 ms
  const double e0 = model.energy();
  ASSERT_GT(e0, 0.0);
  for (int n = 0; n < 2000; ++n) model.advance(model.monolithic_step());
  EXPECT_NEAR(model.energy(), e0, 1e-11 * e0);
}

TEST(CouplingAddedMassModel, ExplicitCouplingDivergesWhereItsAmplificationExceedsOne) {
  // Through the case file and the problem's driver, as `fsilab run added-mass/model` does:
  // 200 steps with the linear predictor. The explicit step is never quite stable (the lagged
  // added mass feeds energy in), so what the window shows is the growth over its 200 steps.
  const int steps = 200;
  int unstable = 0;
  std::vector<double> errors;  // of the runs that stay bounded, by increasing ratio
  for (double ratio : {1.2, 100.0, 300.0, 1000.0, 10000.0}) {
    const nlohmann::json s = run_case("explicit", ratio);
    const double growth = std::pow(s["quantities"]["prediction"]["explicit_amplification"].get<double>(), steps);
    if (growth > 1e3) {
      ++unstable;
      EXPECT_EQ(s["status"], "diverged") << "ratio " << ratio << ": predicted growth " << growth;
    } else if (growth < 2.0) {
      EXPECT_EQ(s["status"], "completed") << "ratio " << ratio << ": " << s["reason"];
      errors.push_back(std::abs(s["quantities"]["w_mid"]["error"]["relative"].get<double>()));
    }
  }
  EXPECT_GT(unstable, 0);
  // Bounded is not accurate: the force lags one step, an error of the order of the added-mass
  // ratio sigma_1 (100 % at ratio 300), which falls like 1/ratio on heavier walls.
  ASSERT_GE(errors.size(), 3u);
  for (std::size_t i = 1; i < errors.size(); ++i) EXPECT_LT(errors[i], errors[i - 1] / 2.5) << i;
  EXPECT_LT(errors.back(), 0.05);
  // The monolithic solver at the lightest wall: completes, and is its own reference.
  const nlohmann::json u = run_case("unified", 1.2);
  EXPECT_EQ(u["status"], "completed");
  EXPECT_NEAR(u["quantities"]["w_mid"]["error"]["relative"].get<double>(), 0.0, 1e-15);
}
