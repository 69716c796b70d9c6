// The Eikonal distance of contact detection (unified/eikonal_distance.hpp) against exact
// distances, on 1 and 2 ranks:
// * to a slanted segment and to a circle embedded in an unstructured square: exact in the
//   started band; the maximal error is below C h log(1/h) and falls (the fast marching
//   method's rate at point-like and merging fronts), and outside the circle, where the fronts
//   leave a smooth source, it is below C h and falls at first order;
// * the minimal distance between two circles and between a segment's tip and another segment
//   equals the brute-force gap exactly where the band covers it, and within a small fraction
//   of h a few cells apart;
// * 2 ranks give the one-rank distance to round-off; scaling the current coordinates by 1/2
//   halves every distance exactly;
// * in tetrahedra plane fronts are exact to round-off (gmsh's box to its side, Kuhn cubes to
//   their diagonal plane);
// * a band leaves d within it as it was and nothing beyond, and takes fewer rounds; a d_min
//   beyond it is infinite;
// * the k-d tree over a facet set finds the nearest facet of trying every one, bit for bit;
// * unknown facet groups are named; the cost of one call on 20k vertices is printed.
#include "core/gmsh_io.hpp"
#include "core/partition.hpp"
#include "unified/eikonal_distance.hpp"
#include "unified/facet_tree.hpp"

#include "support/structured_box.hpp"
#include "support/world.hpp"

#include <gmsh.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <cmath>
#include <limits>
#include <map>
#include <random>
#include <stdexcept>
#include <string>

using namespace fsilab;
using unified::Point;
using unified::operator-;

namespace {

/// A curve embedded in the unit square: a segment (x0, y0) - (x1, y1) or a circle (x, y, r).
struct Curve {
  bool circle;
  double p[4];
  double exact(const Point& x) const {
    if (circle) return std::abs(std::hypot(x[0] - p[0], x[1] - p[1]) - p[2]);
    return unified::point_to_segment(x, {p[0], p[1], 0}, {p[2], p[3], 0}).distance;
  }
};

/// The unit square meshed at size h with the curves embedded, facet group i + 1 being curve i.
/// Every rank meshes it (gmsh is deterministic), so that each can also distribute it alone.
GlobalMesh square_with(double h, const std::vector<Curve>& curves) {
  return mesh_generated(2, 0, [&] {
    namespace occ = gmsh::model::occ;
    const int square = occ::addRectangle(0, 0, 0, 1, 1);
    gmsh::vectorpair tools, out;
    for (const Curve& c : curves) {
      const int tag = c.circle ? occ::addCircle(c.p[0], c.p[1], 0, c.p[2])
                               : occ::addLine(occ::addPoint(c.p[0], c.p[1], 0), occ::addPoint(c.p[2], c.p[3], 0));
      tools.push_back({1, tag});
    }
    std::vector<gmsh::vectorpair> images;
    occ::fragment({{2, square}}, tools, out, images);
    occ::synchronize();
    gmsh::option::setNumber("Mesh.MeshSizeMin", h);
    gmsh::option::setNumber("Mesh.MeshSizeMax", h);
    std::vector<int> surfaces;
    for (const auto& [d, tag] : images[0]) surfaces.push_back(tag);
    gmsh::model::addPhysicalGroup(2, surfaces, 100);
    for (std::size_t i = 0; i < curves.size(); ++i) {
      std::vector<int> pieces;
      for (const auto& [d, tag] : images[i + 1]) pieces.push_back(tag);
      gmsh::model::addPhysicalGroup(1, pieces, static_cast<int>(i) + 1);
    }
  });
}

/// Largest |d - exact| over the mesh, outside the circle (where the fronts diverge from a
/// smooth source), and in the exactly started band against the distance to the facets.
struct Errors {
  double all = 0.0, outside = 0.0, band = 0.0;
};

Errors errors(const Mesh& mesh, unified::EikonalDistance& eikonal, const Curve& curve) {
  const auto& d = eikonal.distance({1});
  const unified::FacetSet facets = unified::gather_facets(mesh, {1}, "test");
  Errors e;
  for (int v = 0; v < mesh.num_owned_vertices; ++v) {
    const Point x = unified::vertex_point(mesh, v);
    const double error = std::abs(d[v] - curve.exact(x));
    e.all = std::max(e.all, error);
    if (curve.circle && std::hypot(x[0] - curve.p[0], x[1] - curve.p[1]) > curve.p[2])
      e.outside = std::max(e.outside, error);
    if (eikonal.exact(v)) e.band = std::max(e.band, std::abs(d[v] - unified::distance_to(facets, x).distance));
  }
  return {test::max_over(e.all), test::max_over(e.outside), test::max_over(e.band)};
}

const Curve segment{false, {0.3, 0.35, 0.7, 0.65}};
const Curve circle{true, {0.5, 0.5, 0.25, 0}};

/// d on `mesh` by original vertex id (every rank's copy, so the whole field on one rank).
std::vector<double> by_original_id(const Mesh& mesh, const std::vector<double>& d) {
  std::vector<double> out(mesh.num_global_vertices, -1.0);
  for (int v = 0; v < mesh.num_vertices(); ++v) out[mesh.vertex_original_id[v]] = d[v];
  return out;
}

/// Adds the faces of `g`'s cells whose vertices all satisfy `on` as facet group `marker`.
template <class On>
void mark_faces(GlobalMesh& g, int marker, On&& on) {
  std::map<std::vector<int>, int> seen;
  for (int c = 0; c < g.num_cells(); ++c)
    for (int skip = 0; skip <= g.dim; ++skip) {
      std::vector<int> face;
      for (int i = 0; i <= g.dim; ++i)
        if (i != skip) face.push_back(g.cells[c * (g.dim + 1) + i]);
      if (!std::all_of(face.begin(), face.end(), [&](int v) { return on(&g.x[v * g.dim]); })) continue;
      std::vector<int> key = face;
      std::sort(key.begin(), key.end());
      if (!seen.emplace(key, c).second) continue;
      g.facets.insert(g.facets.end(), face.begin(), face.end());
      g.facet_marker.push_back(marker);
    }
}

}  // namespace

