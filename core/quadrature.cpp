#include "core/quadrature.hpp"

#include <cmath>
#include <map>
#include <mutex>
#include <stdexcept>
#include <string>

namespace fsilab {

void gauss_legendre_01(int n, std::vector<double>& points, std::vector<double>& weights) {
  points.assign(n, 0.0);
  weights.assign(n, 0.0);
  const double pi = std::acos(-1.0);
  for (int i = 0; i < n; ++i) {
    // Newton on P_n from the Chebyshev-like initial guess; converges in a few steps.
    double z = std::cos(pi * (i + 0.75) / (n + 0.5)), dp = 0.0;
    for (int it = 0; it < 100; ++it) {
      double p0 = 1.0, p1 = z;
      for (int k = 2; k <= n; ++k) {
        const double pk = ((2.0 * k - 1.0) * z * p1 - (k - 1.0) * p0) / k;
        p0 = p1;
        p1 = pk;
      }
      dp = n * (z * p1 - p0) / (z * z - 1.0);
      const double dz = p1 / dp;
      z -= dz;
      if (std::abs(dz) < 1e-16) break;
    }
    points[i] = 0.5 * (1.0 - z);
    weights[i] = 1.0 / ((1.0 - z * z) * dp * dp);  // 2/((1-z^2)P'^2) on [-1,1], halved
  }
}

namespace {

QuadratureRule duffy_rule(int dim, int degree) {
  // The collapsed map adds up to dim-1 powers of (1-u) to the integrand in u.
  const int n = (degree + dim) / 2 + 1;
  std::vector<double> g, w;
  gauss_legendre_01(n, g, w);
  QuadratureRule rule;
  rule.dim = dim;
  if (dim == 2) {
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        const double u = g[i], v = g[j];
        rule.points.push_back({u, v * (1.0 - u), 0.0});
        rule.weights.push_back(w[i] * w[j] * (1.0 - u));
      }
  } else {
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j)
        for (int k = 0; k < n; ++k) {
          const double u = g[i], v = g[j], s = g[k];
          rule.points.push_back({u, v * (1.0 - u), s * (1.0 - u) * (1.0 - v)});
          rule.weights.push_back(w[i] * w[j] * w[k] * (1.0 - u) * (1.0 - u) * (1.0 - v));
        }
  }
  return rule;
}

QuadratureRule make_rule(int dim, int degree) {
  QuadratureRule rule;
  rule.dim = dim;
  if (degree <= 1) {
    const double c = 1.0 / (dim + 1);
    rule.points.push_back({c, c, dim == 3 ? c : 0.0});
    rule.weights.push_back(dim == 2 ? 0.5 : 1.0 / 6.0);
    return rule;
  }
  if (degree == 2 && dim == 2) {
    const double a = 1.0 / 6.0, b = 2.0 / 3.0;
    rule.points = {{a, a, 0}, {b, a, 0}, {a, b, 0}};
    rule.weights = {1.0 / 6.0, 1.0 / 6.0, 1.0 / 6.0};
    return rule;
  }
  if (degree == 2 && dim == 3) {
    const double a = (5.0 - std::sqrt(5.0)) / 20.0, b = (5.0 + 3.0 * std::sqrt(5.0)) / 20.0;
    rule.points = {{a, a, a}, {b, a, a}, {a, b, a}, {a, a, b}};
    rule.weights = {1.0 / 24.0, 1.0 / 24.0, 1.0 / 24.0, 1.0 / 24.0};
    return rule;
  }
  return duffy_rule(dim, degree);
}

}  // namespace

const QuadratureRule& simplex_quadrature(int dim, int degree) {
  if (dim != 2 && dim != 3) throw std::invalid_argument("simplex_quadrature: dim must be 2 or 3");
  if (degree < 0 || degree > 30)
    throw std::invalid_argument("simplex_quadrature: degree " + std::to_string(degree) + " out of [0, 30]");
  static std::mutex guard;
  static std::map<std::pair<int, int>, QuadratureRule> cache;
  std::lock_guard<std::mutex> lock(guard);
  auto [it, inserted] = cache.try_emplace({dim, degree});
  if (inserted) it->second = make_rule(dim, degree);
  return it->second;
}

}  // namespace fsilab
