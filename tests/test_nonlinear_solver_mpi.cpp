// core's NonlinearSolver on a problem built here with Tpetra alone: the 1D reaction–diffusion
// equation -u'' + c u^3 = f on a chain of nodes, u fixed at both ends. Each policy (residual
// or increment test, Dirichlet targets held or reached by the first increment, Newton, chord
// reuse, Picard form) must reach the same discrete solution, on 1 and on 2 ranks.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/nonlinear_solver.hpp"

namespace {

namespace la = fsilab::la;
namespace nl = fsilab::nonlinear;
using Teuchos::RCP;

constexpr int nodes = 41;
constexpr double c = 20.0, f = 1.0, left = 0.5, right = -0.25;
constexpr double s = (nodes - 1.0) * (nodes - 1.0);  // 1/h^2 on the unit interval

struct Chain {
  RCP<const la::Map> map = Teuchos::rcp(new la::Map(nodes, 0, la::make_comm(MPI_COMM_WORLD)));
  RCP<la::CrsMatrix> laplacian = matrix(nullptr, 0.0);
  fsilab::DirichletBC dirichlet;
  int assemblies = 0, jacobians = 0, prepared = 0;
  nl::Parts last_parts = nl::Parts::both;

  Chain() {
    for (la::GlobalOrdinal g : {la::GlobalOrdinal(0), la::GlobalOrdinal(nodes - 1)}) {
      const int local = map->getLocalElement(g);
      if (local < 0) continue;
      dirichlet.dofs.push_back(local);
      dirichlet.values.push_back(g == 0 ? left : right);
    }
  }

  /// The tridiagonal -d2/dx2 plus diag(factor c u_i^2) (no u: the Laplacian alone).
  RCP<la::CrsMatrix> matrix(const la::Vector* u, double factor) const {
    auto A = Teuchos::rcp(new la::CrsMatrix(map, 3));
    const auto uv = u ? u->getData(0) : Teuchos::ArrayRCP<const double>();
    for (la::GlobalOrdinal g : map->getNodeElementList()) {
      const double ui = u ? uv[map->getLocalElement(g)] : 0.0;
      std::vector<la::GlobalOrdinal> cols{g};
      std::vector<double> vals{2.0 * s + factor * c * ui * ui};
      if (g > 0) cols.push_back(g - 1), vals.push_back(-s);
      if (g + 1 < nodes) cols.push_back(g + 1), vals.push_back(-s);
      A->insertGlobalValues(g, Teuchos::ArrayView<const la::GlobalOrdinal>(cols),
                            Teuchos::ArrayView<const double>(vals));
    }
    A->fillComplete();
    return A;
  }

  RCP<la::Vector> residual(const la::Vector& u) const {
    auto r = Teuchos::rcp(new la::Vector(map));
    laplacian->apply(u, *r);
    auto rv = r->getDataNonConst(0);
    auto uv = u.getData(0);
    for (std::size_t i = 0; i < u.getLocalLength(); ++i) rv[i] += c * uv[i] * uv[i] * uv[i] - f;
    return r;
  }

