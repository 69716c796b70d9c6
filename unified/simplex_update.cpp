#include "unified/simplex_update.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace fsilab::unified {

namespace {

constexpr double infinity = std::numeric_limits<double>::infinity();
/// Round-off allowance of the upwind and causality tests, relative to the edge lengths: a
/// plane front running parallel to a face edge gives T = max d_i and beta_i = 0 exactly in
/// exact arithmetic, and must not fall back because of the last bits.
constexpr double round_off = 1e-12;

double dot(const Point& a, const Point& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

/// Inverse of the k x k Gram matrix g (row-major in a 3 x 3 array); false when singular.
bool invert(int k, const double g[3][3], double m[3][3]) {
  if (k == 2) {
    const double det = g[0][0] * g[1][1] - g[0][1] * g[1][0];
    if (!(det > 0)) return false;
    m[0][0] = g[1][1] / det, m[1][1] = g[0][0] / det, m[0][1] = m[1][0] = -g[0][1] / det;
    return true;
  }
  const double c00 = g[1][1] * g[2][2] - g[1][2] * g[2][1], c01 = g[1][2] * g[2][0] - g[1][0] * g[2][2],
               c02 = g[1][0] * g[2][1] - g[1][1] * g[2][0];
  const double det = g[0][0] * c00 + g[0][1] * c01 + g[0][2] * c02;
  if (!(det > 0)) return false;
  m[0][0] = c00 / det, m[1][0] = c01 / det, m[2][0] = c02 / det;
  m[0][1] = (g[0][2] * g[2][1] - g[0][1] * g[2][2]) / det;
  m[1][1] = (g[0][0] * g[2][2] - g[0][2] * g[2][0]) / det;
  m[2][1] = (g[0][1] * g[2][0] - g[0][0] * g[2][1]) / det;
  m[0][2] = (g[0][1] * g[1][2] - g[0][2] * g[1][1]) / det;
  m[1][2] = (g[0][2] * g[1][0] - g[0][0] * g[1][2]) / det;
  m[2][2] = (g[0][0] * g[1][1] - g[0][1] * g[1][0]) / det;
  return true;
}

/// The planar front's T for k >= 2 known vertices, or infinity where it is not upwind or
/// not causal. With E = [y_i - x] and M = (E^T E)^-1, the front's gradient in the span is
/// g = E M (d - T 1), and |g| = 1 reads a T^2 - 2 b T + c - 1 = 0 with a = 1'M1, b = 1'Md,
/// c = d'Md; -g = E beta with beta = M (T 1 - d) is upwind when beta >= 0.
double planar_front(const Point& x, int k, const Point* y, const double* d, bool causal) {
  Point e[3];
  double g[3][3], m[3][3], length[3];
  for (int i = 0; i < k; ++i) e[i] = y[i] - x, length[i] = std::sqrt(dot(e[i], e[i]));
  for (int i = 0; i < k; ++i)
    for (int j = 0; j < k; ++j) g[i][j] = dot(e[i], e[j]);
  if (!invert(k, g, m)) return infinity;
  double a = 0, b = 0, c = 0, largest = d[0];
  for (int i = 0; i < k; ++i) {
    largest = std::max(largest, d[i]);
    for (int j = 0; j < k; ++j) a += m[i][j], b += m[i][j] * d[j], c += d[i] * m[i][j] * d[j];
  }
  const double discriminant = b * b - a * (c - 1.0);
  if (!(discriminant >= 0)) return infinity;
  double t = (b + std::sqrt(discriminant)) / a;
  const double scale = *std::max_element(length, length + k);
  if (causal && t < largest) {
    if (largest - t > round_off * scale) return infinity;
    t = largest;  // causal to round-off: keep the marching order exact
  }
  for (int i = 0; i < k; ++i) {
    double beta = 0;
    for (int j = 0; j < k; ++j) beta += m[i][j] * (t - d[j]);
    if (beta * length[i] < -round_off) return infinity;
  }
  return t;
}

}  // namespace

double simplex_update(const Point& x, int k, const Point* y, const double* d, bool causal) {
  if (k == 1) return d[0] + std::sqrt(dot(y[0] - x, y[0] - x));
  const double t = planar_front(x, k, y, d, causal);
  if (t < infinity) return t;
  double best = infinity;
  for (int drop = 0; drop < k; ++drop) {
    Point face[2];
    double value[2];
    for (int i = 0, n = 0; i < k; ++i)
      if (i != drop) face[n] = y[i], value[n++] = d[i];
    best = std::min(best, simplex_update(x, k - 1, face, value, causal));
  }
  return best;
}

}  // namespace fsilab::unified
