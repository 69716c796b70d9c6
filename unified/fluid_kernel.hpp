#pragma once
/// The fluid phase's cell: the fluid solver's P1–P1 GLS cG(1)cG(0) cell (fluid/gls_cell.hpp) on
/// the mesh at t^n with the step's mesh velocity, so that the continuum's fluid cells are the
/// fluid solver's cells.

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
  FluidKernel(const Mesh& mesh, const fluid::FluidParameters& fluid, const std::vector<double>& mesh_velocity, double k,
              bool tangent)
      : mesh_(mesh), co_(fluid::gls_coefficients(fluid, k, false)), tab_(D, 1, 2), mesh_velocity_(mesh_velocity) {
    if (!tangent) co_.newton = false;
  }

  bool add_cell(const CellIterate& cell, ElementMatrix<N>& Ae, ElementVector<N>& minus_r) const override {
    const int* v = cell.vertices;
    const AffineMap<D> map([&](int i) { return mesh_.vertex(v[i]); });
    const fluid::FluidCellData<D> data =
        fluid::fluid_cell_data<D>(map, mesh_.cell_diameter(cell.cell), v, cell.dofs, cell.w, cell.old, mesh_velocity_);
    ElementVector<N> be = ElementVector<N>::Zero();
    fluid::add_gls_cell<D>(data, co_, tab_, Ae, be);
    // The GLS cell gives A(w) and b(w), with A(w) w - b(w) its residual.
    const ElementVector<N> re = Ae * fluid::cell_iterate<D>(cell.w, cell.dofs) - be;
    minus_r = -re;
    return map.det > 0.0;
  }
  bool carries_fluid_load() const override { return true; }

 private:
  const Mesh& mesh_;
  fluid::GlsCoefficients co_;
  ReferenceTabulation tab_;
  const std::vector<double>& mesh_velocity_;
};

}  // namespace fsilab::unified
