#include "fluid/velocity_conditions.hpp"

#include <algorithm>

namespace fsilab::fluid {

void VelocityConditions::add(const Assembler& assembler, int dim, VelocityCondition condition,
                             const std::vector<int>& only) {
  const int nc = dim + 1;
  for (int dof : assembler.boundary_dofs(condition.markers))
    if (dof % nc < dim && (only.empty() || std::find(only.begin(), only.end(), dof % nc) != only.end()))
      dofs_.push_back(dof);
  offsets_.push_back(dofs_.size());
  conditions_.push_back(std::move(condition));
}

std::map<int, double> VelocityConditions::values(const FunctionSpace& space, double t, double k, bool steady) const {
  std::map<int, double> values;
  const int nc = space.components();
  for (std::size_t c = 0; c < conditions_.size(); ++c) {
    if (conditions_[c].imposed && !conditions_[c].imposed(t)) continue;
    for (std::size_t i = offsets_[c]; i < offsets_[c + 1]; ++i) {
      const int dof = dofs_[i];
      const auto x = space.node_coordinates(dof / nc);
      values[dof] = steady ? conditions_[c].value(x, t)[dof % nc]
                           : 0.5 * (conditions_[c].value(x, t)[dof % nc] + conditions_[c].value(x, t - k)[dof % nc]);
    }
  }
  return values;
}

std::array<double, 3> residual_force(const Assembler& assembler, const la::Vector& residual,
                                     const std::vector<int>& markers, int dim, MPI_Comm comm) {
  const int nc = dim + 1;
  double local[3] = {0, 0, 0}, global[3] = {0, 0, 0};
  auto r = residual.getData(0);
  for (int dof : assembler.boundary_dofs(markers))
    if (dof % nc < dim) local[dof % nc] -= r[dof];
  MPI_Allreduce(local, global, 3, MPI_DOUBLE, MPI_SUM, comm);
  return {global[0], global[1], global[2]};
}

}  // namespace fsilab::fluid
