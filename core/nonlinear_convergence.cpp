#include "core/nonlinear_convergence.hpp"

#include <algorithm>
#include <cmath>

namespace fsilab::nonlinear {

void ResidualTest::begin() {
  reference_ = 0.0;
  previous_ = -1.0;
}

bool ResidualTest::accepts(const IterateState& state) {
  reference_ = std::max(reference_, state.full_residual);
  const double norm = state.free_residual;
  const bool stagnated = previous_ >= 0.0 && norm > 0.5 * previous_ && norm <= std::sqrt(rtol_) * reference_;
  previous_ = norm;
  return state.boundary_reached && (norm <= rtol_ * reference_ || norm <= atol_ || stagnated);
}

bool IncrementTest::accepts(const IterateState& state) {
  if (state.iteration == 0 || !state.increments || state.increments->empty()) return false;
  for (double m : *state.increments)
    if (!(m < tolerance_)) return false;
  return true;
}

double free_norm(const la::Vector& r, const std::vector<char>& is_dirichlet, MPI_Comm comm) {
  auto v = r.getData(0);
  double local = 0.0, global = 0.0;
  for (std::size_t i = 0; i < is_dirichlet.size(); ++i)
    if (!is_dirichlet[i]) local += v[i] * v[i];
  MPI_Allreduce(&local, &global, 1, MPI_DOUBLE, MPI_SUM, comm);
  return std::sqrt(global);
}

}  // namespace fsilab::nonlinear
