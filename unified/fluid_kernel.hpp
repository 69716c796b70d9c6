#pragma once
/// The fluid phase's cell: the fluid solver's P1–P1 GLS cG(1)cG(0) cell (fluid/gls_cell.hpp) on
/// the mesh at t^n with the step's mesh velocity, so that the continuum's fluid cells are the
/// fluid solver's cells.
///
/// In the steady solve the cell is the fluid solver's steady cell (no time derivative, delta
/// from the iterate with fluid.steady_k), and the vertices it shares with the solid are at rest:
/// their unknown is the solid's displacement (solid_cell.hpp), so the cell reads zero velocity
/// there and its residual does not depend on those unknowns (their columns are zero). Its rows
/// there stay: they are the fluid's load on the solid.

#include "core/lagrange.hpp"
#include "core/mesh.hpp"
#include "fluid/fluid_parameters.hpp"
#include "fluid/gls_cell.hpp"
#include "unified/phase_kernel.hpp"

#include <vector>

namespace fsilab::unified {

template <int D>
class FluidKernel final : public PhaseKernel<D> {
 public:
  static constexpr int N = PhaseKernel<D>::N;
  /// `tangent`: whether the assembly wants the tangent; without it only the residual counts,
  /// and there the Newton terms of the convection cancel exactly, so they are left out.
  /// `at_rest`: in the steady solve, 1 per local vertex of the solid (null when marching).
  FluidKernel(const Mesh& mesh, const fluid::FluidParameters& fluid, const std::vector<double>& mesh_velocity, double k,
              bool tangent, const std::vector<char>* at_rest = nullptr)
      : mesh_(mesh),
        co_(fluid::gls_coefficients(fluid, k, at_rest != nullptr)),
        tab_(D, 1, 2),
        mesh_velocity_(mesh_velocity),
        at_rest_(at_rest) {
    if (!tangent) co_.newton = false;
  }

  bool add_cell(const CellIterate& cell, ElementMatrix<N>& Ae, ElementVector<N>& minus_r) const override {
    const int* v = cell.vertices;
    const AffineMap<D> map([&](int i) { return mesh_.vertex(v[i]); });
    fluid::FluidCellData<D> data =
        fluid::fluid_cell_data<D>(map, mesh_.cell_diameter(cell.cell), v, cell.dofs, cell.w, cell.old, mesh_velocity_);
    ElementVector<N> we = fluid::cell_iterate<D>(cell.w, cell.dofs);
    if (at_rest_)
      for (int i = 0; i <= D; ++i)
        if ((*at_rest_)[v[i]]) {
          data.w.row(i).setZero();
          for (int a = 0; a < D; ++a) we[i * (D + 1) + a] = 0.0;
        }
    ElementVector<N> be = ElementVector<N>::Zero();
    fluid::add_gls_cell<D>(data, co_, tab_, Ae, be);
    // The GLS cell gives A(w) and b(w), with A(w) w - b(w) its residual.
    const ElementVector<N> re = Ae * we - be;
    minus_r = -re;
    if (at_rest_)
      for (int i = 0; i <= D; ++i)
        if ((*at_rest_)[v[i]])
          for (int a = 0; a < D; ++a) Ae.col(i * (D + 1) + a).setZero();
    return map.det > 0.0;
  }
  bool carries_fluid_load() const override { return true; }

 private:
  const Mesh& mesh_;
  fluid::GlsCoefficients co_;
  ReferenceTabulation tab_;
  const std::vector<double>& mesh_velocity_;
  const std::vector<char>* at_rest_;
};

}  // namespace fsilab::unified