TEST(Eikonal, DistanceToASegmentAndACircleConvergesAtFirstOrder) {
  // Measured (max error / h on h = 0.04, 0.02, 0.01): segment 0.27, 0.36, 0.52; circle 0.19,
  // 0.25, 0.34, the largest at the segment's end fans and the circle's centre, where the
  // fronts are point-like or merge: O(h log 1/h), as for the fast marching method from a
  // point source. Outside the circle 0.138, 0.144, 0.148: first order (rate 0.95).
  for (const Curve& curve : {segment, circle}) {
    std::vector<double> outside;
    double previous = 1.0;
    for (double h : {0.04, 0.02, 0.01}) {
      Mesh mesh = distribute(square_with(h, {curve}), MPI_COMM_WORLD);
      unified::EikonalDistance eikonal(mesh);
      const Errors e = errors(mesh, eikonal, curve);
      EXPECT_LT(e.band, 1e-15) << "the started band holds the exact distance to the facets, h = " << h;
      EXPECT_LT(e.all, 0.15 * h * std::log(1.0 / h)) << "h = " << h;
      EXPECT_LT(e.all, 0.8 * previous) << "the error falls under refinement, h = " << h;
      previous = e.all;
      if (curve.circle) {
        EXPECT_LT(e.outside, 0.2 * h) << "h = " << h;
      }
      outside.push_back(e.outside);
    }
    if (curve.circle) {
      EXPECT_GT(std::log(outside[0] / outside[2]) / std::log(4.0), 0.9) << "first order outside";
    }
  }
}

TEST(Eikonal, WiderBandsAreExactToo) {
  Mesh mesh = distribute(square_with(0.04, {segment}), MPI_COMM_WORLD);
  unified::EikonalDistance one(mesh, 1), three(mesh, 3);
  const Errors e1 = errors(mesh, one, segment), e3 = errors(mesh, three, segment);
  EXPECT_LT(e3.band, 1e-15);
  EXPECT_LE(e3.all, e1.all);
  int band1 = 0, band3 = 0;
  for (int v = 0; v < mesh.num_owned_vertices; ++v) band1 += one.exact(v), band3 += three.exact(v);
  EXPECT_GT(test::sum_over(band3), 2 * test::sum_over(band1));
}

