// The discrete solid against cases whose answer is known exactly, on 1 and 2 ranks:
//  * the patch test: a homogeneous deformation u = (F0 - I) X imposed on the boundary of an
//    unstructured mesh is reproduced at every node (any law, P1 and P2, 2D and 3D), and with
//    tractions P(F0) N on part of the boundary instead of displacements (this checks the
//    facet integrals and the per-component clamping);
//  * the assembled tangent K(u) against a central difference of the assembled internal force,
//    the consistency that Newton's quadratic convergence depends on.
#include "core/gmsh_io.hpp"
#include "core/partition.hpp"
#include "solid/static_solver.hpp"

#include <Teuchos_ParameterList.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

using namespace fsilab;
using namespace fsilab::solid;

namespace {

constexpr double mu = 1.0, lambda = 1.5;

Mesh box_mesh(int dim, double h) {
  GlobalMesh global;
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  if (rank == 0) global = unit_box_mesh(dim, h, 0);
  return distribute(global, MPI_COMM_WORLD);
}

LinearSolver direct_solver() {
  Teuchos::ParameterList p;
  p.set("type", "direct");
  return LinearSolver(p);
}

std::vector<int> all_markers(const Mesh& mesh) {
  std::vector<int> markers;
  for (const auto& [name, tag] : mesh.names.facet_groups) markers.push_back(tag);
  return markers;
}

template <int D>
Tensor2<D> sample_F0() {
  Tensor2<D> F0 = Tensor2<D>::Identity();
  F0(0, 0) = 1.2;
  F0(0, 1) = 0.1;
  F0(1, 0) = -0.05;
  F0(1, 1) = 0.9;
  if (D == 3) {
    F0(D - 1, D - 1) = 1.05;
    F0(0, D - 1) = 0.07;
  }
  return F0;
}

/// Largest nodal error |u_h - (F0 - I) X| over all nodes (collective).
template <int D>
double affine_error(const FunctionSpace& V, const la::Vector& u, const Tensor2<D>& F0) {
  auto uv = u.getData(0);
  double local = 0.0;
  for (int n = 0; n < V.num_owned_nodes(); ++n) {
    const auto X = V.node_coordinates(n);
    for (int a = 0; a < D; ++a) {
      double exact = 0.0;
      for (int J = 0; J < D; ++J) exact += (F0(a, J) - (a == J)) * X[J];
      local = std::max(local, std::abs(uv[n * D + a] - exact));
    }
  }
  double global = 0.0;
  MPI_Allreduce(&local, &global, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
  return global;
}

template <int D>
void displacement_patch(const std::string& law, int degree) {
  SCOPED_TRACE(law + " P" + std::to_string(degree) + " " + std::to_string(D) + "D");
  const Mesh mesh = box_mesh(D, D == 2 ? 0.3 : 0.5);
  SolidOperator op(mesh, degree, make_material(law, mu, lambda), 1.0);
  const Tensor2<D> F0 = sample_F0<D>();
  DirichletBC bc;
  bc.dofs = op.boundary_dofs(all_markers(mesh));
  for (int dof : bc.dofs) {
    const auto X = op.space().node_coordinates(dof / D);
    double value = 0.0;
    for (int J = 0; J < D; ++J) value += (F0(dof % D, J) - (dof % D == J)) * X[J];
    bc.values.push_back(value);
  }
  la::Vector u(op.space().owned_map());
  LinearSolver solver = direct_solver();
  StaticSettings settings;
  settings.load_steps = 2;
  settings.newton.relative_tolerance = 1e-12;
  const auto steps = solve_static(op, u, bc, solver, settings);
  EXPECT_LT(affine_error<D>(op.space(), u, F0), 1e-10);
  EXPECT_LE(steps.back().newton.iterations, 6);  // quadratic convergence
}

/// Uniaxial-type patch: u_x = 0 on the left, u_y = 0 on the bottom (u_z = 0 on the front in
/// 3D), the traction P(F0) N on the remaining faces, F0 diagonal.
/// With `as_field`, the traction on the first face comes as a nodal field (the coupling's
/// path, SolidOperator::set_traction_field) instead of a function.
template <int D>
void traction_patch(const std::string& law, int degree, bool as_field = false) {
  SCOPED_TRACE("traction " + law + " P" + std::to_string(degree) + " " + std::to_string(D) + "D");
  const Mesh mesh = box_mesh(D, D == 2 ? 0.3 : 0.5);
  const Material material = make_material(law, mu, lambda);
  SolidOperator op(mesh, degree, material, 1.0);
  Tensor2<D> F0 = Tensor2<D>::Identity();
  F0(0, 0) = 1.15;
  F0(1, 1) = 0.92;
  if (D == 3) F0(2, 2) = 1.04;
  const Tensor2<D> P = std::visit([&](const auto& m) { return m.template stress<D>(F0); }, material);
  const char* positive[3] = {"right", "top", "back"};
  const char* negative[3] = {"left", "bottom", "front"};
  DirichletBC bc;
  for (int k = 0; k < D; ++k) {
    const int tag = mesh.names.facet_tag(positive[k]);
    if (as_field && k == 0) {
      la::Vector field(op.space().owned_map());
      op.space().interpolate(field, [&](const std::array<double, 3>&, int a) { return P(a, 0); });
      op.set_traction_field({tag}, field);
    } else {
      op.add_traction({tag}, [P, k](const double*, double* t) {
        for (int a = 0; a < D; ++a) t[a] = P(a, k);  // P N with N = e_k
      });
    }
    const auto dofs = op.boundary_dofs({mesh.names.facet_tag(negative[k])}, k);
    bc.dofs.insert(bc.dofs.end(), dofs.begin(), dofs.end());
  }
  bc.values.assign(bc.dofs.size(), 0.0);
  la::Vector u(op.space().owned_map());
  LinearSolver solver = direct_solver();
  StaticSettings settings;
  settings.load_steps = 2;
  settings.newton.relative_tolerance = 1e-12;
  solve_static(op, u, bc, solver, settings);
  EXPECT_LT(affine_error<D>(op.space(), u, F0), 1e-10);
}

}  // namespace

TEST(SolidPatch, DisplacementIn2D) {
  for (const char* law : {"stvk", "neo-hookean", "incompressible-neo-hookean"})
    for (int degree : {1, 2}) displacement_patch<2>(law, degree);
}

TEST(SolidPatch, DisplacementIn3D) {
  for (const char* law : {"stvk", "neo-hookean"})
    for (int degree : {1, 2}) displacement_patch<3>(law, degree);
}

TEST(SolidPatch, TractionIn2D) {
  for (const char* law : {"stvk", "neo-hookean", "incompressible-neo-hookean"})
    for (int degree : {1, 2}) traction_patch<2>(law, degree);
}

TEST(SolidPatch, TractionIn3D) { traction_patch<3>("stvk", 2); }

TEST(SolidPatch, TractionAsNodalField) {
  traction_patch<2>("stvk", 1, true);
  traction_patch<2>("neo-hookean", 2, true);
}

TEST(SolidOperator, TangentIsDerivativeOfInternalForce) {
  for (int degree : {1, 2})
    for (const char* law : {"stvk", "neo-hookean", "incompressible-neo-hookean"}) {
      SCOPED_TRACE(std::string(law) + " P" + std::to_string(degree));
      const Mesh mesh = box_mesh(2, 0.3);
      SolidOperator op(mesh, degree, make_material(law, mu, lambda), 1.0);
      la::Vector u(op.space().owned_map()), du(op.space().owned_map());
      op.space().interpolate(u, [](const std::array<double, 3>& X, int k) {
        return 0.1 * std::sin(2.0 * X[0] + k) * std::cos(1.5 * X[1]);
      });
      op.space().interpolate(du, [](const std::array<double, 3>& X, int k) { return std::cos(3.0 * X[0] - k) * X[1]; });
      la::Vector Kdu(op.space().owned_map());
      op.tangent(u)->apply(du, Kdu);
      std::vector<double> errors;
      for (double eps : {2e-4, 1e-4}) {
        la::Vector up(u, Teuchos::Copy), um(u, Teuchos::Copy);
        up.update(eps, du, 1.0);
        um.update(-eps, du, 1.0);
        auto fd = op.internal_force(up);
        fd->update(-1.0, *op.internal_force(um), 1.0);
        fd->scale(1.0 / (2 * eps));
        fd->update(-1.0, Kdu, 1.0);
        errors.push_back(fd->normInf() / Kdu.normInf());
      }
      std::printf("  %s P%d: |K du - FD| / |K du| = %.2e, %.2e (order %.2f)\n", law, degree, errors[0], errors[1],
                  std::log2(errors[0] / errors[1]));
      EXPECT_LT(errors[1], 1e-6);
      EXPECT_NEAR(std::log2(errors[0] / errors[1]), 2.0, 0.3);
    }
}
