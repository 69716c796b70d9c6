#include "solid/solid_operator.hpp"

#include "core/lagrange.hpp"
#include "core/quadrature.hpp"
#include "solid/von_mises.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <type_traits>

namespace fsilab::solid {

namespace {

template <int D, int Degree>
constexpr int nodes_per_cell() {
  return Degree == 1 ? D + 1 : (D == 2 ? 6 : 10);
}

/// Calls f(integral_constant<D>, integral_constant<Degree>) for the run-time dim and degree,
/// so that every kernel below is compiled with fixed-size Eigen types.
template <class F>
void dispatch(int dim, int degree, F&& f) {
  using std::integral_constant;
  if (dim == 2 && degree == 1) f(integral_constant<int, 2>{}, integral_constant<int, 1>{});
  else if (dim == 2 && degree == 2) f(integral_constant<int, 2>{}, integral_constant<int, 2>{});
  else if (dim == 3 && degree == 1) f(integral_constant<int, 3>{}, integral_constant<int, 1>{});
  else if (dim == 3 && degree == 2) f(integral_constant<int, 3>{}, integral_constant<int, 2>{});
  else throw std::invalid_argument("solid: dim must be 2 or 3 and degree 1 or 2");
}

/// P1 has a constant F per cell (one point is exact for any law); for P2, degree 4 is exact
/// for St. Venant–Kirchhoff (P cubic in F, F linear) and ample for the others.
int stiffness_quadrature(int degree) { return degree == 1 ? 1 : 4; }

/// F = I + sum_i u_i (x) Grad N_i.
template <int D, int Nodes, class Values>
Tensor2<D> deformation_gradient(const Eigen::Matrix<double, Nodes, D>& G, const Values& u, const int* nodes) {
  Tensor2<D> F = Tensor2<D>::Identity();
  for (int i = 0; i < Nodes; ++i)
    for (int a = 0; a < D; ++a) F.row(a) += u[nodes[i] * D + a] * G.row(i);
  return F;
}

}  // namespace

SolidOperator::SolidOperator(const Mesh& mesh, int degree, Material material, double density)
    : mesh_(&mesh), space_(mesh, degree, mesh.dim), assembler_(space_), material_(material), density_(density) {
  if (!(density > 0.0)) throw std::invalid_argument("solid: the density must be > 0");
}

void SolidOperator::set_gravity(const std::vector<double>& g) {
  if (static_cast<int>(g.size()) != mesh_->dim)
    throw std::invalid_argument("solid: gravity needs " + std::to_string(mesh_->dim) + " components");
  const double rho = density_;
  body_force_ = [g, rho](const double*, double* b) {
    for (std::size_t k = 0; k < g.size(); ++k) b[k] = rho * g[k];
  };
}

void SolidOperator::add_traction(std::vector<int> markers, TractionFunction t) {
  tractions_.push_back({std::move(markers), std::move(t)});
}

void SolidOperator::set_traction_field(std::vector<int> markers, const la::Vector& traction) {
  traction_field_markers_ = std::move(markers);
  traction_field_ = std::make_unique<la::Vector>(space_.overlap_map());
  space_.to_ghosted(traction, *traction_field_);
}

void SolidOperator::clear_loads() {
  body_force_ = nullptr;
  tractions_.clear();
  traction_field_markers_.clear();
  traction_field_.reset();
}

Teuchos::RCP<la::Vector> SolidOperator::internal_force(const la::Vector& u) const {
  la::Vector ug(space_.overlap_map());
  space_.to_ghosted(u, ug);
  auto uv = ug.getData(0);
  auto b = assembler_.new_rhs();
  dispatch(mesh_->dim, space_.degree(), [&](auto Dc, auto Pc) {
    constexpr int D = decltype(Dc)::value, Nodes = nodes_per_cell<D, decltype(Pc)::value>();
    const ReferenceTabulation tab(D, Pc, stiffness_quadrature(Pc));
    std::visit(
        [&](const auto& law) {
          assembler_.add_cells<Nodes * D>(*b, [&](int c, ElementVector<Nodes * D>& be) {
            const auto map = cell_map<D>(*mesh_, c);
            const int* nodes = space_.cell_nodes(c);
            for (int q = 0; q < tab.rule->size(); ++q) {
              const auto G = physical_gradients<D, Nodes>(tab, q, map.J_inv_T);
              const Tensor2<D> P = law.template stress<D>(deformation_gradient<D, Nodes>(G, uv, nodes));
              const double w = tab.rule->weights[q] * std::abs(map.det);
              const Eigen::Matrix<double, Nodes, D> PG = w * G * P.transpose();  // (i, a) = P_aJ G_iJ
              for (int i = 0; i < Nodes; ++i)
                for (int a = 0; a < D; ++a) be[i * D + a] += PG(i, a);
            }
          });
        },
        material_);
  });
  return Assembler::finish(*b);
}

Teuchos::RCP<la::FECrsMatrix> SolidOperator::tangent(const la::Vector& u, double stiffness_factor,
                                                     double mass_factor) const {
  la::Vector ug(space_.overlap_map());
  space_.to_ghosted(u, ug);
  auto uv = ug.getData(0);
  auto A = assembler_.new_matrix();
  dispatch(mesh_->dim, space_.degree(), [&](auto Dc, auto Pc) {
    constexpr int D = decltype(Dc)::value, Degree = decltype(Pc)::value;
    constexpr int Nodes = nodes_per_cell<D, Degree>(), N = Nodes * D;
    const ReferenceTabulation tab(D, Degree, stiffness_quadrature(Degree));
    const ReferenceTabulation mass_tab(D, Degree, 2 * Degree);
    std::visit(
        [&](const auto& law) {
          assembler_.add_cells<N>(*A, [&](int c, ElementMatrix<N>& Ae) {
            const auto map = cell_map<D>(*mesh_, c);
            const int* nodes = space_.cell_nodes(c);
            if (stiffness_factor != 0.0)
              for (int q = 0; q < tab.rule->size(); ++q) {
                const auto G = physical_gradients<D, Nodes>(tab, q, map.J_inv_T);
                const Tangent<D> Aq = law.template tangent<D>(deformation_gradient<D, Nodes>(G, uv, nodes));
                const double w = stiffness_factor * tab.rule->weights[q] * std::abs(map.det);
                // B(bL, j b') = dF_bL / du_(j,b') = delta_bb' G_jL: then K = B^T A B, done densely
                // because N <= 30 makes the sparsity of B not worth exploiting.
                Eigen::Matrix<double, D * D, N> B = Eigen::Matrix<double, D * D, N>::Zero();
                for (int j = 0; j < Nodes; ++j)
                  for (int b = 0; b < D; ++b)
                    for (int L = 0; L < D; ++L) B(flat<D>(b, L), j * D + b) = G(j, L);
                Ae.noalias() += w * (B.transpose() * (Aq * B));
              }
            if (mass_factor != 0.0)
              for (int q = 0; q < mass_tab.rule->size(); ++q) {
                const double w = mass_factor * density_ * mass_tab.rule->weights[q] * std::abs(map.det);
                for (int i = 0; i < Nodes; ++i)
                  for (int j = 0; j < Nodes; ++j) {
                    const double m = w * mass_tab.value(q, i) * mass_tab.value(q, j);
                    for (int a = 0; a < D; ++a) Ae(i * D + a, j * D + a) += m;
                  }
              }
          });
        },
        material_);
  });
  Assembler::finish(*A);
  return A;
}

Teuchos::RCP<la::FECrsMatrix> SolidOperator::mass() const {
  la::Vector zero(space_.owned_map());
  return tangent(zero, 0.0, 1.0);
}

Teuchos::RCP<la::Vector> SolidOperator::external_force() const {
  auto b = assembler_.new_rhs();
  if (body_force_) add_body_force(*b);
  if (!tractions_.empty() || traction_field_) add_tractions(*b);
  return Assembler::finish(*b);
}

void SolidOperator::add_body_force(la::FEMultiVector& b) const {
  const int d = mesh_->dim, degree = space_.degree();
  dispatch(d, degree, [&](auto Dc, auto Pc) {
    constexpr int D = decltype(Dc)::value, Degree = decltype(Pc)::value;
    constexpr int Nodes = nodes_per_cell<D, Degree>();
    const ReferenceTabulation tab(D, Degree, 2 * Degree + 2);
    assembler_.add_cells<Nodes * D>(b, [&](int c, ElementVector<Nodes * D>& be) {
      const auto map = cell_map<D>(*mesh_, c);
      for (int q = 0; q < tab.rule->size(); ++q) {
        const auto X = map.map(tab.rule->points[q]);
        double f[3] = {0, 0, 0};
        body_force_(X.data(), f);
        const double w = tab.rule->weights[q] * std::abs(map.det);
        for (int i = 0; i < Nodes; ++i)
          for (int a = 0; a < D; ++a) be[i * D + a] += w * f[a] * tab.value(q, i);
      }
    });
  });
}

// Facet terms: each facet quadrature point is mapped to the reference coordinates of the
// cell it belongs to, and the cell's whole basis is used (the nodes off the facet vanish
// there), which avoids a separate facet numbering of the nodes.
void SolidOperator::add_tractions(la::FEMultiVector& b) const {
  const int d = mesh_->dim, degree = space_.degree();
  auto bv = b.getDataNonConst(0);
  const int npc = space_.nodes_per_cell();
  std::vector<double> gauss, gauss_w, phi(npc);
  std::vector<std::array<double, 3>> points;  // barycentric coordinates on the facet
  std::vector<double> weights;
  if (d == 2) {
    gauss_legendre_01(degree + 2, gauss, gauss_w);
    for (std::size_t q = 0; q < gauss.size(); ++q) {
      points.push_back({1.0 - gauss[q], gauss[q], 0.0});
      weights.push_back(gauss_w[q]);
    }
  } else {
    const auto& rule = simplex_quadrature(2, 2 * degree + 2);
    for (int q = 0; q < rule.size(); ++q) {
      points.push_back({1.0 - rule.points[q][0] - rule.points[q][1], rule.points[q][0], rule.points[q][1]});
      weights.push_back(2.0 * rule.weights[q]);
    }
  }
  auto traction_values = traction_field_ ? traction_field_->getData(0) : Teuchos::ArrayRCP<const double>();
  const auto has = [](const std::vector<int>& markers, int m) {
    return std::find(markers.begin(), markers.end(), m) != markers.end();
  };
  for (int f = 0; f < mesh_->num_facets(); ++f) {
    const int marker = mesh_->facet_marker[f];
    const bool field_here = traction_field_ && has(traction_field_markers_, marker);
    bool function_here = false;
    for (const auto& t : tractions_) function_here = function_here || has(t.markers, marker);
    if (!field_here && !function_here) continue;
    const int c = mesh_->facet_cell[f];
    const int* cv = mesh_->cell_vertices(c);
    const int* fv = &mesh_->facets[static_cast<std::size_t>(f) * d];
    const double measure = mesh_->facet_measure(f);
    const int* nodes = space_.cell_nodes(c);
    const int* dofs = assembler_.cell_dofs(c);
    for (std::size_t q = 0; q < points.size(); ++q) {
      double X[3] = {0, 0, 0}, lambda[4] = {0, 0, 0, 0};
      for (int i = 0; i < d; ++i) {
        for (int k = 0; k < d; ++k) X[k] += points[q][i] * mesh_->vertex(fv[i])[k];
        for (int k = 0; k <= d; ++k)
          if (cv[k] == fv[i]) lambda[k] = points[q][i];
      }
      lagrange_basis(d, degree, {lambda[1], lambda[2], d == 3 ? lambda[3] : 0.0}, phi.data(), nullptr);
      double t[3] = {0, 0, 0};
      for (const auto& term : tractions_)
        if (has(term.markers, marker)) {
          double ti[3] = {0, 0, 0};
          term.function(X, ti);
          for (int k = 0; k < d; ++k) t[k] += ti[k];
        }
      if (field_here)
        for (int i = 0; i < npc; ++i)
          for (int k = 0; k < d; ++k) t[k] += phi[i] * traction_values[nodes[i] * d + k];
      const double w = weights[q] * measure;
      for (int i = 0; i < npc; ++i)
        for (int k = 0; k < d; ++k) bv[dofs[i * d + k]] += w * t[k] * phi[i];
    }
  }
}

double SolidOperator::strain_energy(const la::Vector& u) const {
  la::Vector ug(space_.overlap_map());
  space_.to_ghosted(u, ug);
  auto uv = ug.getData(0);
  double local = 0.0;
  dispatch(mesh_->dim, space_.degree(), [&](auto Dc, auto Pc) {
    constexpr int D = decltype(Dc)::value, Degree = decltype(Pc)::value;
    constexpr int Nodes = nodes_per_cell<D, Degree>();
    // W is quartic in F for St. Venant–Kirchhoff: degree 4(p-1) integrates it exactly.
    const ReferenceTabulation tab(D, Degree, 4 * (Degree - 1));
    std::visit(
        [&](const auto& law) {
          for (int c = 0; c < mesh_->num_cells(); ++c) {
            const auto map = cell_map<D>(*mesh_, c);
            for (int q = 0; q < tab.rule->size(); ++q) {
              const auto G = physical_gradients<D, Nodes>(tab, q, map.J_inv_T);
              local += tab.rule->weights[q] * std::abs(map.det) *
                       law.template energy<D>(deformation_gradient<D, Nodes>(G, uv, space_.cell_nodes(c)));
            }
          }
        },
        material_);
  });
  double global = 0.0;
  MPI_Allreduce(&local, &global, 1, MPI_DOUBLE, MPI_SUM, mesh_->comm);
  return global;
}

double SolidOperator::min_jacobian(const la::Vector& u) const {
  la::Vector ug(space_.overlap_map());
  space_.to_ghosted(u, ug);
  auto uv = ug.getData(0);
  double local = std::numeric_limits<double>::max();
  dispatch(mesh_->dim, space_.degree(), [&](auto Dc, auto Pc) {
    constexpr int D = decltype(Dc)::value, Degree = decltype(Pc)::value;
    constexpr int Nodes = nodes_per_cell<D, Degree>();
    const ReferenceTabulation tab(D, Degree, stiffness_quadrature(Degree));
    for (int c = 0; c < mesh_->num_cells(); ++c) {
      const auto map = cell_map<D>(*mesh_, c);
      for (int q = 0; q < tab.rule->size(); ++q) {
        const auto G = physical_gradients<D, Nodes>(tab, q, map.J_inv_T);
        local = std::min(local, deformation_gradient<D, Nodes>(G, uv, space_.cell_nodes(c)).determinant());
      }
    }
  });
  double global = 0.0;
  MPI_Allreduce(&local, &global, 1, MPI_DOUBLE, MPI_MIN, mesh_->comm);
  return global;
}

std::vector<double> SolidOperator::cell_von_mises(const la::Vector& u) const {
  la::Vector ug(space_.overlap_map());
  space_.to_ghosted(u, ug);
  auto uv = ug.getData(0);
  std::vector<double> tau(static_cast<std::size_t>(mesh_->num_cells()), 0.0);
  dispatch(mesh_->dim, space_.degree(), [&](auto Dc, auto Pc) {
    constexpr int D = decltype(Dc)::value, Degree = decltype(Pc)::value;
    constexpr int Nodes = nodes_per_cell<D, Degree>();
    const ReferenceTabulation tab(D, Degree, stiffness_quadrature(Degree));
    std::visit(
        [&](const auto& law) {
          for (int c = 0; c < mesh_->num_cells(); ++c) {
            const auto map = cell_map<D>(*mesh_, c);
            for (int q = 0; q < tab.rule->size(); ++q) {
              const auto G = physical_gradients<D, Nodes>(tab, q, map.J_inv_T);
              Tensor2<3> F = Tensor2<3>::Identity();
              F.topLeftCorner<D, D>() = deformation_gradient<D, Nodes>(G, uv, space_.cell_nodes(c));
              const Tensor2<3> sigma = law.template stress<3>(F) * F.transpose() / F.determinant();
              tau[static_cast<std::size_t>(c)] = std::max(tau[static_cast<std::size_t>(c)], von_mises_stress(sigma));
            }
          }
        },
        material_);
  });
  return tau;
}

}  // namespace fsilab::solid
