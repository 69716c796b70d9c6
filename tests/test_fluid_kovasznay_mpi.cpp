// Spatial convergence of the P1-P1 GLS Navier-Stokes discretization on Kovasznay's exact
// steady solution (Re = 40) on [-0.5, 1] x [-0.5, 1.5], on 1 and 2 ranks: the errors on three
// nested meshes (h, h/2, h/4) must fall at the rates of the theory for P1 with a residual-
// based stabilization with the viscous limit in delta1: velocity L2 ~ h^2, velocity H1 ~ h,
// pressure L2 ~ h (often h^1.5 observed). Newton and Picard must reach the same solution.
#include "core/gmsh_io.hpp"
#include "core/lagrange.hpp"
#include "core/partition.hpp"
#include "fluid/navier_stokes.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

using namespace fsilab;
using namespace fsilab::fluid;

namespace {

constexpr double kRe = 40.0;
constexpr int kLevels = 3;
const double kLambda = kRe / 2 - std::sqrt(kRe * kRe / 4 + 4 * M_PI * M_PI);

// Exact (u, v, p); p has an arbitrary constant, fixed by the pinned point.
std::array<double, 3> exact(const double* x) {
  const double e = std::exp(kLambda * x[0]);
  return {1 - e * std::cos(2 * M_PI * x[1]), kLambda / (2 * M_PI) * e * std::sin(2 * M_PI * x[1]),
          -0.5 * std::exp(2 * kLambda * x[0])};
}
std::array<double, 4> exact_gradient_u(const double* x) {  // du/dx du/dy dv/dx dv/dy
  const double e = std::exp(kLambda * x[0]), c = std::cos(2 * M_PI * x[1]), s = std::sin(2 * M_PI * x[1]);
  return {-kLambda * e * c, 2 * M_PI * e * s, kLambda * kLambda / (2 * M_PI) * e * s, kLambda * e * c};
}

struct Errors {
  double u_l2, u_h1, p_l2;
};

// Relative errors; the pressure compared with the means of both removed.
Errors errors(const NavierStokes& ns) {
  const FunctionSpace& V = ns.space();
  const Mesh& mesh = ns.mesh();
  la::Vector g(V.overlap_map());
  V.to_ghosted(ns.solution(), g);
  auto val = g.getData(0);
  const ReferenceTabulation tab(2, 1, 6);
  // Pass 1: pressure means; pass 2: errors.
  double sums[8] = {0, 0, 0, 0, 0, 0, 0, 0}, global[8];
  for (int pass = 0; pass < 2; ++pass) {
    double ph_mean = 0, pe_mean = 0;
    if (pass == 1) ph_mean = global[0] / global[2], pe_mean = global[1] / global[2];
    std::fill(sums, sums + 8, 0.0);
    for (int c = 0; c < mesh.num_cells(); ++c) {
      const int* v = mesh.cell_vertices(c);
      const int* nodes = V.cell_nodes(c);
      const AffineMap<2> map([&](int i) { return mesh.vertex(v[i]); });
      const auto G = p1_gradients<2>(map.J_inv_T);
      double gu[4] = {0, 0, 0, 0};
      for (int i = 0; i < 3; ++i)
        for (int a = 0; a < 2; ++a)
          for (int b = 0; b < 2; ++b) gu[a * 2 + b] += val[nodes[i] * 3 + a] * G(i, b);
      for (int q = 0; q < tab.rule->size(); ++q) {
        const auto x = map.map(tab.rule->points[q]);
        const double w = tab.rule->weights[q] * std::abs(map.det);
        double uh[3] = {0, 0, 0};
        for (int i = 0; i < 3; ++i)
          for (int a = 0; a < 3; ++a) uh[a] += tab.value(q, i) * val[nodes[i] * 3 + a];
        const auto ue = exact(x.data());
        if (pass == 0) {
          sums[0] += w * uh[2], sums[1] += w * ue[2], sums[2] += w;
          continue;
        }
        const auto ge = exact_gradient_u(x.data());
        for (int a = 0; a < 2; ++a) sums[0] += w * (uh[a] - ue[a]) * (uh[a] - ue[a]), sums[1] += w * ue[a] * ue[a];
        for (int k = 0; k < 4; ++k) sums[2] += w * (gu[k] - ge[k]) * (gu[k] - ge[k]), sums[3] += w * ge[k] * ge[k];
        const double dp = (uh[2] - ph_mean) - (ue[2] - pe_mean);
        sums[4] += w * dp * dp, sums[5] += w * (ue[2] - pe_mean) * (ue[2] - pe_mean);
      }
    }
    MPI_Allreduce(sums, global, 8, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
  }
  return {std::sqrt(global[0] / global[1]), std::sqrt(global[2] / global[3]), std::sqrt(global[4] / global[5])};
}

std::unique_ptr<NavierStokes> solve(Mesh& mesh, bool newton) {
  FluidParameters p;
  p.rho = 1.0;
  p.mu = 1.0 / kRe;
  p.steady = true;
  p.steady_k = 1e6;                // no time scale: delta1 from convection and viscosity
  p.stabilization.kappa_nu = 4.0;  // the viscous limit (fluid_parameters.hpp: why)
  p.nonlinear.newton = newton;
  p.nonlinear.tolerance = 1e-9;  // far below the discretization errors (1e-3)
  p.nonlinear.max_iterations = 60;
  Teuchos::ParameterList solver;
  solver.set("type", "direct");
  auto ns = std::make_unique<NavierStokes>(mesh, p, solver);
  std::vector<int> all;
  for (const auto& [name, tag] : mesh.names.facet_groups) all.push_back(tag);
  ns->add_velocity_condition({all, [](const std::array<double, 3>& x, double) { return exact(x.data()); }});
  const std::array<double, 3> corner = {1.0, 1.5, 0.0};
  ns->pin_pressure(corner, exact(corner.data())[2]);
  const StepResult r = ns->solve_steady();
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  if (rank == 0)
    std::printf("  %s: %d iterations, assembly %.2f s, solve %.2f s\n", newton ? "newton" : "picard", r.iterations,
                r.assembly_seconds, r.solve_seconds);
  return ns;
}

Mesh kovasznay_mesh(double h, int level) {
  GlobalMesh global;
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  if (rank == 0) global = unit_box_mesh(2, h, level, {-0.5, -0.5, 0}, {1.0, 1.5, 0});
  return distribute(global, MPI_COMM_WORLD);
}

}  // namespace

TEST(FluidKovasznay, ConvergesAtTheP1Rates) {
  std::vector<Errors> e;
  for (int level = 0; level < kLevels; ++level) {
    Mesh mesh = kovasznay_mesh(0.1, level);
    e.push_back(errors(*solve(mesh, true)));
  }
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  auto rate = [&](double Errors::*f, int l) { return std::log2(e[l - 1].*f / e[l].*f); };
  if (rank == 0)
    for (int l = 0; l < kLevels; ++l)
      std::printf("  h/%d: u L2 %.3e  u H1 %.3e  p L2 %.3e%s\n", 1 << l, e[l].u_l2, e[l].u_h1, e[l].p_l2,
                  l == 0 ? ""
                         : ("  rates " + std::to_string(rate(&Errors::u_l2, l)) + " " +
                            std::to_string(rate(&Errors::u_h1, l)) + " " + std::to_string(rate(&Errors::p_l2, l)))
                               .c_str());
  // Finest pair (h/2, h/4). Measured: u L2 1.72 then 1.77, rising to 1.89 on h/8 (too slow
  // for a test): still pre-asymptotic towards 2, hence 1.7; H1 1.03 (asymptotic 1); p L2 1.65
  // (theory 1, superconvergent here). The paper's delta1 (kappa_nu = 0) gives about 0.6 in
  // velocity L2 on the same meshes, which these bounds reject.
  EXPECT_GT(rate(&Errors::u_l2, kLevels - 1), 1.7);
  EXPECT_GT(rate(&Errors::u_h1, kLevels - 1), 0.95);
  EXPECT_GT(rate(&Errors::p_l2, kLevels - 1), 1.4);
  EXPECT_LT(e[kLevels - 1].u_l2, 4e-3);  // measured 3.72e-3
}

TEST(FluidKovasznay, NewtonAndPicardAgree) {
  Mesh mesh = kovasznay_mesh(0.1, 0);
  auto a = solve(mesh, true);
  auto b = solve(mesh, false);
  la::Vector d(a->solution(), Teuchos::Copy);
  d.update(-1.0, b->solution(), 1.0);
  EXPECT_LT(d.normInf(), 1e-7 * a->solution().normInf());
}
