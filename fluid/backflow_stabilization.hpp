#pragma once
/// Backflow stabilization of a do-nothing outlet (Bazilevs, Gohean, Hughes, Moser, Zhang 2009,
/// CMAME 198:3534; Moghadam, Bazilevs, Hsia, Vignon-Clementel, Marsden 2011, Comput Mech
/// 48:277). Where flow enters through an outlet, the convective term carries kinetic energy
/// in, rho/2 |u.n| |u|^2 per unit area, and the do-nothing condition takes none out: the
/// vortices that a closed valve leaves in the aorta grow at the outlet until the run fails.
/// The traction beta rho (u.n)_- u on those facets, (u.n)_- = min(u.n, 0), removes 2 beta
/// times that inflow of energy (beta = 1/2 balances it) and vanishes wherever the flow leaves,
/// so an outlet without backflow is untouched.
///
/// The term is lumped to the facets' vertices with (u.n)_- from the facet's mean velocity and
/// held over the iteration (a Picard term): the coefficient c_j of vertex j multiplies its
/// velocity, c_j u_j, in the momentum equation of that vertex. One definition, the fluid
/// solver's and the unified continuum's.

#include "core/mesh.hpp"

#include <array>
#include <unordered_map>
#include <vector>

namespace fsilab::fluid {

class BackflowStabilization {
 public:
  BackflowStabilization() = default;  ///< none
  /// On the facets of `markers` with beta * rho (0: none).
  BackflowStabilization(const Mesh& mesh, const std::vector<int>& markers, double beta_rho);

  /// The coefficients c_j [kg/s per unit depth in 2D] of cell c's vertices (0..dim), on the
  /// current mesh, from the iterate's (u, p) values `w` at the cell's `dofs` (interleaved,
  /// dim + 1 per vertex). False, with c untouched, when the cell has no backflow facet.
  bool coefficients(const Mesh& mesh, int c, const int* dofs, const double* w, std::array<double, 4>& cj) const;

 private:
  std::unordered_map<int, std::vector<int>> facets_of_cell_;
  double beta_rho_ = 0.0;
};

}  // namespace fsilab::fluid
