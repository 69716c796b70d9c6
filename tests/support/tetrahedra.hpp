#pragma once
// Vertices, volumes and centroids of a 3D GlobalMesh's tetrahedra, for the geometry tests that
// check a generator's mesh before it is distributed (core's Mesh has its own, per rank).
#include "core/mesh.hpp"

#include <array>
#include <cmath>

namespace fsilab::test {

using Point3 = std::array<double, 3>;

inline Point3 vertex(const GlobalMesh& m, int v) { return {m.x[3 * v], m.x[3 * v + 1], m.x[3 * v + 2]}; }

inline double tet_volume(const GlobalMesh& m, int c) {
  const Point3 a = vertex(m, m.cells[4 * c]), b = vertex(m, m.cells[4 * c + 1]), p = vertex(m, m.cells[4 * c + 2]),
               d = vertex(m, m.cells[4 * c + 3]);
  const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]}, v[3] = {p[0] - a[0], p[1] - a[1], p[2] - a[2]},
               w[3] = {d[0] - a[0], d[1] - a[1], d[2] - a[2]};
  return std::abs(u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0]) +
                  u[2] * (v[0] * w[1] - v[1] * w[0])) /
         6.0;
}

inline Point3 tet_centroid(const GlobalMesh& m, int c) {
  Point3 s{0, 0, 0};
  for (int i = 0; i < 4; ++i)
    for (int a = 0; a < 3; ++a) s[a] += m.x[3 * m.cells[4 * c + i] + a] / 4.0;
  return s;
}

}  // namespace fsilab::test
