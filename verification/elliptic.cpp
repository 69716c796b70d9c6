#include "verification/elliptic.hpp"

#include "core/assembler.hpp"
#include "core/lagrange.hpp"
#include "core/stopwatch.hpp"
#include "verification/manufactured.hpp"

#include <chrono>
#include <cmath>
#include <stdexcept>

namespace fsilab::verification {

namespace {

using Clock = SteadyClock;

template <int D, int Degree>
void assemble_and_solve(const Mesh& mesh, const EllipticSettings& s, EllipticResult& result) {
  constexpr int Nodes = Degree == 1 ? D + 1 : (D == 2 ? 6 : 10);
  const bool elasticity = s.problem == EllipticProblem::linear_elasticity;
  const int components = elasticity ? D : 1;
  result.space = std::make_unique<FunctionSpace>(mesh, Degree, components);
  const FunctionSpace& V = *result.space;
  const TrigProduct exact(D, components);
  const double mu = s.youngs_modulus / (2.0 * (1.0 + s.poisson_ratio));
  const double lambda = s.youngs_modulus * s.poisson_ratio / ((1.0 + s.poisson_ratio) * (1.0 - 2.0 * s.poisson_ratio));

  const auto t0 = Clock::now();
  Assembler assembler(V);
  auto A = assembler.new_matrix();
  auto b_assembly = assembler.new_rhs();
  const ReferenceTabulation stiffness_tab(D, Degree, 2 * (Degree - 1));
  const ReferenceTabulation load_tab(D, Degree, 2 * Degree + 2);

  if (!elasticity) {
    assembler.add_cells<Nodes>(*A, [&](int c, ElementMatrix<Nodes>& Ae) {
      const auto map = cell_map<D>(mesh, c);
      for (int q = 0; q < stiffness_tab.rule->size(); ++q) {
        const auto G = physical_gradients<D, Nodes>(stiffness_tab, q, map.J_inv_T);
        Ae.noalias() += (stiffness_tab.rule->weights[q] * std::abs(map.det)) * G * G.transpose();
      }
    });
  } else {
    constexpr int N = Nodes * D;
    assembler.add_cells<N>(*A, [&](int c, ElementMatrix<N>& Ae) {
      const auto map = cell_map<D>(mesh, c);
      for (int q = 0; q < stiffness_tab.rule->size(); ++q) {
        const auto G = physical_gradients<D, Nodes>(stiffness_tab, q, map.J_inv_T);
        const double w = stiffness_tab.rule->weights[q] * std::abs(map.det);
        const Eigen::Matrix<double, Nodes, Nodes> GG = G * G.transpose();
        for (int i = 0; i < Nodes; ++i)
          for (int j = 0; j < Nodes; ++j)
            for (int a = 0; a < D; ++a)
              for (int bb = 0; bb < D; ++bb)
                Ae(i * D + a, j * D + bb) +=
                    w * (mu * ((a == bb ? GG(i, j) : 0.0) + G(i, bb) * G(j, a)) + lambda * G(i, a) * G(j, bb));
      }
    });
  }
  auto add_load = [&](auto& be, int c) {
    const auto map = cell_map<D>(mesh, c);
    for (int q = 0; q < load_tab.rule->size(); ++q) {
      const auto x = map.map(load_tab.rule->points[q]);
      const double w = load_tab.rule->weights[q] * std::abs(map.det);
      for (int k = 0; k < components; ++k) {
        const double f = elasticity ? exact.elasticity_source(k, x.data(), mu, lambda) : exact.poisson_source(x.data());
        for (int i = 0; i < Nodes; ++i) be[i * components + k] += w * f * load_tab.value(q, i);
      }
    }
  };
  if (elasticity)
    assembler.add_cells<Nodes * D>(*b_assembly, [&](int c, ElementVector<Nodes * D>& be) { add_load(be, c); });
  else assembler.add_cells<Nodes>(*b_assembly, [&](int c, ElementVector<Nodes>& be) { add_load(be, c); });
  Assembler::finish(*A);
  auto b = Assembler::finish(*b_assembly);

  // u = exact on every marked boundary facet.
  std::vector<int> markers;
  for (const auto& [name, tag] : mesh.names.facet_groups) markers.push_back(tag);
  DirichletBC bc;
  bc.dofs = assembler.boundary_dofs(markers);
  for (int dof : bc.dofs) {
    const auto x = V.node_coordinates(dof / components);
    bc.values.push_back(exact.value(dof % components, x.data()));
  }
  Assembler::apply_dirichlet(*A, *b, bc);
  result.assembly_seconds = seconds_since(t0);

  result.solution = Teuchos::rcp(new la::Vector(V.owned_map()));
  LinearSolver solver(s.solver);
  result.solver_description = solver.description();
  solver.set_operator(A);
  result.solve = solver.solve(*b, *result.solution);
}

template <int D, int Degree>
void errors_impl(const FunctionSpace& V, const la::Vector& u, double& l2, double& h1, double& l2n, double& h1n) {
  constexpr int Nodes = Degree == 1 ? D + 1 : (D == 2 ? 6 : 10);
  const Mesh& mesh = V.mesh();
  const int components = V.components();
  const TrigProduct exact(D, components);
  la::Vector ghosted(V.overlap_map());
  ghosted.doImport(u, la::Import(V.owned_map(), V.overlap_map()), Tpetra::INSERT);
  auto values = ghosted.getData(0);
  const ReferenceTabulation tab(D, Degree, 2 * Degree + 2);
  double local[4] = {0, 0, 0, 0};
  for (int c = 0; c < mesh.num_cells(); ++c) {
    const auto map = cell_map<D>(mesh, c);
    const int* nodes = V.cell_nodes(c);
    for (int q = 0; q < tab.rule->size(); ++q) {
      const auto x = map.map(tab.rule->points[q]);
      const double w = tab.rule->weights[q] * std::abs(map.det);
      const auto G = physical_gradients<D, Nodes>(tab, q, map.J_inv_T);
      for (int k = 0; k < components; ++k) {
        double uh = 0.0;
        Eigen::Matrix<double, D, 1> grad_uh = Eigen::Matrix<double, D, 1>::Zero();
        for (int i = 0; i < Nodes; ++i) {
          const double ui = values[nodes[i] * components + k];
          uh += ui * tab.value(q, i);
          grad_uh += ui * G.row(i).transpose();
        }
        double g[3];
        exact.gradient(k, x.data(), g);
        const double ue = exact.value(k, x.data());
        local[0] += w * (uh - ue) * (uh - ue);
        local[2] += w * ue * ue;
        for (int j = 0; j < D; ++j) {
          local[1] += w * (grad_uh[j] - g[j]) * (grad_uh[j] - g[j]);
          local[3] += w * g[j] * g[j];
        }
      }
    }
  }
  double global[4];
  MPI_Allreduce(local, global, 4, MPI_DOUBLE, MPI_SUM, mesh.comm);
  l2 = std::sqrt(global[0]);
  h1 = std::sqrt(global[1]);
  l2n = std::sqrt(global[2]);
  h1n = std::sqrt(global[3]);
}

}  // namespace

EllipticResult solve_manufactured(const Mesh& mesh, const EllipticSettings& s) {
  if (s.degree != 1 && s.degree != 2) throw std::invalid_argument("fem.degree must be 1 or 2");
  if (!(s.poisson_ratio >= 0.0 && s.poisson_ratio < 0.5)) throw std::invalid_argument("nu must be in [0, 0.5)");
  EllipticResult r;
  if (mesh.dim == 2 && s.degree == 1) assemble_and_solve<2, 1>(mesh, s, r);
  else if (mesh.dim == 2) assemble_and_solve<2, 2>(mesh, s, r);
  else if (s.degree == 1) assemble_and_solve<3, 1>(mesh, s, r);
  else assemble_and_solve<3, 2>(mesh, s, r);
  manufactured_errors(*r.space, *r.solution, r.l2_error, r.h1_error, r.l2_norm, r.h1_norm);
  return r;
}

void manufactured_errors(const FunctionSpace& V, const la::Vector& u, double& l2, double& h1, double& l2n,
                         double& h1n) {
  const int d = V.mesh().dim, p = V.degree();
  if (d == 2 && p == 1) errors_impl<2, 1>(V, u, l2, h1, l2n, h1n);
  else if (d == 2) errors_impl<2, 2>(V, u, l2, h1, l2n, h1n);
  else if (p == 1) errors_impl<3, 1>(V, u, l2, h1, l2n, h1n);
  else errors_impl<3, 2>(V, u, l2, h1, l2n, h1n);
}

}  // namespace fsilab::verification
