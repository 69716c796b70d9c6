// (a) and (e): the schemes on linear contractions x ↦ A x + b (spectral radius < 1), with the
// interface split over the ranks. Each scheme must reach the fixed point that many undamped
// iterations reach, in far fewer iterations, and give the same iterates on the split
// interface as on one rank (every rank also solves the whole problem on MPI_COMM_SELF and
// compares), so 1 and 2 ranks give the same results.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>

#include "fixed_point/factory.hpp"

using namespace fsilab::fixed_point;
namespace fixed_point = fsilab::fixed_point;

namespace {

constexpr int n = 40;

struct Problem {
  std::string name;
  Eigen::MatrixXd A;
  Eigen::VectorXd b;
};

/// A = S diag(λ) S⁻¹, non-symmetric, with a fixed well-conditioned S.
Problem make_problem(std::string name, const Eigen::VectorXd& lambda) {
  Eigen::MatrixXd S = Eigen::MatrixXd::Identity(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) S(i, j) += 0.3 * std::sin(1.0 + i + 2.0 * j) / std::sqrt(double(n));
  Eigen::VectorXd b(n);
  for (int i = 0; i < n; ++i) b[i] = 1.0 + 0.5 * std::cos(0.3 * i);
  return {std::move(name), S * lambda.asDiagonal() * S.inverse(), b};
}

/// Eigenvalues spread over [−0.5, 0.9]: plain iteration converges at the rate 0.9.
Problem spread_spectrum() { return make_problem("spread", Eigen::VectorXd::LinSpaced(n, -0.5, 0.9)); }

/// One eigenvalue −0.99, the others in [−0.5, 0.5]: plain iteration crawls, alternating.
Problem near_minus_one() {
  Eigen::VectorXd lambda = Eigen::VectorXd::LinSpaced(n, -0.5, 0.5);
  lambda[0] = -0.99;
  return make_problem("near -1", lambda);
}

/// The rows [first, first + count) of this rank in a block split over comm, or all rows on
/// the first rank (the others, like most ranks of an FSI run, own no interface node).
struct Rows {
  int first, count;
  std::vector<int> counts, firsts;  ///< of every rank
};
enum class Split { blocks, all_on_first };
Rows split(MPI_Comm comm, Split how) {
  int rank = 0, size = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &size);
  Rows rows{0, 0, std::vector<int>(size), std::vector<int>(size)};
  for (int r = 0; r < size; ++r) {
    rows.firsts[r] = how == Split::blocks ? n * r / size : (r == 0 ? 0 : n);
    rows.counts[r] = (how == Split::blocks ? n * (r + 1) / size : n) - rows.firsts[r];
  }
  rows.first = rows.firsts[rank];
  rows.count = rows.counts[rank];
  return rows;
}

Eigen::VectorXd gather(const fixed_point::Vector& x, const Rows& rows) {
  Eigen::VectorXd all(n);
  MPI_Allgatherv(x.local().data(), rows.count, MPI_DOUBLE, all.data(), rows.counts.data(), rows.firsts.data(),
                 MPI_DOUBLE, x.comm());
  return all;
}

/// H on the split interface: gather x, apply A x + b, keep this rank's rows.
FixedPointMap distributed_map(const Problem& p, const Rows& rows) {
  return [&p, rows](const fixed_point::Vector& x, fixed_point::Vector& x_tilde) {
    x_tilde.local() = (p.A * gather(x, rows) + p.b).segment(rows.first, rows.count);
  };
}

struct Solve {
  fixed_point::IterationReport report;
  Eigen::VectorXd x;  ///< the whole interface
};

Solve solve(const std::string& scheme, const nlohmann::json& settings, const Problem& p, MPI_Comm comm,
            const ConvergenceCriteria& criteria, Split how = Split::blocks) {
  const Rows rows = split(comm, how);
  fixed_point::Vector x(comm, rows.count);
  Solve s;
  s.report = make_acceleration(scheme, settings)->solve_step(distributed_map(p, rows), x, criteria);
  s.x = gather(x, rows);
  return s;
}

ConvergenceCriteria criteria() {
  ConvergenceCriteria c;
  c.relative_tolerance = 1e-8;
  c.absolute_tolerance = 0.0;
  c.max_iterations = 5000;
  return c;
}

/// The fixed point by many undamped iterations (plain Eigen, no coupling code).
Eigen::VectorXd undamped_limit(const Problem& p, int iterations) {
  Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
  for (int k = 0; k < iterations; ++k) x = p.A * x + p.b;
  return x;
}

