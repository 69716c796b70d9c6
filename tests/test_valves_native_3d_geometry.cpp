// The native aortic root's generator (benchmarks/geometry/native_valve_3d.geo) on a coarse
// mesh: the groups the 3D valve case names, the threefold symmetry about z (the volume of
// fluid and of leaflet in each 120° sector), the leaflets' thickness t_l on the paper's cone,
// and the closing disc across the orifice at the leaflets' free edges.

#include "core/gmsh_io.hpp"

#include "support/tetrahedra.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <string>
#include <vector>

namespace {

using namespace fsilab;

constexpr double R_A = 0.020, R_S = 0.022, h_l = 0.020, t_l = 0.001;
const double z_S = std::sqrt(h_l * h_l - (R_S - R_A) * (R_S - R_A));

const GlobalMesh& root_mesh() {
  static const GlobalMesh mesh =
      mesh_geo(std::string(FSILAB_SOURCE_DIR) + "/benchmarks/geometry/native_valve_3d.geo", 0,
               {{"h", 0.008}, {"h_valve", 0.003}, {"h_leaflet", 0.0015}});
  return mesh;
}

using test::tet_volume;
using test::vertex;

/// The 120° sector of the cell's centroid, centred on the leaflets' azimuths 0°, 120°, 240°.
int sector_of(const GlobalMesh& m, int c) {
  double x = 0, y = 0;
  for (int i = 0; i < 4; ++i) x += m.x[3 * m.cells[4 * c + i]], y += m.x[3 * m.cells[4 * c + i] + 1];
  const double turn = std::atan2(y, x) / (2 * M_PI / 3) + 0.5;  // sector k spans turn in [k, k + 1)
  return (static_cast<int>(std::floor(turn)) % 3 + 3) % 3;
}

TEST(NativeRoot3d, HasTheGroupsOfTheValveCase) {
  const GlobalMesh& m = root_mesh();
  ASSERT_EQ(m.dim, 3);
  std::map<int, int> facets_per_tag;
  for (int tag : m.facet_marker) ++facets_per_tag[tag];
  for (const char* name : {"inlet", "outlet", "wall", "annulus", "leaflet_1", "leaflet_2", "leaflet_3", "closing"})
    EXPECT_GT(facets_per_tag[m.names.facet_tag(name)], 0) << name;
  const int fluid = m.names.cell_tag("fluid"), solid = m.names.cell_tag("solid");
  EXPECT_GT(std::count(m.cell_marker.begin(), m.cell_marker.end(), fluid), 0);
  EXPECT_GT(std::count(m.cell_marker.begin(), m.cell_marker.end(), solid), 0);
  EXPECT_EQ(std::count(m.cell_marker.begin(), m.cell_marker.end(), fluid) +
                std::count(m.cell_marker.begin(), m.cell_marker.end(), solid),
            m.num_cells());
}

TEST(NativeRoot3d, IsThreefoldSymmetricAboutTheAxis) {
  const GlobalMesh& m = root_mesh();
  const int solid = m.names.cell_tag("solid");
  std::array<double, 3> fluid_volume{}, leaflet_volume{};
  for (int c = 0; c < m.num_cells(); ++c)
    (m.cell_marker[c] == solid ? leaflet_volume : fluid_volume)[sector_of(m, c)] += tet_volume(m, c);
  // The mesh itself is not periodic: each sector's volume agrees to its cells' size at the sector's
  // borders (the leaflets lie well inside theirs).
  for (int k = 1; k < 3; ++k) {
    EXPECT_NEAR(fluid_volume[k] / fluid_volume[0], 1.0, 0.01) << "sector " << k;
    EXPECT_NEAR(leaflet_volume[k] / leaflet_volume[0], 1.0, 0.01) << "leaflet " << k + 1;
  }
}

TEST(NativeRoot3d, LeafletsAreTheConeOffsetByTheirThickness) {
  const GlobalMesh& m = root_mesh();
  const int solid = m.names.cell_tag("solid");
  // Every leaflet vertex lies between the inner cone (R_A at z = 0 to R_S at z_S) and the inner
  // cone scaled out by t_l, and both faces carry vertices.
  double lowest = 1.0, highest = -1.0;
  for (int c = 0; c < m.num_cells(); ++c) {
    if (m.cell_marker[c] != solid) continue;
    for (int i = 0; i < 4; ++i) {
      const auto p = vertex(m, m.cells[4 * c + i]);
      const double offset = std::hypot(p[0], p[1]) - (R_A + (R_S - R_A) * p[2] / z_S);
      lowest = std::min(lowest, offset), highest = std::max(highest, offset);
      EXPECT_GE(p[2], -1e-9);
      EXPECT_LE(p[2], z_S + 1e-9);
    }
  }
  // Straight chords of the curved faces lie up to h^2/(8R) = 13 µm inside the circle.
  EXPECT_NEAR(lowest, 0.0, 2e-5);
  EXPECT_NEAR(highest, t_l, 2e-5);
}

TEST(NativeRoot3d, ClosingSurfaceIsTheDiscAtTheFreeEdges) {
  const GlobalMesh& m = root_mesh();
  const int closing = m.names.facet_tag("closing");
  double area = 0.0;
  for (int f = 0; f < m.num_facets(); ++f) {
    if (m.facet_marker[f] != closing) continue;
    const auto a = vertex(m, m.facets[3 * f]), b = vertex(m, m.facets[3 * f + 1]), c = vertex(m, m.facets[3 * f + 2]);
    for (const auto& p : {a, b, c}) EXPECT_NEAR(p[2], z_S, 1e-9);
    const double u[3] = {b[0] - a[0], b[1] - a[1], 0}, v[3] = {c[0] - a[0], c[1] - a[1], 0};
    area += 0.5 * std::abs(u[0] * v[1] - u[1] * v[0]);
  }
  EXPECT_NEAR(area / (M_PI * R_S * R_S), 1.0, 0.01);
}

}  // namespace
