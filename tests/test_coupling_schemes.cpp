// Unit tests of the coupling schemes on tiny, hand-checkable problems: the first Aitken
// steps by the formula, IQN-ILS's finite termination, filtering and reuse, the stopping
// rules (divergence and failure as results), carried state, and the settings factory.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>

#include "core/run_record.hpp"
#include "fixed_point/aitken.hpp"
#include "fixed_point/anderson_kinsol.hpp"
#include "fixed_point/factory.hpp"
#include "fixed_point/iqn_ils.hpp"
#include "coupling/predictor.hpp"

using namespace fsilab::coupling;
using namespace fsilab::fixed_point;
namespace fixed_point = fsilab::fixed_point;

namespace {

fixed_point::Vector vec(std::initializer_list<double> values) {
  Eigen::VectorXd v(values.size());
  int i = 0;
  for (double x : values) v[i++] = x;
  return fixed_point::Vector(MPI_COMM_SELF, v);
}

/// x ↦ J x + b.
FixedPointMap affine_map(const Eigen::MatrixXd& J, const Eigen::VectorXd& b) {
  return [J, b](const fixed_point::Vector& x, fixed_point::Vector& x_tilde) { x_tilde.local() = J * x.local() + b; };
}

/// A non-symmetric n × n matrix with eigenvalues `lambda`: S diag(λ) S⁻¹ with a fixed,
/// well-conditioned S.
Eigen::MatrixXd with_eigenvalues(const Eigen::VectorXd& lambda) {
  const Eigen::Index n = lambda.size();
  Eigen::MatrixXd S = Eigen::MatrixXd::Identity(n, n);
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < n; ++j) S(i, j) += 0.3 * std::sin(1.0 + i + 2.0 * j) / std::sqrt(n);
  return S * lambda.asDiagonal() * S.inverse();
}

ConvergenceCriteria tolerance(double relative) {
  ConvergenceCriteria c;
  c.relative_tolerance = relative;
  return c;
}

void expect_near(const fixed_point::Vector& a, std::initializer_list<double> b, double tol = 1e-14) {
  ASSERT_EQ(a.local_size(), static_cast<Eigen::Index>(b.size()));
  int i = 0;
  for (double v : b) EXPECT_NEAR(a.local()[i++], v, tol);
}

}  // namespace

// (b) H(x) = diag(−1/2, 1/4) x + (1, 2), x_0 = 0, initial ω_0 = 1/2. By hand:
//   r_0 = (1, 2),                 x_1 = x_0 + ω_0 r_0 = (1/2, 1)
//   H(x_1) = (3/4, 9/4),          r_1 = (1/4, 5/4),  r_1 − r_0 = (−3/4, −3/4)
//   ω_1 = −ω_0 r_0ᵀ(r_1 − r_0) / |r_1 − r_0|² = −(1/2)(−9/4)/(9/8) = 1,
//   x_2 = x_1 + ω_1 r_1 = (3/4, 9/4).
TEST(CouplingAitken, FirstStepsByHand) {
  AitkenSettings settings;
  settings.initial_omega = 0.5;
  AitkenRelaxation aitken(settings);
  const auto H = affine_map(Eigen::Vector2d(-0.5, 0.25).asDiagonal(), Eigen::Vector2d(1, 2));
  fixed_point::Vector x = vec({0, 0}), x_tilde = vec({0, 0});
  aitken.begin_step(x);
  H(x, x_tilde);
  EXPECT_EQ(aitken.accelerate(x, x_tilde).omega, 0.5);
  expect_near(x, {0.5, 1.0});
  H(x, x_tilde);
  expect_near(x_tilde, {0.75, 2.25});
  EXPECT_DOUBLE_EQ(aitken.accelerate(x, x_tilde).omega, 1.0);
  expect_near(x, {0.75, 2.25});

  // The same through solve_step: the log holds the same ω.
  AitkenRelaxation again(settings);
  fixed_point::Vector y = vec({0, 0});
  const auto report = again.solve_step(H, y, {});
  ASSERT_TRUE(report.converged()) << report.reason;
  ASSERT_GE(report.updates.size(), 2u);
  EXPECT_EQ(report.updates[0].omega, 0.5);
  EXPECT_DOUBLE_EQ(report.updates[1].omega, 1.0);
  expect_near(y, {2.0 / 3.0, 8.0 / 3.0}, 1e-6);  // x* = (I − J)⁻¹ b
}