  /// Newton's Jacobian, or with `picard` the system A(u) u_new = f.
  nl::Problem problem(bool picard) {
    nl::Problem p;
    p.prepare = [this](const la::Vector&) { ++prepared; };
    p.assemble = [this, picard](const la::Vector& u, nl::Parts parts) {
      ++assemblies;
      last_parts = parts;
      nl::Linearization lin;
      if (parts != nl::Parts::jacobian) lin.residual = residual(u);
      if (parts == nl::Parts::residual) return lin;
      ++jacobians;
      lin.jacobian = matrix(&u, picard ? 1.0 : 3.0);
      if (picard) {
        lin.iterate_rhs = Teuchos::rcp(new la::Vector(map));
        lin.iterate_rhs->putScalar(f);
      }
      return lin;
    };
    p.increments = [](const la::Vector& u, const la::Vector& u_new, const la::Vector*) {
      la::Vector du(u_new, Teuchos::Copy);
      du.update(-1.0, u, 1.0);
      return std::vector<double>{du.norm2() / u_new.norm2()};
    };
    return p;
  }
};

fsilab::LinearSolver direct() {
  return fsilab::LinearSolver(fsilab::solver_parameters_from_json(nlohmann::json::parse(R"({"type":"direct"})")));
}

/// The Newton solution, to compare the other policies with.
la::Vector newton_solution(Chain& chain, nl::Report* out = nullptr) {
  auto linear = direct();
  nl::ResidualTest test(1e-12, 0.0);
  nl::NonlinearSolver solver(linear, test, {25, nl::DirichletPolicy::reached_by_first_increment});
  la::Vector u(chain.map);
  const nl::Report report = solver.solve(chain.problem(false), chain.dirichlet, u);
  if (out) *out = report;
  return u;
}

double difference(const la::Vector& a, const la::Vector& b) {
  la::Vector d(a, Teuchos::Copy);
  d.update(-1.0, b, 1.0);
  return d.normInf();
}

TEST(NonlinearSolver, NewtonReachesTheTargetsThroughTheFirstIncrement) {
  Chain chain;
  nl::Report report;
  const la::Vector u = newton_solution(chain, &report);
  ASSERT_TRUE(report.converged());
  EXPECT_LE(report.iterations, 10);
  EXPECT_EQ(report.factorizations, report.iterations);
  EXPECT_EQ(chain.jacobians, report.iterations);  // none at the accepted iterate
  EXPECT_EQ(chain.prepared, chain.assemblies - chain.jacobians);
  auto uv = u.getData(0);
  for (std::size_t i = 0; i < chain.dirichlet.dofs.size(); ++i)
    EXPECT_EQ(uv[chain.dirichlet.dofs[i]], chain.dirichlet.values[i]);
  // Converged to the equation, not to a stalled iterate: the residual fell by many decades.
  ASSERT_GE(report.residuals.size(), 3u);
  EXPECT_LT(report.residual(), 1e-10 * report.residuals[1]);
}

TEST(NonlinearSolver, ChordIterationKeepsTheFactorizationAcrossSolves) {
  Chain chain;
  const la::Vector reference = newton_solution(chain);
  auto linear = direct();
  fsilab::FactorizationReuse reuse(0.5);
  nl::IncrementTest test(1e-10);
  nl::NonlinearSolver solver(linear, test, {60, nl::DirichletPolicy::held}, &reuse);

  reuse.begin_step(1.0);
  la::Vector u(chain.map);
  const nl::Report first = solver.solve(chain.problem(false), chain.dirichlet, u);
  ASSERT_TRUE(first.converged());
  EXPECT_GE(first.factorizations, 1);
  EXPECT_LT(first.factorizations, first.iterations);  // chord steps in between
  EXPECT_EQ(chain.last_parts, nl::Parts::residual);   // the accepted iterate: residual only
  EXPECT_LT(difference(u, reference), 1e-8);

  // From the solution, with the same step size: the kept factorization suffices.
  reuse.begin_step(1.0);
  const nl::Report again = solver.solve(chain.problem(false), chain.dirichlet, u);
  ASSERT_TRUE(again.converged());
  EXPECT_EQ(again.factorizations, 0);
  // A new step size refactors.
  reuse.begin_step(0.5);
  const nl::Report resized = solver.solve(chain.problem(false), chain.dirichlet, u);
  ASSERT_TRUE(resized.converged());
  EXPECT_EQ(resized.factorizations, 1);
}

TEST(NonlinearSolver, PicardFormSolvesForTheNewIterate) {
  Chain chain;
  const la::Vector reference = newton_solution(chain);
  Chain picard;
  auto linear = direct();
  nl::IncrementTest test(1e-11);
  nl::NonlinearSolver solver(linear, test, {200, nl::DirichletPolicy::held});
  la::Vector u(picard.map);
  const nl::Report report = solver.solve(picard.problem(true), picard.dirichlet, u);
  ASSERT_TRUE(report.converged());
  EXPECT_EQ(report.factorizations, report.iterations);
  EXPECT_EQ(picard.prepared, picard.assemblies);  // the hook before every assembly
  EXPECT_EQ(static_cast<int>(report.residuals.size()), picard.assemblies);
  EXPECT_LT(difference(u, reference), 1e-8);
}

TEST(NonlinearSolver, FailuresAreReportedNotThrown) {
  Chain chain;
  auto linear = direct();
  nl::ResidualTest test(1e-12, 0.0);
  la::Vector u(chain.map);
  nl::NonlinearSolver capped(linear, test, {1, nl::DirichletPolicy::reached_by_first_increment});
  const nl::Report limited = capped.solve(chain.problem(false), chain.dirichlet, u);
  EXPECT_EQ(limited.outcome, nl::Outcome::iteration_limit);
  EXPECT_EQ(limited.iterations, 1);

  u.putScalar(std::numeric_limits<double>::quiet_NaN());
  nl::NonlinearSolver solver(linear, test, {25, nl::DirichletPolicy::reached_by_first_increment});
  const nl::Report nan = solver.solve(chain.problem(false), chain.dirichlet, u);
  EXPECT_EQ(nan.outcome, nl::Outcome::not_finite);
  EXPECT_EQ(nan.iterations, 0);
}

TEST(NonlinearSolver, ReuseNeedsHeldDirichletDofs) {
  auto linear = direct();
  nl::IncrementTest test(1e-8);
  fsilab::FactorizationReuse reuse(0.5);
  EXPECT_THROW(nl::NonlinearSolver(linear, test, {25, nl::DirichletPolicy::reached_by_first_increment}, &reuse),
               std::invalid_argument);
}

}  // namespace
