// (d) The added-mass model problem of Dirichlet–Neumann coupling (Causin, Gerbeau & Nobile
// 2005, in its 0D form): a piston of mass m_s on a spring k closes an incompressible fluid
// column. The fluid cannot store energy or delay anything, so its force on the piston is
// only inertia plus the driving pressure: F = −m_a a + p(t), with m_a the added mass of the
// column (ρ_f A L for a column of density ρ_f, section A, length L).
//
// Time discretization: Newmark (β = 1/4, γ = 1/2), step dt. Interface unknown: the piston
// displacement x = u_{n+1}. One Dirichlet–Neumann pass H(x):
//   fluid:  the interface moves to x, so a(x) = (x − u*)/(β dt²), u* = u_n + dt v_n + dt²(1/2 − β)
//   a_n,
//           and the fluid pushes with F = −m_a a(x) + p(t_{n+1});
//   solid:  m_s a + k u = F with u = u* + β dt² a   ⇒   H(x) = (F + m_s u*/(β dt²)) / (m_s/(β dt²)
//   + k).
// H is affine with slope dH/dx = −m_a / (m_s + k β dt²): the undamped iteration
// x_{k+1} = H(x_k) converges iff m_a/m_s < 1 + k β dt²/m_s. With m_s = 1, k = 400, dt = 5e-3:
// k β dt² = 400 · 0.25 · 2.5e-5 = 2.5e-3, so the critical ratio is m_a/m_s = 1.0025 and the
// amplification factor is −(m_a/m_s)/1.0025 (−0.8978 at 0.9, −1.0973 at 1.1, −9.975 at 10).
// Explicit coupling in time (one pass per step, predictor with a_{n+1} ≈ a_n) lags the fluid
// force by one step and has the same factor per step: it is unstable for m_a/m_s > 1.0025.
#include <gtest/gtest.h>

#include <cmath>

#include "fixed_point/factory.hpp"

using namespace fsilab::fixed_point;
namespace fixed_point = fsilab::fixed_point;

namespace {

constexpr double m_s = 1.0, k = 400.0, dt = 5e-3, beta = 0.25, gamma_n = 0.5;
constexpr double critical_ratio = 1.0 + k * beta * dt * dt / m_s;  // 1.0025

double pressure(double t) { return std::sin(10.0 * t); }

struct Piston {
  double m_a;
  double u = 0.0, v = 0.0, a = 0.0, t = 0.0;  // state at t_n (p(0) = 0: at rest)

  double u_star() const { return u + dt * v + dt * dt * (0.5 - beta) * a; }
  double acceleration(double x) const { return (x - u_star()) / (beta * dt * dt); }

  /// One Dirichlet–Neumann pass: fluid force from the interface motion, solid response.
  double H(double x) const {
    const double force = -m_a * acceleration(x) + pressure(t + dt);
    return (force + m_s * u_star() / (beta * dt * dt)) / (m_s / (beta * dt * dt) + k);
  }
  /// The monolithic step: (m_s + m_a) a + k u = p, solved at once.
  double monolithic() const {
    const double m = m_s + m_a;
    return (pressure(t + dt) + m * u_star() / (beta * dt * dt)) / (m / (beta * dt * dt) + k);
  }
  void advance(double u_new) {
    const double a_new = acceleration(u_new);
    v += dt * ((1.0 - gamma_n) * a + gamma_n * a_new);
    u = u_new;
    a = a_new;
    t += dt;
  }
  /// The explicit-coupling predictor: the displacement at which the fluid sees a = a_n.
  double lagged_predictor() const { return u + dt * v + 0.5 * dt * dt * a; }

  FixedPointMap map() const {
    return [this](const fixed_point::Vector& x, fixed_point::Vector& x_tilde) { x_tilde.local()[0] = H(x.local()[0]); };
  }
};

fixed_point::Vector scalar(double value) {
  return fixed_point::Vector(MPI_COMM_SELF, Eigen::VectorXd::Constant(1, value));
}

/// Runs `steps` steps with `scheme` from the predictor u_n (explicit: the lagged predictor);
/// returns max |u| and fills the per-step reports.
double run(Piston& piston, Acceleration& scheme, int steps, std::vector<fixed_point::IterationReport>& reports,
           const ConvergenceCriteria& criteria = {}) {
  double largest = 0.0;
  for (int n = 0; n < steps; ++n) {
    fixed_point::Vector x = scalar(scheme.name() == "explicit" ? piston.lagged_predictor() : piston.u);
    reports.push_back(scheme.solve_step(piston.map(), x, criteria));
    piston.advance(x.local()[0]);
    largest = std::max(largest, std::abs(piston.u));
  }
  return largest;
}

}  // namespace

