#pragma once
/// Pressure-driven boundaries of the unified continuum: the traction -p n (n the outward
/// normal of the current mesh) on the facets of given markers, the term -int p n.v ds on the
/// momentum equation's right-hand side — the fluid solver's natural condition
/// (fluid/navier_stokes.hpp, add_traction_condition; both assemble it by
/// fluid/facet_integrals.hpp), so that an outlet pressure such as a Windkessel's p_out means
/// the same under every strategy. One pressure per group of markers, held over the step.

#include "core/assembler.hpp"
#include "core/mesh.hpp"

#include <vector>

namespace fsilab::unified {

class BoundaryTraction {
 public:
  /// p on the facets of `markers` from now on (replacing what the same markers had).
  void set_pressure(const std::vector<int>& markers, double pressure);

  /// Adds -int p n.v ds over every pressure facet to `minus_r` (the assembly's local values,
  /// owned and shared dofs; (u, p) interleaved per node).
  void add_to(const Mesh& mesh, const Assembler& assembler, double* minus_r) const;

 private:
  struct Pressure {
    std::vector<int> markers;
    double value = 0.0;
  };
  std::vector<Pressure> pressures_;
};

}  // namespace fsilab::unified