TEST(Eikonal, TwoRanksGiveTheOneRankDistance) {
  for (const Curve& curve : {segment, circle}) {
    const GlobalMesh global = square_with(0.02, {curve});
    Mesh parts = distribute(global, MPI_COMM_WORLD), whole = distribute(global, MPI_COMM_SELF);
    unified::EikonalDistance distributed(parts), alone(whole);
    const auto d = by_original_id(parts, distributed.distance({1}));
    const auto reference = by_original_id(whole, alone.distance({1}));
    double difference = 0.0;
    for (std::size_t i = 0; i < d.size(); ++i)
      if (d[i] >= 0) difference = std::max(difference, std::abs(d[i] - reference[i]));
    // Measured on 2 ranks: the circle bit for bit, the segment 1.1e-14 (ties in its plane-front
    // region, where two vertices of an edge parallel to the front have one value and the
    // heap's order between them differs by partition).
    const double largest = test::max_over(difference);
    EXPECT_LT(largest, 1e-13) << (curve.circle ? "circle" : "segment");
    if (test::world_rank() == 0)
      std::printf("%s: %d rounds on %d ranks, largest difference %.2e\n", curve.circle ? "circle" : "segment",
                  distributed.rounds(), test::world_size(), largest);
  }
}

TEST(Eikonal, MinimalDistanceInsideTheBandIsTheExactGap) {
  // Two circles 0.01 apart, and a segment's tip 0.012 from the middle of a slanted one, at
  // h = 0.02: the nearest target facets lie in the source's first cell layer.
  const std::vector<std::vector<Curve>> pairs = {{{true, {0.3, 0.5, 0.195, 0}}, {true, {0.7, 0.5, 0.195, 0}}},
                                                 {{false, {0.2, 0.3, 0.5, 0.5}}, {false, {0.4, 0.7, 0.6, 0.3}}}};
  for (const auto& curves : pairs) {
    Mesh mesh = distribute(square_with(0.02, curves), MPI_COMM_WORLD);
    const unified::FacetSet a = unified::gather_facets(mesh, {1}, "test"),
                            b = unified::gather_facets(mesh, {2}, "test");
    const unified::Closest exact = unified::distance_between(a, b);
    const unified::MinimalDistance found = unified::minimal_distance(mesh, {1}, {2});
    EXPECT_EQ(found.distance, exact.distance);
    EXPECT_LT(unified::norm(found.point - exact.point), 1e-15);
    EXPECT_LT(exact.distance, 0.02);
    const unified::MinimalDistance back = unified::minimal_distance(mesh, {2}, {1});
    EXPECT_EQ(back.distance, exact.distance) << "the gap is the same from either side";
  }
}

TEST(Eikonal, MinimalDistanceAFewCellsApartIsWithinAFractionOfH) {
  // Measured: d_min - gap = 0.072 h, five cells out of the one-layer band (a band that
  // reaches the target, exact_layers, makes it exact as above).
  const double h = 0.02, gap = 0.1;  // five cells
  const double r = (0.4 - gap) / 2;
  Mesh mesh = distribute(square_with(h, {{true, {0.3, 0.5, r, 0}}, {true, {0.7, 0.5, r, 0}}}), MPI_COMM_WORLD);
  const unified::Closest exact =
      unified::distance_between(unified::gather_facets(mesh, {1}, "test"), unified::gather_facets(mesh, {2}, "test"));
  const unified::MinimalDistance found = unified::minimal_distance(mesh, {1}, {2});
  if (test::world_rank() == 0)
    std::printf("gap %.6f: d_min %.6f, polygons %.6f, (d_min - gap) / h = %.4f\n", gap, found.distance, exact.distance,
                (found.distance - gap) / h);
  EXPECT_LT(std::abs(found.distance - gap), 0.1 * h);
  EXPECT_LT(std::abs(found.distance - exact.distance), 0.1 * h);
  EXPECT_LT(std::abs(found.point[1] - 0.5), 2 * h) << "attained near the line of centres";
  EXPECT_NEAR(found.point[0], 0.7 - r, 0.05 * h) << "on the target circle";
}

