// The bileaflet valve's generator in 3D (benchmarks/geometry/bmhv_3d.geo) on a coarse mesh: the
// groups the case names, the mirror symmetry in y = 0 and in z = 0 (the fluid's and each disc's
// volume in each half), each disc the half of a circle of its radius and thickness, the hinge
// chord a line of mesh vertices in each disc, and the clearances the geometry's comment states:
// turned about its axis to any angle between the stops, a disc stays clear of the wall and of
// the mirror plane (the other disc).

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

constexpr double R = 0.0125, hinge_y = 0.007, r = 0.0075, t = 0.0008, offset = 0.002, drawn = 57.5;
constexpr double kDegree = M_PI / 180.0;

const GlobalMesh& valve_mesh() {
  static const GlobalMesh mesh = mesh_geo(std::string(FSILAB_SOURCE_DIR) + "/benchmarks/geometry/bmhv_3d.geo", 0,
                                          {{"h", 0.005}, {"h_leaflet", 0.0012}, {"h_distance", 0.004}});
  return mesh;
}

using Point = test::Point3;
using test::tet_volume;
using test::vertex;

/// The vertices of the solid cells in the half y > 0 (disc 1) or y < 0 (disc 2).
std::vector<int> disc_vertices(const GlobalMesh& m, bool upper) {
  const int solid = m.names.cell_tag("solid");
  std::vector<char> in(static_cast<std::size_t>(m.num_vertices()), 0);
  for (int c = 0; c < m.num_cells(); ++c)
    if (m.cell_marker[c] == solid && (test::tet_centroid(m, c)[1] > 0) == upper)
      for (int i = 0; i < 4; ++i) in[m.cells[4 * c + i]] = 1;
  std::vector<int> v;
  for (int i = 0; i < m.num_vertices(); ++i)
    if (in[i]) v.push_back(i);
  return v;
}

/// Disc 1's frame at angle theta: e along the plate (outer end -> straight edge), n its normal.
Point along(double theta) { return {std::sin(theta), -std::cos(theta), 0.0}; }
Point normal(double theta) { return {std::cos(theta), std::sin(theta), 0.0}; }

TEST(BmhvGeometry3d, HasTheGroupsOfTheValveCase) {
  const GlobalMesh& m = valve_mesh();
  ASSERT_EQ(m.dim, 3);
  std::map<int, int> facets_per_tag;
  for (int tag : m.facet_marker) ++facets_per_tag[tag];
  for (const char* name : {"inlet", "outlet", "wall", "leaflet_1", "leaflet_2"})
    EXPECT_GT(facets_per_tag[m.names.facet_tag(name)], 0) << name;
  const int fluid = m.names.cell_tag("fluid"), solid = m.names.cell_tag("solid");
  EXPECT_GT(std::count(m.cell_marker.begin(), m.cell_marker.end(), solid), 0);
  EXPECT_EQ(std::count(m.cell_marker.begin(), m.cell_marker.end(), fluid) +
                std::count(m.cell_marker.begin(), m.cell_marker.end(), solid),
            m.num_cells());
  // Each disc's group wraps its own disc: leaflet_1 above the mirror plane, leaflet_2 below.
  for (int f = 0; f < m.num_facets(); ++f)
    for (const auto& [name, sign] : {std::pair{"leaflet_1", 1.0}, std::pair{"leaflet_2", -1.0}})
      if (m.facet_marker[f] == m.names.facet_tag(name)) {
        for (int i = 0; i < 3; ++i) ASSERT_GT(sign * m.x[3 * m.facets[3 * f + i] + 1], 0.0) << name;
      }
}

