// The Teko block preconditioner behind the solver facade, on a stabilized Oseen saddle point
// built here with Tpetra alone: (u, v, p) interleaved per node of a grid, as the P1-P1 flow
// and unified-continuum discretizations lay them out. The velocity block is a convected
// Laplacian, the coupling central differences (gradient and its transpose), and the
// pressure block -beta times a Laplacian, the shape GLS gives it. GMRES with Teko's SIMPLEC
// must recover a known solution, on 1 and on 2 ranks, in far fewer iterations than ILU(0)
// of the whole matrix needs (which ignores the saddle-point structure).
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include <Teuchos_ParameterList.hpp>
#include <nlohmann/json.hpp>

#include "core/linalg.hpp"
#include "core/linear_solver.hpp"
#include "support/world.hpp"

namespace {

using fsilab::LinearSolver;
using fsilab::solver_parameters_from_json;
using fsilab::SolveStats;
namespace la = fsilab::la;
using Teuchos::RCP;

constexpr int grid = 40;  // nodes per side; node n = i + grid * j, dof = 3 n + component

/// The Oseen operator with wind (1, 0.5), viscosity `nu`, pressure stabilization `beta`.
struct Oseen {
  double nu = 0.05, beta = 0.05;
  void row(la::GlobalOrdinal g, std::vector<la::GlobalOrdinal>& cols, std::vector<double>& vals) const {
    const double h = 1.0 / (grid + 1), wx = 1.0, wy = 0.5;
    const la::GlobalOrdinal n = g / 3, c = g % 3, i = n % grid, j = n / grid;
    cols.clear();
    vals.clear();
    auto add = [&](bool inside, la::GlobalOrdinal node, int component, double v) {
      if (!inside) return;
      cols.push_back(3 * node + component);
      vals.push_back(v);
    };
    const bool west = i > 0, east = i + 1 < grid, south = j > 0, north = j + 1 < grid;
    if (c < 2) {  // momentum: -nu Laplacian + upwind convection + gradient of p
      const double d = nu / (h * h);
      add(true, n, c, 4 * d + (wx + wy) / h);
      add(west, n - 1, c, -d - wx / h);
      add(east, n + 1, c, -d);
      add(south, n - grid, c, -d - wy / h);
      add(north, n + grid, c, -d);
      const bool plus = c == 0 ? east : north, minus = c == 0 ? west : south;
      const la::GlobalOrdinal step = c == 0 ? 1 : grid;
      add(plus, n + step, 2, 0.5 / h);
      add(minus, n - step, 2, -0.5 / h);
    } else {  // continuity: the gradient's transpose, and -beta Laplacian (stabilization)
      add(east, n + 1, 0, -0.5 / h);
      add(west, n - 1, 0, 0.5 / h);
      add(north, n + grid, 1, -0.5 / h);
      add(south, n - grid, 1, 0.5 / h);
      add(true, n, 2, -4 * beta);
      add(west, n - 1, 2, beta);
      add(east, n + 1, 2, beta);
      add(south, n - grid, 2, beta);
      add(north, n + grid, 2, beta);
    }
  }
};

/// Nodes split contiguously over the ranks, three dofs each (Tpetra's uniform map over the
/// dofs could cut a node in two).
RCP<const la::Map> dof_map() {
  auto comm = la::make_comm(MPI_COMM_WORLD);
  const la::Map nodes(grid * grid, 0, comm);
  std::vector<la::GlobalOrdinal> dofs;
  for (la::GlobalOrdinal n : nodes.getNodeElementList())
    for (int c = 0; c < 3; ++c) dofs.push_back(3 * n + c);
  return Teuchos::rcp(new la::Map(3 * grid * grid, Teuchos::ArrayView<const la::GlobalOrdinal>(dofs), 0, comm));
}

/// The values of `oseen` into `on`: inserted into a fresh matrix, or replacing those of a
/// matrix whose graph is fixed.
void fill(const Oseen& oseen, la::CrsMatrix& on, bool insert) {
  std::vector<la::GlobalOrdinal> cols;
  std::vector<double> vals;
  for (la::GlobalOrdinal g : on.getRowMap()->getNodeElementList()) {
    oseen.row(g, cols, vals);
    const Teuchos::ArrayView<const la::GlobalOrdinal> c(cols);
    const Teuchos::ArrayView<const double> v(vals);
    if (insert) on.insertGlobalValues(g, c, v);
    else on.replaceGlobalValues(g, c, v);
  }
  on.fillComplete();
}

RCP<la::CrsMatrix> build(const Oseen& oseen, RCP<la::CrsMatrix> on = Teuchos::null) {
  const bool fresh = on.is_null();
  if (fresh) on = Teuchos::rcp(new la::CrsMatrix(dof_map(), 9));
  else on->resumeFill();
  fill(oseen, *on, fresh);
  return on;
}

/// A new matrix on `A`'s graph: what each Newton assembly hands the solver.
RCP<la::CrsMatrix> build_on_graph(const Oseen& oseen, const la::CrsMatrix& A) {
  auto on = Teuchos::rcp(new la::CrsMatrix(A.getCrsGraph()));
  fill(oseen, *on, false);
  return on;
}

la::MultiVector known_solution(const RCP<const la::Map>& map) {
  la::MultiVector x(map, 1);
  auto data = x.getDataNonConst(0);
  const auto gids = map->getNodeElementList();
  for (decltype(gids.size()) k = 0; k < gids.size(); ++k) data[k] = 1.0 + std::sin(0.37 * gids[k]);
  return x;
}

struct Outcome {
  SolveStats stats;
  double error = 0.0;  ///< ||x - x*|| / ||x*||
};

Outcome solve(LinearSolver& solver, const RCP<const la::CrsMatrix>& A) {
  const la::MultiVector exact = known_solution(A->getRowMap());
  la::MultiVector b(A->getRangeMap(), 1), x(A->getDomainMap(), 1);
  A->apply(exact, b);
  x.putScalar(0.0);
  Outcome o;
  o.stats = solver.solve(b, x);
  x.update(-1.0, exact, 1.0);
  o.error = x.getVector(0)->norm2() / exact.getVector(0)->norm2();
  return o;
}

LinearSolver make(const std::string& json, std::vector<int> blocks = {2, 1}) {
  return LinearSolver(solver_parameters_from_json(nlohmann::json::parse(json)), std::move(blocks));
}

const std::string simplec = R"({"method": "GMRES", "restart": 200, "tolerance": 1e-9, "max iterations": 600,
                                "preconditioner": "Teko"})";

