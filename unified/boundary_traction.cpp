#include "unified/boundary_traction.hpp"

#include "fluid/facet_integrals.hpp"

namespace fsilab::unified {

void BoundaryTraction::set_pressure(const std::vector<int>& markers, double pressure) {
  for (Pressure& p : pressures_)
    if (p.markers == markers) {
      p.value = pressure;
      return;
    }
  pressures_.push_back({markers, pressure});
}

void BoundaryTraction::add_to(const Mesh& mesh, const Assembler& assembler, double* minus_r) const {
  for (const Pressure& p : pressures_)
    if (p.value != 0.0) fluid::add_pressure_traction(mesh, assembler, p.markers, p.value, minus_r);
}

}  // namespace fsilab::unified