/// The split interface changes only the order of the sums in the reductions, so the
/// residual histories agree to round-off; the counts may differ by one where the last residual
/// sits at the tolerance (never required exactly equal across rank counts).
void expect_same_iterates(const Solve& split_solve, const Solve& one_rank) {
  EXPECT_NEAR(split_solve.report.iterations, one_rank.report.iterations, 1);
  const auto& a = split_solve.report.residual_norms;
  const auto& b = one_rank.report.residual_norms;
  for (std::size_t k = 0; k < a.size() && k < b.size(); ++k) EXPECT_NEAR(a[k], b[k], 1e-10 * b[0]) << "iteration " << k;
  EXPECT_LT((split_solve.x - one_rank.x).norm(), 1e-7 * one_rank.x.norm());
}

struct Window {
  int low, high;
};

void check(const std::string& scheme, const nlohmann::json& settings, const Problem& p, Window window,
           int undamped_iterations, int speedup) {
  SCOPED_TRACE(scheme + " on " + p.name);
  const Solve split_solve = solve(scheme, settings, p, MPI_COMM_WORLD, criteria());
  const Solve one_rank = solve(scheme, settings, p, MPI_COMM_SELF, criteria());
  ASSERT_TRUE(split_solve.report.converged()) << split_solve.report.reason;

  const Eigen::VectorXd limit = undamped_limit(p, 20000);
  EXPECT_LT((split_solve.x - limit).norm(), 1e-6 * limit.norm());
  const int iterations = split_solve.report.iterations;
  EXPECT_GE(iterations, window.low);
  EXPECT_LE(iterations, window.high);
  EXPECT_LT(speedup * iterations, undamped_iterations) << "undamped: " << undamped_iterations;

  expect_same_iterates(split_solve, one_rank);
  ::testing::Test::RecordProperty(scheme + " on " + p.name, iterations);
}

}  // namespace

// Measured (relative tolerance 1e-8, n = 40): undamped 151 and 1679 iterations; Aitken 46
// and 20, IQN-ILS 29 and 16, Anderson (m = 10) 32 and 17. The windows allow about ±30 %.
TEST(CouplingContraction, AcceleratedSchemesReachTheUndampedFixedPointFaster) {
  const Problem spread = spread_spectrum(), crawling = near_minus_one();
  const Solve undamped_spread = solve("constant", {{"omega", 1.0}}, spread, MPI_COMM_WORLD, criteria());
  const Solve undamped_crawling = solve("constant", {{"omega", 1.0}}, crawling, MPI_COMM_WORLD, criteria());
  ASSERT_TRUE(undamped_spread.report.converged()) << undamped_spread.report.reason;
  ASSERT_TRUE(undamped_crawling.report.converged()) << undamped_crawling.report.reason;
  const int plain_spread = undamped_spread.report.iterations;
  const int plain_crawling = undamped_crawling.report.iterations;
  // Plain iteration converges at the rate ρ(A): |r_k| ≈ |r_0| ρ^k must reach 1e-8 |x*|.
  auto predicted = [](const Problem& p, double rho) {
    const double x_star = undamped_limit(p, 20000).norm();
    return std::log(1e-8 * x_star / p.b.norm()) / std::log(rho);
  };
  EXPECT_NEAR(plain_spread, predicted(spread, 0.9), 0.15 * predicted(spread, 0.9));
  EXPECT_NEAR(plain_crawling, predicted(crawling, 0.99), 0.15 * predicted(crawling, 0.99));

  check("aitken", {}, spread, {32, 60}, plain_spread, 3);
  check("iqn-ils", {}, spread, {20, n + 2}, plain_spread, 4);
  check("anderson", {{"m", 10}}, spread, {22, 42}, plain_spread, 4);

  check("aitken", {}, crawling, {14, 26}, plain_crawling, 50);
  check("iqn-ils", {}, crawling, {11, 21}, plain_crawling, 50);
  check("anderson", {{"m", 10}}, crawling, {12, 22}, plain_crawling, 50);
}

TEST(CouplingContraction, RanksWithoutInterfaceNodes) {
  const Problem p = near_minus_one();
  for (const char* scheme : {"aitken", "iqn-ils", "anderson"}) {
    SCOPED_TRACE(scheme);
    const Solve empty_ranks = solve(scheme, {}, p, MPI_COMM_WORLD, criteria(), Split::all_on_first);
    const Solve one_rank = solve(scheme, {}, p, MPI_COMM_SELF, criteria());
    ASSERT_TRUE(empty_ranks.report.converged()) << empty_ranks.report.reason;
    expect_same_iterates(empty_ranks, one_rank);
  }
}
