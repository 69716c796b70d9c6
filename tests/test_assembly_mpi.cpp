// Assembly into Tpetra on 1 and 2 ranks: the discrete Laplacian annihilates constants and
// reproduces the energy of linear functions, Dirichlet conditions keep the matrix symmetric
// and are satisfied exactly, probes and boundary integrals are exact where they must be, and
// a solution does not depend on the number of ranks.
#include "core/assembler.hpp"
#include "core/gmsh_io.hpp"
#include "core/lagrange.hpp"
#include "core/partition.hpp"
#include "core/probe.hpp"
#include "verification/elliptic.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>

using namespace fsilab;

namespace {

Mesh box(int dim, double h, int level, MPI_Comm comm = MPI_COMM_WORLD) {
  GlobalMesh g;
  int r = 0;
  MPI_Comm_rank(comm, &r);
  if (r == 0) g = unit_box_mesh(dim, h, level);
  return distribute(g, comm);
}

/// Stiffness matrix of -Laplace on a P1/P2 scalar space.
template <int D, int Degree>
Teuchos::RCP<la::FECrsMatrix> laplacian(const Assembler& assembler) {
  constexpr int N = Degree == 1 ? D + 1 : (D == 2 ? 6 : 10);
  const Mesh& mesh = assembler.space().mesh();
  const ReferenceTabulation tab(D, Degree, 2 * (Degree - 1));
  auto A = assembler.new_matrix();
  assembler.add_cells<N>(*A, [&](int c, ElementMatrix<N>& Ae) {
    const auto map = cell_map<D>(mesh, c);
    for (int q = 0; q < tab.rule->size(); ++q) {
      const auto G = physical_gradients<D, N>(tab, q, map.J_inv_T);
      Ae += tab.rule->weights[q] * std::abs(map.det) * G * G.transpose();
    }
  });
  Assembler::finish(*A);
  return A;
}

template <int D, int Degree>
void check_laplacian() {
  Mesh mesh = box(D, D == 2 ? 0.2 : 0.4, 1);
  FunctionSpace V(mesh, Degree, 1);
  Assembler assembler(V);
  auto A = laplacian<D, Degree>(assembler);
  la::Vector one(V.owned_map()), x(V.owned_map()), y(V.owned_map());
  one.putScalar(1.0);
  V.interpolate(x, [](const std::array<double, 3>& p, int) { return p[0] + 2.0 * p[1]; });
  A->apply(one, y);
  EXPECT_LT(y.normInf(), 1e-12);
  A->apply(x, y);
  EXPECT_NEAR(x.dot(y), 5.0, 1e-11);  // |grad (x + 2y)|^2 over the unit box

  // Dirichlet data g = x + 2y on the whole boundary, zero source: the exact solution is the
  // (harmonic) g itself, which P1 and P2 reproduce exactly.
  std::vector<int> markers;
  for (const auto& [name, tag] : mesh.names.facet_groups) markers.push_back(tag);
  DirichletBC bc;
  bc.dofs = assembler.boundary_dofs(markers);
  for (int dof : bc.dofs) {
    const auto p = V.node_coordinates(dof);
    bc.values.push_back(p[0] + 2.0 * p[1]);
  }
  auto b = Assembler::finish(*assembler.new_rhs());
  Assembler::apply_dirichlet(*A, *b, bc);
  la::Vector p(V.owned_map()), q(V.owned_map()), Ap(V.owned_map()), Aq(V.owned_map());
  p.randomize();
  q.randomize();
  A->apply(p, Ap);
  A->apply(q, Aq);
  EXPECT_NEAR(q.dot(Ap), p.dot(Aq), 1e-12 * std::abs(q.dot(Ap)));
  A->apply(x, y);
  y.update(-1.0, *b, 1.0);
  EXPECT_LT(y.normInf(), 1e-12);
}

}  // namespace

TEST(Assembly, LaplacianP1In2D) { check_laplacian<2, 1>(); }
TEST(Assembly, LaplacianP2In2D) { check_laplacian<2, 2>(); }
TEST(Assembly, LaplacianP1In3D) { check_laplacian<3, 1>(); }
TEST(Assembly, LaplacianP2In3D) { check_laplacian<3, 2>(); }