TEST(TekoPreconditioner, SimplecRecoversTheKnownSolutionInFewIterations) {
  const auto A = build(Oseen{});
  LinearSolver teko = make(simplec);
  teko.set_operator(A);
  const Outcome t = solve(teko, A);
  LinearSolver ilu = make(R"({"method": "GMRES", "restart": 200, "tolerance": 1e-9, "max iterations": 600,
                              "preconditioner": "ILU"})");
  ilu.set_operator(A);
  const Outcome i = solve(ilu, A);
  if (fsilab::test::world_rank() == 0)
    std::cout << "  " << teko.description() << ": " << t.stats.iterations << " iterations, error " << t.error
              << "; ILU(0) of the whole matrix: " << i.stats.iterations << " iterations (converged "
              << i.stats.converged << ")\n";
  EXPECT_TRUE(t.stats.converged) << t.stats.message;
  EXPECT_LT(t.stats.relative_residual, 1e-9);
  EXPECT_LT(t.error, 1e-6);
  EXPECT_NE(teko.description().find("Teko SIMPLEC (blocks 2+1)"), std::string::npos) << teko.description();
  // The block factorization knows the saddle point; ILU(0) of the interleaved matrix does not.
  EXPECT_LT(3 * t.stats.iterations, i.stats.converged ? i.stats.iterations : 600);
}

// Newton and ALE change the values on a fixed graph: the in-place path must refresh Teko's
// blocks, so that it preconditions the new matrix as well as a fresh solver would.
TEST(TekoPreconditioner, NewValuesInPlaceAreTheNewOperator) {
  auto A = build(Oseen{});
  LinearSolver reused = make(simplec);
  reused.set_operator(A);
  solve(reused, A);
  build(Oseen{0.02, 0.1}, A);  // same object, new values
  reused.set_operator(A);
  const Outcome again = solve(reused, A);
  LinearSolver fresh = make(simplec);
  fresh.set_operator(A);
  const Outcome first = solve(fresh, A);
  EXPECT_TRUE(again.stats.converged) << again.stats.message;
  EXPECT_LT(again.error, 1e-6);
  EXPECT_EQ(again.stats.iterations, first.stats.iterations);
}