TEST(Eikonal, ABandKeepsTheDistanceWithinItAndNothingBeyond) {
  const double band = 0.12;
  Mesh mesh = distribute(square_with(0.02, {circle}), MPI_COMM_WORLD);
  unified::EikonalDistance whole(mesh), banded(mesh, 1, band);
  const std::vector<double> all = whole.distance({1});
  const std::vector<double>& near = banded.distance({1});
  double largest = 0.0;
  int wrong = 0, inside = 0;
  for (int v = 0; v < mesh.num_vertices(); ++v) {
    if (all[v] <= band) {
      largest = std::max(largest, std::abs(near[v] - all[v]));
      ++inside;
    } else {
      wrong += near[v] != std::numeric_limits<double>::infinity();
    }
  }
  EXPECT_LT(test::max_over(largest), 1e-13);  // bit for bit on one rank; ties move round-off on two
  EXPECT_EQ(test::sum_over(wrong), 0) << "beyond the band d is unknown";
  EXPECT_GT(test::sum_over(inside), 100);
  EXPECT_LE(banded.rounds(), whole.rounds());

  // Tetrahedra, whose obtuse corners the correction visits: the plane front to x = 0.3
  // exactly, nothing beyond, and the ranks settle (a correction spreading past the band
  // once made them trade values without end).
  Mesh box = distribute(unit_box_mesh(3, 0.1, 0), MPI_COMM_WORLD);
  unified::EikonalDistance slab(box, 1, 0.3);
  const auto& e = slab.distance({box.names.facet_tag("left")});
  double off = 0.0;
  int beyond = 0;
  for (int v = 0; v < box.num_vertices(); ++v) {
    const double x = box.vertex(v)[0];
    if (x <= 0.3 - 1e-12) off = std::max(off, std::abs(e[v] - x));
    if (x > 0.3 + 1e-12) beyond += e[v] != std::numeric_limits<double>::infinity();
  }
  EXPECT_LT(test::max_over(off), 1e-13);
  EXPECT_EQ(test::sum_over(beyond), 0);

  // Two circles 0.1 apart: their d_min is the whole mesh's within a wider band, infinite
  // beyond a narrower one.
  const double r = 0.15;
  Mesh pair = distribute(square_with(0.02, {{true, {0.3, 0.5, r, 0}}, {true, {0.7, 0.5, r, 0}}}), MPI_COMM_WORLD);
  const double gap = unified::minimal_distance(pair, {1}, {2}).distance;
  unified::EikonalDistance wide(pair, 1, 0.2), narrow(pair, 1, 0.05);
  EXPECT_EQ(wide.minimal_distance({1}, {2}).distance, gap);
  EXPECT_EQ(narrow.minimal_distance({1}, {2}).distance, std::numeric_limits<double>::infinity());
  wide.distance({2});
  EXPECT_EQ(wide.nearest({1}).distance, unified::minimal_distance(pair, {2}, {1}).distance)
      << "nearest() measures from the last distance()'s source";
}

TEST(Eikonal, TheFacetTreeFindsWhatTryingEveryFacetFinds) {
  // Random triangles and segments of a few sizes in a unit cube, and random queries, some far.
  std::mt19937 random(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0), small(-0.05, 0.05);
  for (int dim : {2, 3}) {
    unified::FacetSet set;
    set.dim = dim;
    for (int i = 0; i < 400; ++i) {
      unified::Facet f;
      const Point c{unit(random), unit(random), dim == 3 ? unit(random) : 0.0};
      const double scale = i % 3 == 0 ? 4.0 : 1.0;
      for (int k = 0; k < dim; ++k)
        f.vertex[k] = {c[0] + scale * small(random), c[1] + scale * small(random),
                       dim == 3 ? c[2] + scale * small(random) : 0.0};
      set.facets.push_back(f);
    }
    const unified::FacetTree tree(set);
    int differ = 0;
    for (int q = 0; q < 300; ++q) {
      const double reach = q % 4 == 0 ? 3.0 : 1.0;
      const Point p{reach * unit(random), reach * unit(random), dim == 3 ? reach * unit(random) : 0.0};
      const unified::Closest fast = tree.nearest(p), every = unified::distance_to(set, p);
      differ += fast.distance != every.distance || fast.point != every.point;

      unified::Facet g;
      for (int k = 0; k < dim; ++k)
        g.vertex[k] = {p[0] + small(random), p[1] + small(random), dim == 3 ? p[2] + small(random) : 0.0};
      double least = std::numeric_limits<double>::infinity(), found = least;
      for (const unified::Facet& f : set.facets) least = std::min(least, unified::facet_to_facet(dim, f, g).distance);
      for (std::size_t i : tree.candidates(g))
        found = std::min(found, unified::facet_to_facet(dim, set.facets[i], g).distance);
      differ += found != least;
    }
    EXPECT_EQ(differ, 0) << "dim " << dim;
  }
}

