#pragma once
// A structured unit square or cube built by hand, for tests that need a mesh with known
// numbering and no gmsh: n x n squares split into two triangles each, or n^3 cubes split into
// six tetrahedra each (Kuhn), positively oriented.
#include "core/mesh.hpp"

namespace fsilab {

inline GlobalMesh unit_box(int dim, int n) {
  GlobalMesh g;
  g.dim = dim;
  const int m = n + 1;
  auto id = [&](int i, int j, int k) { return i + m * (j + m * k); };
  for (int k = 0; k < (dim == 3 ? m : 1); ++k)
    for (int j = 0; j < m; ++j)
      for (int i = 0; i < m; ++i) {
        g.x.push_back(double(i) / n);
        g.x.push_back(double(j) / n);
        if (dim == 3) g.x.push_back(double(k) / n);
      }
  if (dim == 2) {
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const int a = id(i, j, 0), b = id(i + 1, j, 0), c = id(i + 1, j + 1, 0), d = id(i, j + 1, 0);
        g.cells.insert(g.cells.end(), {a, b, c, a, c, d});
      }
  } else {
    const int perms[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
    for (int k = 0; k < n; ++k)
      for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i)
          for (const auto& p : perms) {
            int at[3] = {i, j, k};
            int tet[4];
            tet[0] = id(at[0], at[1], at[2]);
            for (int s = 0; s < 3; ++s) {
              ++at[p[s]];
              tet[s + 1] = id(at[0], at[1], at[2]);
            }
            if ((p[0] + 1) % 3 != p[1]) std::swap(tet[2], tet[3]);  // odd permutation: flip
            g.cells.insert(g.cells.end(), tet, tet + 4);
          }
  }
  g.cell_marker.assign(g.num_cells(), 1);
  return g;
}

}  // namespace fsilab
