#pragma once
/// Exact Euclidean distances between points and straight facets (segments in 2D, triangles in
/// 3D) and between two facets: what the Eikonal distance starts from next to its source, and
/// the geometric answer it is checked against.
///
/// Points have three coordinates; a 2D mesh's points carry z = 0, so that one set of formulas
/// (Ericson, Real-Time Collision Detection, §5.1) serves both dimensions.

#include <array>

namespace fsilab::unified {

using Point = std::array<double, 3>;

/// A straight facet: its first `dim` vertices are used (2 for a segment, 3 for a triangle).
struct Facet {
  std::array<Point, 3> vertex{};
};

/// A distance and the point where it is attained on the second argument.
struct Closest {
  double distance = 0.0;
  Point point{};
};

double norm(const Point& a);
Point operator-(const Point& a, const Point& b);

Closest point_to_segment(const Point& p, const Point& a, const Point& b);
Closest point_to_triangle(const Point& p, const Point& a, const Point& b, const Point& c);

/// The closest pair of points of two segments; segments that cross are at distance 0.
struct SegmentPair {
  double distance = 0.0;
  Point on_first{}, on_second{};
};
SegmentPair segment_to_segment(const Point& a0, const Point& a1, const Point& b0, const Point& b1);

/// Distance from a point to a facet of a dim-dimensional mesh (a segment or a triangle).
Closest point_to_facet(int dim, const Point& p, const Facet& f);

/// Distance between two facets, the point on `b`. Segments: exact, crossing ones included.
/// Triangles: the minimum over the vertex–triangle and edge–edge pairs, which is the distance
/// of two triangles that do not cross (crossing ones give that minimum, not 0).
Closest facet_to_facet(int dim, const Facet& a, const Facet& b);

}  // namespace fsilab::unified