TEST(Eikonal, DistancesUseTheCurrentCoordinates) {
  // Halving every coordinate halves every difference, product and root exactly.
  Mesh mesh = distribute(square_with(0.04, {circle}), MPI_COMM_WORLD);
  unified::EikonalDistance eikonal(mesh);
  const std::vector<double> before = eikonal.distance({1});
  for (double& x : mesh.x) x *= 0.5;
  const std::vector<double>& after = eikonal.distance({1});
  int mismatches = 0;
  for (int v = 0; v < mesh.num_vertices(); ++v) mismatches += after[v] != 0.5 * before[v];
  EXPECT_EQ(test::sum_over(mismatches), 0);
}

TEST(Eikonal, PlaneFrontsInTetrahedraAreExact) {
  // gmsh's unstructured box, distance to its side x = 0: the march alone leaves about a tenth
  // of the vertices up to 1e-3 off (their upwind face has a vertex downwind); the correction
  // at obtuse corners makes the plane exact.
  Mesh box = distribute(unit_box_mesh(3, 0.1, 0), MPI_COMM_WORLD);
  unified::EikonalDistance eikonal(box);
  const auto& d = eikonal.distance({box.names.facet_tag("left")});
  double error = 0.0;
  for (int v = 0; v < box.num_vertices(); ++v) error = std::max(error, std::abs(d[v] - box.vertex(v)[0]));
  EXPECT_LT(test::max_over(error), 1e-13);

  // Kuhn cubes, distance to the diagonal plane x = y made of their faces: the front's normal
  // (1, -1, 0) / sqrt 2 is along no edge, so only the planar updates give it exactly.
  GlobalMesh kuhn = unit_box(3, 6);
  mark_faces(kuhn, 5, [](const double* x) { return x[0] == x[1]; });
  Mesh cubes = distribute(kuhn, MPI_COMM_WORLD);
  unified::EikonalDistance diagonal(cubes);
  const auto& e = diagonal.distance({5});
  error = 0.0;
  for (int v = 0; v < cubes.num_vertices(); ++v)
    error = std::max(error, std::abs(e[v] - std::abs(cubes.vertex(v)[0] - cubes.vertex(v)[1]) / std::sqrt(2.0)));
  EXPECT_LT(test::max_over(error), 1e-13);
}

TEST(Eikonal, UnknownGroupsAreNamed) {
  Mesh mesh = distribute(square_with(0.1, {segment}), MPI_COMM_WORLD);
  try {
    unified::minimal_distance(mesh, {77}, {1});
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("Eikonal source facet group(s) with marker(s) 77"), std::string::npos)
        << e.what();
  }
  try {
    unified::minimal_distance(mesh, {1}, {88, 89});
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("target facet group(s) with marker(s) 88, 89"), std::string::npos) << e.what();
  }
}

TEST(Eikonal, CostOfACallOnTwentyThousandVertices) {
  const double h = 0.0076;
  Mesh mesh = distribute(square_with(h, {circle}), MPI_COMM_WORLD);
  unified::EikonalDistance eikonal(mesh);
  const Errors e = errors(mesh, eikonal, circle);
  EXPECT_LT(e.all, 0.15 * h * std::log(1.0 / h));
  const int calls = 10;
  const auto start = std::chrono::steady_clock::now();
  const std::clock_t cpu = std::clock();
  for (int i = 0; i < calls; ++i) eikonal.distance({1});
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() / calls;
  const double seconds = double(std::clock() - cpu) / CLOCKS_PER_SEC / calls;
  if (test::world_rank() == 0)
    std::printf("%lld vertices on %d rank(s): %.1f ms wall, %.1f ms CPU per call, %d rounds\n",
                mesh.num_global_vertices, test::world_size(), 1e3 * wall, 1e3 * seconds, eikonal.rounds());
}
