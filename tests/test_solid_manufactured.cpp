// Convergence of the total Lagrangian solid on a manufactured finite-strain solution:
// u_k(X) = alpha sin(w_k . X + phi_k) on the unit square, |Grad u| up to ~0.4 (finite strain,
// far outside the linear range), with the body force b_0 = -Div P(F(u)) computed exactly from
// the law's tangent, Div P_a = A_aJbL d^2 u_b / dX_L dX_J, and u = exact on the boundary.
// Over four nested meshes the errors must fall at the rates of the theory: L2 h^{p+1},
// H1 h^p, for P1 and P2.
#include "core/gmsh_io.hpp"
#include "core/lagrange.hpp"
#include "core/partition.hpp"
#include "core/quadrature.hpp"
#include "solid/static_solver.hpp"

#include <Teuchos_ParameterList.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

using namespace fsilab;
using namespace fsilab::solid;

namespace {

constexpr int D = 2;
constexpr double alpha = 0.15, mu = 1.0, lambda = 1.5;
const double w[D][D] = {{2.2, 1.3}, {-1.1, 2.4}};
const double phi[D] = {0.3, -0.5};

double phase(int k, const double* X) { return w[k][0] * X[0] + w[k][1] * X[1] + phi[k]; }
double exact(int k, const double* X) { return alpha * std::sin(phase(k, X)); }
Tensor2<D> exact_F(const double* X) {
  Tensor2<D> F = Tensor2<D>::Identity();
  for (int k = 0; k < D; ++k)
    for (int J = 0; J < D; ++J) F(k, J) += alpha * std::cos(phase(k, X)) * w[k][J];
  return F;
}

template <class Law>
void body_force(const Law& law, const double* X, double* b) {
  const Tangent<D> A = law.template tangent<D>(exact_F(X));
  for (int a = 0; a < D; ++a) {
    b[a] = 0.0;
    for (int J = 0; J < D; ++J)
      for (int bb = 0; bb < D; ++bb)
        for (int L = 0; L < D; ++L)  // d^2 u_b / dX_L dX_J = -alpha sin(.) w_bL w_bJ
          b[a] -= A(flat<D>(a, J), flat<D>(bb, L)) * (-alpha * std::sin(phase(bb, X)) * w[bb][L] * w[bb][J]);
  }
}

struct Errors {
  double l2, h1;
};

/// Relative L2 and H1-seminorm errors by a degree 2p+2 rule (collective).
Errors errors(const FunctionSpace& V, const la::Vector& u) {
  la::Vector ug(V.overlap_map());
  V.to_ghosted(u, ug);
  auto uv = ug.getData(0);
  const Mesh& mesh = V.mesh();
  const ReferenceTabulation tab(D, V.degree(), 2 * V.degree() + 2);
  const int npc = V.nodes_per_cell();
  double local[4] = {0, 0, 0, 0};
  for (int c = 0; c < mesh.num_cells(); ++c) {
    const int* v = mesh.cell_vertices(c);
    const AffineMap<D> map([&](int i) { return mesh.vertex(v[i]); });
    const int* nodes = V.cell_nodes(c);
    for (int q = 0; q < tab.rule->size(); ++q) {
      const auto X = map.map(tab.rule->points[q]);
      const double wq = tab.rule->weights[q] * std::abs(map.det);
      const Tensor2<D> F = exact_F(X.data());
      for (int a = 0; a < D; ++a) {
        double uh = 0.0;
        Eigen::Vector2d grad = Eigen::Vector2d::Zero();
        for (int i = 0; i < npc; ++i) {
          const double ui = uv[nodes[i] * D + a];
          uh += ui * tab.value(q, i);
          grad += ui * (map.J_inv_T * Eigen::Map<const Eigen::Vector2d>(tab.gradient(q, i)));
        }
        const double ue = exact(a, X.data());
        local[0] += wq * (uh - ue) * (uh - ue);
        local[2] += wq * ue * ue;
        for (int J = 0; J < D; ++J) {
          const double ge = F(a, J) - (a == J);
          local[1] += wq * (grad[J] - ge) * (grad[J] - ge);
          local[3] += wq * ge * ge;
        }
      }
    }
  }
  double global[4];
  MPI_Allreduce(local, global, 4, MPI_DOUBLE, MPI_SUM, mesh.comm);
  return {std::sqrt(global[0] / global[2]), std::sqrt(global[1] / global[3])};
}

std::vector<Errors> convergence(const std::string& law_name, int degree, int levels) {
  std::vector<Errors> out;
  for (int level = 0; level < levels; ++level) {
    GlobalMesh global;
    int rank = 0;
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    if (rank == 0) global = unit_box_mesh(D, 0.25, level);
    const Mesh mesh = distribute(global, MPI_COMM_WORLD);
    const Material material = make_material(law_name, mu, lambda);
    SolidOperator op(mesh, degree, material, 1.0);
    op.set_body_force(
        [&](const double* X, double* b) { std::visit([&](const auto& law) { body_force(law, X, b); }, material); });
    std::vector<int> markers;
    for (const auto& [name, tag] : mesh.names.facet_groups) markers.push_back(tag);
    DirichletBC bc;
    bc.dofs = op.boundary_dofs(markers);
    for (int dof : bc.dofs) bc.values.push_back(exact(dof % D, op.space().node_coordinates(dof / D).data()));
    la::Vector u(op.space().owned_map());
    Teuchos::ParameterList p;
    p.set("type", "direct");
    LinearSolver solver(p);
    StaticSettings settings;
    settings.load_steps = 2;
    settings.newton.relative_tolerance = 1e-12;
    const auto steps = solve_static(op, u, bc, solver, settings);
    out.push_back(errors(op.space(), u));
    if (rank == 0)
      std::printf(
          "  %s P%d level %d: %d dofs, Newton %d+%d, L2 %.3e%s, H1 %.3e%s\n", law_name.c_str(), degree, level,
          static_cast<int>(op.space().num_global_dofs()), steps[0].newton.iterations, steps[1].newton.iterations,
          out.back().l2,
          level ? (" (rate " + std::to_string(std::log2(out[level - 1].l2 / out.back().l2)).substr(0, 4) + ")").c_str()
                : "",
          out.back().h1,
          level ? (" (rate " + std::to_string(std::log2(out[level - 1].h1 / out.back().h1)).substr(0, 4) + ")").c_str()
                : "");
  }
  return out;
}

double rate(const std::vector<Errors>& e, double Errors::*member) {
  const std::size_t n = e.size() - 1;
  return std::log2(e[n - 1].*member / e[n].*member);
}

}  // namespace

// Rates 0.15 below the asymptotic value at most, as in tests/test_convergence_mpi.cpp: the
// coarsest meshes resolve the O(1) wavelength only roughly.
TEST(SolidManufactured, StVenantKirchhoffP1) {
  const auto e = convergence("stvk", 1, 4);
  EXPECT_GT(rate(e, &Errors::l2), 1.85);
  EXPECT_GT(rate(e, &Errors::h1), 0.9);
  EXPECT_LT(rate(e, &Errors::h1), 1.2);
}

TEST(SolidManufactured, StVenantKirchhoffP2) {
  const auto e = convergence("stvk", 2, 4);
  EXPECT_GT(rate(e, &Errors::l2), 2.85);
  EXPECT_GT(rate(e, &Errors::h1), 1.85);
  EXPECT_LT(rate(e, &Errors::h1), 2.3);
}

TEST(SolidManufactured, NeoHookeanP2) {
  const auto e = convergence("neo-hookean", 2, 4);
  EXPECT_GT(rate(e, &Errors::l2), 2.85);
  EXPECT_GT(rate(e, &Errors::h1), 1.85);
}