TEST(BmhvGeometry3d, IsMirrorSymmetricAndEachDiscIsAHalfCircle) {
  const GlobalMesh& m = valve_mesh();
  const int solid = m.names.cell_tag("solid");
  // Volumes and first moments, exact on the mesh (the centroid rule integrates linear functions).
  double fluid = 0.0;
  Point fluid_moment{0, 0, 0};
  std::array<double, 2> disc{0, 0};
  std::array<Point, 2> disc_moment{};
  for (int c = 0; c < m.num_cells(); ++c) {
    const Point p = test::tet_centroid(m, c);
    const double v = tet_volume(m, c);
    if (m.cell_marker[c] != solid) {
      fluid += v;
      for (int a = 0; a < 3; ++a) fluid_moment[a] += v * p[a];
      continue;
    }
    const int k = p[1] > 0 ? 0 : 1;  // the discs stay 2 mm off the mirror plane
    disc[k] += v;
    for (int a = 0; a < 3; ++a) disc_moment[k][a] += v * p[a];
  }
  // The fluid: symmetric in y = 0 and z = 0, its centroid on the axis; the wall's facets are not
  // themselves symmetric, and move it by a fraction of their sagitta h^2 / (8 R) = 0.25 mm.
  EXPECT_LT(std::abs(fluid_moment[1] / fluid), 0.01 * R);
  EXPECT_LT(std::abs(fluid_moment[2] / fluid), 0.01 * R);
  // 1 D + 3 D of aorta; the wall's chords of length h cut at most h^2 / (4 R^2) = 4 % of its area.
  EXPECT_NEAR((fluid + disc[0] + disc[1]) / (M_PI * R * R * 0.1), 1.0, 0.04);
  // Each disc: pi r^2 / 2 by t (the arc's chords cut h^2 / (4 r^2) of it at most), its centroid
  // 4 r / (3 pi) behind the straight edge on the mid-plane, disc 2 the mirror image of disc 1.
  const double theta = drawn * kDegree, behind = (r - offset) - 4 * r / (3 * M_PI);
  for (int k = 0; k < 2; ++k) {
    EXPECT_NEAR(disc[k] / (0.5 * M_PI * r * r * t), 1.0, 0.02) << "disc " << k + 1;
    const double sign = k == 0 ? 1.0 : -1.0;
    EXPECT_NEAR(disc_moment[k][0] / disc[k], behind * std::sin(theta), 0.01 * r) << "disc " << k + 1;
    EXPECT_NEAR(disc_moment[k][1] / disc[k], sign * (hinge_y - behind * std::cos(theta)), 0.01 * r);
    EXPECT_NEAR(disc_moment[k][2] / disc[k], 0.0, 0.01 * r);
  }
}

TEST(BmhvGeometry3d, DiscsLieOnTheirMidPlanesAroundTheHingeChord) {
  const GlobalMesh& m = valve_mesh();
  const double theta = drawn * kDegree, c = std::sqrt(r * r - (r - offset) * (r - offset));
  for (bool upper : {true, false}) {
    const double s = upper ? 1.0 : -1.0;
    const Point e = along(theta), n = normal(theta);
    double lo_chord = 1.0, hi_chord = -1.0;
    for (int v : disc_vertices(m, upper)) {
      const Point p = vertex(m, v);
      const double rx = p[0], ry = s * p[1] - hinge_y, z = p[2];  // disc 2 mirrored onto disc 1
      const double across = rx * n[0] + ry * n[1], on = rx * e[0] + ry * e[1];
      EXPECT_LE(std::abs(across), t / 2 + 1e-9);
      EXPECT_LE(on, r - offset + 1e-9);  // behind the straight edge
      EXPECT_LE(std::hypot(on - (r - offset), z), r + 1e-9);
      if (std::abs(across) < 1e-9 && std::abs(on) < 1e-9) lo_chord = std::min(lo_chord, z), hi_chord = std::max(hi_chord, z);
    }
    // The chord is meshed from end to end: its ends are vertices of the disc's rim.
    EXPECT_NEAR(lo_chord, -c, 1e-9) << (upper ? "disc 1" : "disc 2");
    EXPECT_NEAR(hi_chord, c, 1e-9);
  }
}

TEST(BmhvGeometry3d, DiscsClearTheWallAndEachOtherBetweenTheStops) {
  const GlobalMesh& m = valve_mesh();
  const std::vector<int> disc = disc_vertices(m, true);
  double to_wall = 1.0, to_mirror = 1.0;
  for (double stop = 30.0; stop <= 85.0 + 1e-9; stop += 1.0) {
    const double phi = (stop - drawn) * kDegree, cs = std::cos(phi), sn = std::sin(phi);
    for (int v : disc) {
      const Point p = vertex(m, v);
      const double y = hinge_y + sn * p[0] + cs * (p[1] - hinge_y);  // turned about the axis (x, hinge_y, z)
      to_wall = std::min(to_wall, R - std::hypot(y, p[2]));
      to_mirror = std::min(to_mirror, y);
    }
  }
  EXPECT_GT(to_wall, 0.0022);    // the comment's 2.2 mm
  EXPECT_GT(to_mirror, 0.002);  // 4 mm between the discs
}

}  // namespace