TEST(CouplingAitken, CapFirstOmegaAndCarriedState) {
  // ω_1 = 1 by hand (above); a cap of 0.8 holds it and says so.
  const auto H = affine_map(Eigen::Vector2d(-0.5, 0.25).asDiagonal(), Eigen::Vector2d(1, 2));
  AitkenSettings settings;
  settings.initial_omega = 0.5;
  settings.omega_max = 0.8;
  AitkenRelaxation capped(settings);
  fixed_point::Vector x = vec({0, 0}), x_tilde = vec({0, 0});
  capped.begin_step(x);
  H(x, x_tilde);
  capped.accelerate(x, x_tilde);
  H(x, x_tilde);
  const auto info = capped.accelerate(x, x_tilde);
  EXPECT_DOUBLE_EQ(info.omega, 0.8);
  ASSERT_EQ(info.notes.size(), 1u);
  EXPECT_NE(info.notes[0].find("capped"), std::string::npos) << info.notes[0];

  // first_omega = previous: the next step starts from the last ω, which is what carries.
  settings.omega_max = 10.0;
  settings.first_omega = FirstOmega::previous;
  AitkenRelaxation previous(settings);
  EXPECT_TRUE(previous.carried_state().values["omega"].is_null());
  fixed_point::Vector y = vec({0, 0});
  previous.solve_step(H, y, {});
  const double last = previous.omega();
  EXPECT_EQ(previous.carried_state().values["omega"].get<double>(), last);
  y = vec({0, 0});
  const auto second = previous.solve_step(H, y, {});
  EXPECT_EQ(second.updates[0].omega, last);
  EXPECT_NE(second.updates[0].notes[0].find("previous step"), std::string::npos);

  AitkenRelaxation restored(settings);
  restored.restore(previous.carried_state());
  EXPECT_EQ(restored.omega(), previous.omega());
}

TEST(CouplingAitken, OmegaCollapseIsAStall) {
  // A sub-solver that is less accurate (noise 1e-6) than the coupling tolerance: once the
  // iterate is converged to the noise level, Δr is noise and the secant factor shrinks
  // geometrically — Aitken's ω collapses towards 0, which is named as the stall.
  int calls = 0;
  const FixedPointMap H = [&calls](const fixed_point::Vector& x, fixed_point::Vector& x_tilde) {
    x_tilde.local() = 0.5 * x.local().array() + 1.0 + 1e-6 * std::sin(2.0 * calls++ + 1.0);
  };
  AitkenSettings settings;
  settings.stall_omega = 1e-3;
  AitkenRelaxation aitken(settings);
  ConvergenceCriteria criteria;
  criteria.relative_tolerance = 1e-10;  // below the noise: never met
  criteria.stall_window = 0;            // the ω test alone
  fixed_point::Vector x = vec({0.0});
  const auto report = aitken.solve_step(H, x, criteria);
  EXPECT_EQ(report.status, fixed_point::IterationStatus::stalled) << report.reason;
  EXPECT_NE(report.reason.find("collapsed towards 0"), std::string::npos) << report.reason;
  EXPECT_LT(std::abs(report.updates.back().omega), 1e-3);
  EXPECT_EQ(report.residual_norms.size(), static_cast<std::size_t>(report.iterations));
  EXPECT_NEAR(x.local()[0], 2.0, 1e-5);  // the last evaluated iterate, near x* = 2
}

// (c) On x ↦ J x + b in n dimensions, the n residual differences of n + 1 evaluations span
// the space (generically), so update n + 1 is the exact Newton step and evaluation n + 2
// confirms convergence: at most n + 1 updates (the first one relaxed).
TEST(CouplingIqnIls, LinearProblemInAtMostNPlusOneIterations) {
  const int n = 8;
  Eigen::VectorXd lambda(n);
  lambda << -0.95, -0.7, -0.3, 0.1, 0.4, 0.6, 0.8, 0.9;
  const Eigen::MatrixXd J = with_eigenvalues(lambda);
  const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(n, 1.0, 2.0);
  const Eigen::VectorXd exact = (Eigen::MatrixXd::Identity(n, n) - J).lu().solve(b);

  IqnIlsSettings settings;
  settings.filter_tolerance = 1e-10;
  IqnIls iqn(settings);
  fixed_point::Vector x(MPI_COMM_SELF, n);
  const auto report = iqn.solve_step(affine_map(J, b), x, tolerance(1e-10));
  ASSERT_TRUE(report.converged()) << report.reason;
  EXPECT_LE(report.updates.size(), static_cast<std::size_t>(n + 1));
  EXPECT_LE(report.iterations, n + 2);
  EXPECT_LT((x.local() - exact).norm(), 1e-8 * exact.norm());
  EXPECT_EQ(report.updates[0].omega, 0.1);  // the first iteration relaxed with ω0
  RecordProperty("iqn_ils_evaluations_n8", report.iterations);
  EXPECT_EQ(report.updates.back().columns, static_cast<int>(report.updates.size()) - 1);
}