TEST(Probe, ReproducesTheInterpolatedPolynomialAnywhere) {
  for (int dim : {2, 3})
    for (int degree : {1, 2}) {
      Mesh mesh = box(dim, dim == 2 ? 0.2 : 0.4, 0);
      FunctionSpace V(mesh, degree, 2);
      la::Vector u(V.owned_map()), ghosted(V.overlap_map());
      // component 0 linear, component 1 quadratic (exact only for P2)
      auto f = [](const std::array<double, 3>& p, int k) {
        return k == 0 ? 1.0 + p[0] - 3.0 * p[1] + p[2] : p[0] * p[1] + p[2] * p[2];
      };
      V.interpolate(u, f);
      V.to_ghosted(u, ghosted);
      for (std::array<double, 3> point : {std::array<double, 3>{0.31, 0.72, 0.4}, {0.5, 0.5, 0.5}, {1.0, 0.0, 0.0}}) {
        if (dim == 2) point[2] = 0.0;
        const auto value = PointProbe(V, point).evaluate(ghosted);
        EXPECT_NEAR(value[0], f(point, 0), 1e-12);
        if (degree == 2) {
          EXPECT_NEAR(value[1], f(point, 1), 1e-12);
        }
      }
      EXPECT_THROW(PointProbe(V, {1.5, 0.5, 0.5}).evaluate(ghosted), std::runtime_error);
    }
}

TEST(Probe, BoundaryIntegralsAndFlux) {
  Mesh mesh = box(2, 0.2, 1);
  FunctionSpace V(mesh, 2, 2);
  la::Vector u(V.owned_map()), ghosted(V.overlap_map());
  V.interpolate(u, [](const std::array<double, 3>& p, int k) { return k == 0 ? p[0] * p[0] : p[1]; });
  V.to_ghosted(u, ghosted);
  const int right = mesh.names.facet_tag("right"), top = mesh.names.facet_tag("top");
  // integral of (x^2, y) over x = 1: (1, 1/2); over y = 1: (1/3, 1)
  auto r = boundary_integral(V, ghosted, {right});
  EXPECT_NEAR(r[0], 1.0, 1e-12);
  EXPECT_NEAR(r[1], 0.5, 1e-12);
  auto t = boundary_integral(V, ghosted, {top});
  EXPECT_NEAR(t[0], 1.0 / 3.0, 1e-12);
  // divergence theorem: flux of (x^2, y) out of the unit square = integral of (2x + 1) = 2
  std::vector<int> all;
  for (const auto& [name, tag] : mesh.names.facet_groups) all.push_back(tag);
  EXPECT_NEAR(boundary_flux(V, ghosted, all), 2.0, 1e-12);
}

TEST(RankInvariance, SolutionOnAllRanksEqualsTheSerialOne) {
  // The same problem on the world communicator and on rank 0 alone; values compared by the
  // rank-independent node ids. Agreement is to the iterative solver's tolerance.
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  MPI_Comm self;
  MPI_Comm_split(MPI_COMM_WORLD, rank == 0 ? 0 : MPI_UNDEFINED, 0, &self);

  verification::EllipticSettings s;
  s.problem = verification::EllipticProblem::linear_elasticity;
  s.degree = 2;
  s.solver.set("type", "krylov");
  s.solver.set("method", "CG");
  s.solver.set("preconditioner", "MueLu");
  s.solver.set("tolerance", 1e-12);

  auto gather = [](const verification::EllipticResult& r, MPI_Comm comm) {
    const FunctionSpace& V = *r.space;
    std::vector<double> local;
    auto values = r.solution->getData(0);
    for (int n = 0; n < V.num_owned_nodes(); ++n)
      for (int k = 0; k < V.components(); ++k) {
        local.push_back(static_cast<double>(V.node_original_id(n)));
        local.push_back(values[n * V.components() + k]);
      }
    int size = 1, count = static_cast<int>(local.size());
    MPI_Comm_size(comm, &size);
    std::vector<int> counts(size), offsets(size, 0);
    MPI_Allgather(&count, 1, MPI_INT, counts.data(), 1, MPI_INT, comm);
    for (int i = 1; i < size; ++i) offsets[i] = offsets[i - 1] + counts[i - 1];
    std::vector<double> all(offsets[size - 1] + counts[size - 1]);
    MPI_Allgatherv(local.data(), count, MPI_DOUBLE, all.data(), counts.data(), offsets.data(), MPI_DOUBLE, comm);
    std::multimap<long long, double> by_id;
    for (std::size_t i = 0; i < all.size(); i += 2) by_id.emplace(static_cast<long long>(all[i]), all[i + 1]);
    return by_id;
  };

  Mesh mesh = box(2, 0.2, 1);
  const auto parallel = gather(verification::solve_manufactured(mesh, s), MPI_COMM_WORLD);
  if (rank == 0) {
    Mesh serial_mesh = box(2, 0.2, 1, self);
    const auto serial = gather(verification::solve_manufactured(serial_mesh, s), self);
    ASSERT_EQ(serial.size(), parallel.size());
    double worst = 0.0;
    for (auto a = serial.begin(), b = parallel.begin(); a != serial.end(); ++a, ++b) {
      ASSERT_EQ(a->first, b->first);
      worst = std::max(worst, std::abs(a->second - b->second));
    }
    EXPECT_LT(worst, 1e-9) << "on " << size << " ranks";
    MPI_Comm_free(&self);
  }
}