// Each Newton assembly is a new matrix on the same graph. The AMG blocks then keep their
// aggregates and rebuild the rest, which must precondition the new values about as well as
// a fresh build: the aggregates depend on the graph and, through the dropping, weakly on the
// values.
TEST(TekoPreconditioner, ANewMatrixOnTheSameGraphKeepsTheAggregatesAndItsQuality) {
  const std::string amg = R"({"method": "GMRES", "restart": 200, "tolerance": 1e-9, "max iterations": 600,
                              "preconditioner": "Teko", "teko inverse": "SIMPLEC-AMG"})";
  const auto A = build(Oseen{});
  LinearSolver reused = make(amg);
  reused.set_operator(A);
  solve(reused, A);
  const auto B = build_on_graph(Oseen{0.02, 0.1}, *A);
  reused.set_operator(B);
  const Outcome again = solve(reused, B);
  LinearSolver fresh = make(amg);
  fresh.set_operator(B);
  const Outcome first = solve(fresh, B);
  if (fsilab::test::world_rank() == 0)
    std::cout << "  SIMPLEC-AMG on new values: " << again.stats.iterations << " iterations rebuilt on the kept "
              << "aggregates, " << first.stats.iterations << " built afresh\n";
  EXPECT_TRUE(again.stats.converged) << again.stats.message;
  EXPECT_LT(again.error, 1e-6);
  EXPECT_LE(again.stats.iterations, first.stats.iterations + first.stats.iterations / 4 + 1);
}

// A case's own entry, here plain SIMPLE (the velocity block's diagonal in the Schur
// complement instead of its absolute row sums), picked by name over the default.
TEST(TekoPreconditioner, AnotherLibraryEntryIsChosenByName) {
  const auto A = build(Oseen{});
  LinearSolver simple = make(R"({"method": "GMRES", "restart": 200, "tolerance": 1e-9, "max iterations": 600,
      "preconditioner": "Teko", "teko inverse": "SIMPLE",
      "teko": {"SIMPLE": {"Type": "NS SIMPLE", "Inverse Velocity Type": "ILU", "Inverse Pressure Type": "ILU",
                          "Explicit Velocity Inverse Type": "Diagonal", "Alpha": 0.8}}})");
  simple.set_operator(A);
  const Outcome o = solve(simple, A);
  if (fsilab::test::world_rank() == 0)
    std::cout << "  " << simple.description() << ": " << o.stats.iterations << " iterations\n";
  EXPECT_TRUE(o.stats.converged) << o.stats.message;
  EXPECT_LT(o.error, 1e-6);
  EXPECT_NE(simple.description().find("Teko SIMPLE (blocks 2+1)"), std::string::npos) << simple.description();
}

// The mesh motion shares the case's solver section but has one kind of unknown.
TEST(TekoPreconditioner, ASystemWithoutBlocksFallsBackToIluAndSaysSo) {
  LinearSolver one = make(simplec, {});
  EXPECT_NE(one.description().find("ILU(0) (Teko asked for; this system has one block)"), std::string::npos)
      << one.description();
}

void expect_rejected(const std::string& json, const std::string& fragment) {
  try {
    LinearSolver s = make(json);
    s.set_operator(build(Oseen{}));
    ADD_FAILURE() << "accepted: " << json;
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

TEST(TekoPreconditioner, BadSettingsNameTheKey) {
  expect_rejected(R"({"preconditioner": "Teko", "teko inverse": "LSC"})",
                  "'teko inverse' \"LSC\" is not an entry of the Teko library; its entries are ILU, SIMPLEC");
  expect_rejected(R"({"preconditioner": "Teko", "block sizes": [3]})", "'block sizes' must list at least two blocks");
  expect_rejected(R"({"preconditioner": "Teko", "teko": {"SIMPLEC": 1}})",
                  "'teko' entry \"SIMPLEC\" must be a sublist");
  expect_rejected(R"({"preconditioner": "Teko", "block sizes": "2,1"})", "'block sizes' must be a list of integers");
  // A layout that does not tile a rank's rows (4 + 3 per node; 4800 or 2400 rows).
  expect_rejected(R"({"preconditioner": "Teko", "block sizes": [4, 3]})", "unknowns per node");
}

}  // namespace
