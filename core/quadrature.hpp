#pragma once
/// Quadrature on the reference simplex {x_i >= 0, sum x_i <= 1}.
///
/// Low degrees use the classical symmetric rules (centroid; 3-point and 4-point degree-2
/// rules). Higher degrees use the conical (Duffy) product of Gauss–Legendre rules, which is
/// exact for any degree by construction — more points than the best symmetric rule, but no
/// tables to mistype.

#include <array>
#include <vector>

namespace fsilab {

struct QuadratureRule {
  int dim = 2;
  std::vector<std::array<double, 3>> points;  ///< reference coordinates
  std::vector<double> weights;                ///< sum to the reference volume (1/2 or 1/6)
  int size() const { return static_cast<int>(weights.size()); }
};

/// A rule exact for polynomials of total degree <= `degree` on the reference simplex.
const QuadratureRule& simplex_quadrature(int dim, int degree);

/// n-point Gauss–Legendre rule on [0, 1] (exact to degree 2n-1).
void gauss_legendre_01(int n, std::vector<double>& points, std::vector<double>& weights);

}  // namespace fsilab