TEST(CouplingAddedMass, UndampedIterationDivergesAboveTheCriticalRatioAndConvergesBelow) {
  ConvergenceCriteria criteria;
  criteria.max_iterations = 1000;
  criteria.absolute_tolerance = 0.0;  // |u| ~ 1e-7 here: let the relative test decide
  auto undamped = make_acceleration("constant", {{"omega", 1.0}});

  // Above: a result, not a crash — status, reason and the residual history, each residual
  // the previous one times the amplification factor computed by hand.
  Piston above{1.1};
  fixed_point::Vector x = scalar(0.0);
  const auto diverged = undamped->solve_step(above.map(), x, criteria);
  EXPECT_EQ(diverged.status, fixed_point::IterationStatus::diverged) << diverged.reason;
  EXPECT_FALSE(diverged.reason.empty());
  ASSERT_GE(diverged.residual_norms.size(), 5u);
  for (std::size_t i = 1; i < diverged.residual_norms.size(); ++i)
    EXPECT_NEAR(diverged.residual_norms[i] / diverged.residual_norms[i - 1], 1.1 / critical_ratio, 1e-9);

  // Below: converges, at the rate 0.9/1.0025 per iteration, so in the number of iterations
  // that the rate predicts from |r_0| and the relative tolerance.
  Piston below{0.9};
  x = scalar(0.0);
  const auto converged = undamped->solve_step(below.map(), x, criteria);
  ASSERT_TRUE(converged.converged()) << converged.reason;
  EXPECT_NEAR(x.local()[0], below.monolithic(), 1e-6 * std::abs(below.monolithic()));
  const double rate = 0.9 / critical_ratio;
  const double target = criteria.relative_tolerance * std::abs(below.monolithic());
  const int predicted =
      1 + static_cast<int>(std::ceil(std::log(target / converged.residual_norms[0]) / std::log(rate)));
  EXPECT_NEAR(converged.iterations, predicted, 1) << "predicted " << predicted;
  RecordProperty("undamped_iterations_at_ratio_0.9", converged.iterations);
}

TEST(CouplingAddedMass, ExplicitCouplingIsUnstableAboveTheCriticalRatioInTime) {
  const int steps = 400;  // 2 s, ten periods of the piston
  auto reference = [&](double ratio) {
    Piston p{ratio};
    double largest = 0.0;
    for (int n = 0; n < steps; ++n) {
      p.advance(p.monolithic());
      largest = std::max(largest, std::abs(p.u));
    }
    return largest;
  };
  for (double ratio : {0.9, 1.1}) {
    Piston piston{ratio};
    auto explicit_coupling = make_acceleration("explicit");
    std::vector<fixed_point::IterationReport> reports;
    const double largest = run(piston, *explicit_coupling, steps, reports);
    for (const auto& r : reports) EXPECT_EQ(r.status, fixed_point::IterationStatus::single_pass);
    const double bound = reference(ratio);
    if (ratio < critical_ratio) EXPECT_LT(largest, 1.5 * bound) << "ratio " << ratio;
    else EXPECT_GT(largest, 1e6 * bound) << "ratio " << ratio;  // grows like 1.097^n
  }
}

TEST(CouplingAddedMass, AitkenIqnIlsAndAndersonConvergeAtRatio10) {
  const double ratio = 10.0;
  const int steps = 100;
  Piston exact{ratio};
  for (int n = 0; n < steps; ++n) exact.advance(exact.monolithic());

  // Undamped, every iteration multiplies the residual by −9.975: diverged at once.
  {
    Piston piston{ratio};
    fixed_point::Vector x = scalar(0.0);
    const auto report = make_acceleration("constant", {{"omega", 1.0}})->solve_step(piston.map(), x, {});
    EXPECT_EQ(report.status, fixed_point::IterationStatus::diverged);
    EXPECT_LE(report.iterations, 6);
  }
  ConvergenceCriteria criteria;
  criteria.relative_tolerance = 1e-10;
  criteria.absolute_tolerance = 0.0;
  for (const char* name : {"aitken", "iqn-ils", "anderson"}) {
    Piston piston{ratio};
    auto scheme = make_acceleration(name);
    std::vector<fixed_point::IterationReport> reports;
    run(piston, *scheme, steps, reports, criteria);
    int most = 0;
    for (const auto& r : reports) {
      ASSERT_TRUE(r.converged()) << name << ": " << r.reason;
      most = std::max(most, r.iterations);
    }
    // One unknown: the secant (Aitken) or least-squares (IQN-ILS, Anderson) update after one
    // residual difference is exact, so 3 evaluations; 4 leaves room for round-off.
    EXPECT_LE(most, 4) << name;
    EXPECT_NEAR(piston.u, exact.u, 1e-8 * std::abs(exact.u)) << name;
    RecordProperty(std::string(name) + "_max_iterations_at_ratio_10", most);
  }
}
