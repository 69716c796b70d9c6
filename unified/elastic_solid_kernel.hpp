#pragma once
/// The elastic solid phase's cell: the solid's momentum balance on the reference cell with the
/// stress state of solid_state.hpp (solid_cell.hpp), the stress of a law at F or of the rate
/// form (7) (rate_form_cell.hpp), and with an incompressible solid the continuum's pressure
/// and its constraint (solid_pressure.hpp).

#include "core/lagrange.hpp"
#include "unified/elastic_solid_parameters.hpp"
#include "unified/phase_kernel.hpp"
#include "unified/rate_form_cell.hpp"
#include "unified/solid_cell.hpp"
#include "unified/solid_pressure.hpp"
#include "unified/solid_state.hpp"

#include <Eigen/Dense>

namespace fsilab::unified {

template <int D>
class ElasticSolidKernel final : public PhaseKernel<D> {
 public:
  static constexpr int N = PhaseKernel<D>::N;
  /// `steady`: the static balance of the steady solve (solid_cell.hpp); the law's stress only.
  ElasticSolidKernel(const ElasticSolidParameters& parameters, const SolidState& state, double k, bool steady = false)
      : p_(parameters), state_(state), k_(k), steady_(steady) {
    for (int a = 0; a < D && a < static_cast<int>(p_.gravity.size()); ++a) gravity_[a] = p_.gravity[a];
  }

  bool add_cell(const CellIterate& cell, ElementMatrix<N>& Ae, ElementVector<N>& minus_r) const override {
    const int c = cell.cell;
    const SolidCellData<D> data = cell_data(cell);
    if (solid_cell_F<D>(data, k_).determinant() <= 0.0) return false;
    const SolidStressResponse<D> response =
        p_.rate_form ? rate_form_response<D>(data, state_.tau(c).template topLeftCorner<D, D>(), p_.shear_modulus, k_)
                     : hyperelastic_response<D>(data, p_.law, k_);
    add_solid_cell<D>(data, response, p_.rho, k_, gravity_, Ae, minus_r, steady_);
    if (p_.prestress) add_prestress(data, (*p_.prestress)[c].template topLeftCorner<D, D>(), minus_r);
    if (p_.incompressible)
      add_solid_pressure<D>(data, pressures(cell.w, cell.dofs), pressures(cell.old, cell.dofs), k_,
                            solid_delta1(p_.kappa1, p_.rho, p_.shear_modulus, state_.reference_diameter(c), k_), Ae,
                            minus_r);
    return true;
  }

 private:
  SolidCellData<D> cell_data(const CellIterate& cell) const {
    constexpr int C = D + 1;
    SolidCellData<D> data;
    const Eigen::Matrix<double, D, D> J0_inv = state_.reference_inverse(cell.cell).template topLeftCorner<D, D>();
    data.G0 = p1_gradients<D>(J0_inv.transpose());
    double volume0 = 1.0 / std::abs(J0_inv.determinant());
    for (int d = 2; d <= D; ++d) volume0 /= d;
    data.volume0 = volume0;
    data.F_old = state_.F(cell.cell).template topLeftCorner<D, D>();
    for (int i = 0; i <= D; ++i)
      for (int a = 0; a < D; ++a) {
        data.w(i, a) = cell.w[cell.dofs[i * C + a]];
        data.u_old(i, a) = cell.old[cell.dofs[i * C + a]];
      }
    return data;
  }
  /// The residual of a constant stress P0 on the reference cell: |K_0| P0 grad_X phi_i.
  static void add_prestress(const SolidCellData<D>& data, const Eigen::Matrix<double, D, D>& P0,
                            ElementVector<N>& minus_r) {
    const Eigen::Matrix<double, D + 1, D> force = data.volume0 * data.G0 * P0.transpose();
    for (int i = 0; i <= D; ++i)
      for (int a = 0; a < D; ++a) minus_r[i * (D + 1) + a] -= force(i, a);
  }
  /// The pressures of the cell's vertices.
  static Eigen::Matrix<double, D + 1, 1> pressures(const double* values, const int* dofs) {
    Eigen::Matrix<double, D + 1, 1> p;
    for (int i = 0; i <= D; ++i) p[i] = values[dofs[i * (D + 1) + D]];
    return p;
  }

  const ElasticSolidParameters& p_;
  const SolidState& state_;
  double k_;
  bool steady_;
  Eigen::Matrix<double, D, 1> gravity_ = Eigen::Matrix<double, D, 1>::Zero();
};

}  // namespace fsilab::unified