TEST(CouplingIqnIls, FilterDropsADuplicatedAndAZeroColumnAndSaysSo) {
  // Residuals r_0, r_1, r_2 = r_1 + (r_1 − r_0): the two differences are the same vector.
  IqnIlsSettings settings;
  settings.initial_relaxation = 0.5;
  IqnIls iqn(settings);
  fixed_point::Vector x = vec({0, 0, 0});
  iqn.begin_step(x);
  auto step = [&](std::initializer_list<double> xk, std::initializer_list<double> rk) {
    x = vec(xk);
    fixed_point::Vector x_tilde = x + vec(rk);
    return iqn.accelerate(x, x_tilde);
  };
  EXPECT_EQ(step({0, 0, 0}, {1, 0, 0}).columns, 0);
  EXPECT_EQ(step({1, 0, 0}, {2, 1, 0}).columns, 1);
  const auto info = step({2, 1, 1}, {3, 2, 0});
  EXPECT_EQ(info.columns, 1);
  EXPECT_EQ(iqn.columns(), 1);
  ASSERT_EQ(info.notes.size(), 1u);
  EXPECT_NE(info.notes[0].find("QR2 filter dropped the column of step 0 iteration 1"), std::string::npos)
      << info.notes[0];
  EXPECT_NE(info.notes[0].find("dependent"), std::string::npos) << info.notes[0];

  // r_3 = r_2: a zero residual difference.
  const auto zero = step({3, 1, 1}, {3, 2, 0});
  ASSERT_EQ(zero.notes.size(), 1u);
  EXPECT_NE(zero.notes[0].find("zero residual difference"), std::string::npos) << zero.notes[0];
}

// (c) Reuse: a sequence of slowly changing problems, as a time loop would see them. With the
// columns of the last 3 steps the later steps start with a good inverse-Jacobian model.
TEST(CouplingIqnIls, ReuseOfPastStepsLowersIterationCounts) {
  const int n = 30, steps = 8;
  Eigen::VectorXd lambda = Eigen::VectorXd::LinSpaced(n, -0.9, 0.9);
  const Eigen::MatrixXd J0 = with_eigenvalues(lambda);
  Eigen::MatrixXd E(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) E(i, j) = std::cos(0.7 * i - 1.3 * j) / n;

  auto total_iterations = [&](int reused_steps) {
    IqnIlsSettings settings;
    settings.reused_steps = reused_steps;
    IqnIls iqn(settings);
    fixed_point::Vector x(MPI_COMM_SELF, n);
    int total = 0;
    for (int s = 0; s < steps; ++s) {
      const Eigen::MatrixXd J = J0 + 0.01 * s * E;
      const Eigen::VectorXd b = Eigen::VectorXd::Constant(n, 1.0 + 0.1 * s);
      const auto report = iqn.solve_step(affine_map(J, b), x, tolerance(1e-8));
      EXPECT_TRUE(report.converged()) << report.reason;
      total += report.iterations;
    }
    return total;
  };
  const int without = total_iterations(0), with = total_iterations(3);
  RecordProperty("iterations_without_reuse", without);
  RecordProperty("iterations_with_reuse", with);
  EXPECT_LT(with, 0.7 * without) << "without reuse " << without << ", with reuse " << with;
}

