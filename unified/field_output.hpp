#pragma once
/// Velocity, pressure, displacement and phase of the unified continuum for ParaView
/// (core/xdmf_writer.hpp), on the moving mesh: the displacement is the mesh's, x - X. The
/// phase (theta per cell: 1 fluid, 0 solid) is written at every output, as it stands then.

#include "core/function_space.hpp"
#include "core/xdmf_writer.hpp"
#include "unified/unified_continuum.hpp"

#include <string>
#include <vector>

namespace fsilab::unified {

class FieldOutput {
 public:
  /// `reference`: the mesh coordinates X the displacement is measured from.
  FieldOutput(const UnifiedContinuum& uc, const std::vector<double>& reference, const std::string& directory);
  void write(double t);

 private:
  const UnifiedContinuum* uc_;
  std::vector<double> reference_, phase_;
  FunctionSpace V_, Q_;
  la::Vector u_, p_, d_;
  XdmfWriter writer_;
};

}  // namespace fsilab::unified
