#include "core/facet_normal.hpp"

namespace fsilab {

std::array<double, 3> outward_area_normal(const Mesh& mesh, int f) {
  const int d = mesh.dim;
  const int* v = mesh.cell_vertices(mesh.facet_cell[f]);
  const int opposite = mesh.facet_local_index[f];
  const double* p[3];
  int n = 0;
  for (int j = 0; j <= d; ++j)
    if (j != opposite) p[n++] = mesh.vertex(v[j]);
  std::array<double, 3> a{0, 0, 0};
  if (d == 2) {
    a = {p[1][1] - p[0][1], p[0][0] - p[1][0], 0.0};
  } else {
    const double e[2][3] = {{p[1][0] - p[0][0], p[1][1] - p[0][1], p[1][2] - p[0][2]},
                            {p[2][0] - p[0][0], p[2][1] - p[0][1], p[2][2] - p[0][2]}};
    a = {0.5 * (e[0][1] * e[1][2] - e[0][2] * e[1][1]), 0.5 * (e[0][2] * e[1][0] - e[0][0] * e[1][2]),
         0.5 * (e[0][0] * e[1][1] - e[0][1] * e[1][0])};
  }
  const double* q = mesh.vertex(v[opposite]);
  double inward = 0.0;
  for (int k = 0; k < d; ++k) inward += a[k] * (q[k] - p[0][k]);
  if (inward > 0.0)
    for (double& x : a) x = -x;
  return a;
}

}  // namespace fsilab