TEST(CouplingIqnIls, CarriedStateRoundTrip) {
  const Eigen::MatrixXd J = with_eigenvalues(Eigen::Vector4d(-0.8, -0.2, 0.3, 0.7));
  const Eigen::Vector4d b(1, 2, 3, 4);
  IqnIlsSettings settings;
  settings.reused_steps = 2;
  IqnIls a(settings), b_restored(settings);
  fixed_point::Vector x(MPI_COMM_SELF, 4);
  a.solve_step(affine_map(J, b), x, {});
  b_restored.restore(a.carried_state());
  EXPECT_EQ(b_restored.columns(), a.columns());
  fixed_point::Vector xa = x, xb = x;
  const auto ra = a.solve_step(affine_map(J, 1.1 * b), xa, {});
  const auto rb = b_restored.solve_step(affine_map(J, 1.1 * b), xb, {});
  EXPECT_EQ(ra.iterations, rb.iterations);
  EXPECT_EQ(ra.residual_norms, rb.residual_norms);
  EXPECT_EQ(xa.local(), xb.local());
}

TEST(CouplingLoop, NonFiniteAndThrowingMapsAreResults) {
  const FixedPointMap nan_map = [](const fixed_point::Vector&, fixed_point::Vector& x_tilde) {
    x_tilde.local().setConstant(std::nan(""));
  };
  const FixedPointMap throwing = [](const fixed_point::Vector&, fixed_point::Vector&) {
    throw fsilab::Diverged("inverted cell 17");
  };
  for (const auto& name : scheme_names()) {
    auto scheme = make_acceleration(name);
    fixed_point::Vector x = vec({1, 2});
    auto report = scheme->solve_step(nan_map, x, {});
    EXPECT_EQ(report.status, fixed_point::IterationStatus::diverged) << name;
    EXPECT_NE(report.reason.find("not finite"), std::string::npos) << name << ": " << report.reason;
    EXPECT_EQ(report.residual_norms.size(), 1u) << name;
    report = scheme->solve_step(throwing, x, {});
    EXPECT_EQ(report.status, fixed_point::IterationStatus::diverged) << name;
    EXPECT_NE(report.reason.find("inverted cell 17"), std::string::npos) << name << ": " << report.reason;
  }
}

TEST(CouplingLoop, IterationCapAndExplicitSinglePass) {
  const auto H = affine_map(Eigen::Matrix<double, 1, 1>(0.99), Eigen::Matrix<double, 1, 1>(1.0));
  auto constant = make_acceleration("constant", {{"omega", 1.0}});
  fixed_point::Vector x = vec({0});
  ConvergenceCriteria seven;
  seven.max_iterations = 7;
  const auto capped = constant->solve_step(H, x, seven);
  EXPECT_EQ(capped.status, fixed_point::IterationStatus::iteration_cap);
  EXPECT_EQ(capped.iterations, 7);
  EXPECT_EQ(capped.residual_norms.size(), 7u);

  auto explicit_coupling = make_acceleration("explicit");
  x = vec({0});
  const auto pass = explicit_coupling->solve_step(H, x, {});
  EXPECT_EQ(pass.status, fixed_point::IterationStatus::single_pass);
  EXPECT_EQ(pass.iterations, 1);
  expect_near(x, {1.0});  // x = H(x_pred)
}

TEST(CouplingAnderson, KinsolDrivesTheIteration) {
  AndersonKinsol anderson;
  fixed_point::Vector x = vec({0, 0}), x_tilde = vec({0, 0});
  EXPECT_THROW(anderson.accelerate(x, x_tilde), std::logic_error);
  // Anderson with m ≥ n solves a linear problem like IQN-ILS: x_1 = H(x_0) undamped, then
  // the secant updates; n = 2 needs 2 + 2 evaluations.
  const auto H = affine_map(Eigen::Vector2d(-0.5, 0.25).asDiagonal(), Eigen::Vector2d(1, 2));
  const auto report = anderson.solve_step(H, x, tolerance(1e-10));
  ASSERT_TRUE(report.converged()) << report.reason;
  EXPECT_LE(report.iterations, 4);
  expect_near(x, {2.0 / 3.0, 8.0 / 3.0}, 1e-9);
  EXPECT_EQ(report.updates[0].omega, 1.0);
  EXPECT_EQ(report.updates.back().columns, static_cast<int>(report.updates.size()) - 1);

  // Damping β: the first update is x_1 = x_0 + β r_0; from x_0 = (1, 1), H(x_0) = (1/2, 9/4),
  // r_0 = (−1/2, 5/4), x_1 = (3/4, 13/8).
  AndersonSettings settings;
  settings.damping = 0.5;
  AndersonKinsol damped(settings);
  fixed_point::Vector y = vec({1, 1});
  ConvergenceCriteria two;
  two.max_iterations = 2;
  const auto one = damped.solve_step(H, y, two);
  EXPECT_EQ(one.status, fixed_point::IterationStatus::iteration_cap);
  expect_near(y, {0.75, 1.625});
}

TEST(CouplingFactory, NamesKeysAndMessages) {
  for (const auto& name : scheme_names()) EXPECT_EQ(make_acceleration(name)->name(), name);
  auto aitken = make_acceleration("aitken", {{"initial_omega", 0.3}, {"first_omega", "previous"}});
  EXPECT_EQ(aitken->settings()["initial_omega"], 0.3);
  EXPECT_EQ(aitken->settings()["first_omega"], "previous");
  EXPECT_EQ(make_acceleration("iqn-ils", {{"reused_steps", 4}})->settings()["reused_steps"], 4);

  auto message = [](const std::string& name, const nlohmann::json& settings) {
    try {
      make_acceleration(name, settings);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no exception");
  };
  EXPECT_EQ(message("aitken", {{"omega_init", 0.5}}),
            "coupling scheme 'aitken': unknown key 'omega_init'; allowed: initial_omega, "
            "omega_max, first_omega, stall_omega");
  EXPECT_EQ(message("iqn-ils", {{"max_columns", 2.5}}),
            "coupling scheme 'iqn-ils': 'max_columns' must be an integer, got 2.5");
  EXPECT_EQ(message("aitken", {{"first_omega", "last"}}),
            "coupling scheme 'aitken': 'first_omega' must be one of \"initial\", \"previous\", "
            "got \"last\"");
  EXPECT_EQ(message("explicit", {{"omega", 1}}), "coupling scheme 'explicit': unknown key 'omega'; allowed: none");
  EXPECT_EQ(message("newton", {}),
            "unknown coupling scheme 'newton'; known: explicit, constant, aitken, iqn-ils, anderson");
  EXPECT_NE(message("constant", {{"omega", -1}}).find("omega must be > 0"), std::string::npos);
  EXPECT_NE(message("anderson", {{"damping", 2}}).find("damping must be in (0, 1]"), std::string::npos);

  const auto c = criteria_from_json({{"relative_tolerance", 1e-5}, {"max_iterations", 30}});
  EXPECT_EQ(c.relative_tolerance, 1e-5);
  EXPECT_EQ(c.max_iterations, 30);
  EXPECT_THROW(criteria_from_json({{"tolerance", 1e-5}}), std::invalid_argument);
  EXPECT_THROW(criteria_from_json({{"max_iterations", 0}}), std::invalid_argument);
}

TEST(CouplingPredictor, ExactOnPolynomialsOfItsOrder) {
  // x(t) = 1 + 2t + 3t² at t = 0, 1, 2 (step 1): order 2 predicts x(3) = 34 exactly, order 1
  // the linear extrapolation 2 x(2) − x(1) = 2·17 − 6 = 28, order 0 the last state 17.
  const double x[] = {1.0, 6.0, 17.0};
  const double expected[] = {17.0, 28.0, 34.0};
  for (int order = 0; order <= 2; ++order) {
    InterfacePredictor predictor(order);
    EXPECT_THROW(predictor.predict(), std::logic_error);
    for (double value : x) predictor.push(vec({value, -value}));
    EXPECT_EQ(static_cast<int>(predictor.states().size()), order + 1);
    expect_near(predictor.predict(), {expected[order], -expected[order]}, 1e-12);
  }
  InterfacePredictor short_history(2);  // one state known: order 0 for now
  short_history.push(vec({5.0}));
  expect_near(short_history.predict(), {5.0});
  EXPECT_THROW(InterfacePredictor(3), std::invalid_argument);
}

TEST(IterationReport, JsonRecordOfAStep) {
  const auto H = affine_map(Eigen::Vector2d(-0.5, 0.25).asDiagonal(), Eigen::Vector2d(1, 2));
  fixed_point::Vector x = vec({0, 0});
  const auto json = make_acceleration("aitken")->solve_step(H, x, {}).to_json();
  EXPECT_EQ(json["scheme"], "aitken");
  EXPECT_EQ(json["status"], "converged");
  EXPECT_EQ(json["residuals"].size(), json["iterations"].get<std::size_t>());
  EXPECT_EQ(json["omega"].size(), json["iterations"].get<std::size_t>() - 1);
  EXPECT_EQ(json["omega"][0], 0.5);
  EXPECT_EQ(json["notes"][0], "iteration 0: first omega of the step: initial_omega = 0.5");
}
