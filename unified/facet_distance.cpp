#include "unified/facet_distance.hpp"

#include <algorithm>
#include <cmath>

namespace fsilab::unified {

namespace {

double dot(const Point& a, const Point& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

/// a + s b
Point along(const Point& a, double s, const Point& b) { return {a[0] + s * b[0], a[1] + s * b[1], a[2] + s * b[2]}; }

double clamp01(double s) { return std::clamp(s, 0.0, 1.0); }

Closest at(const Point& p, const Point& q) { return {norm(p - q), q}; }

/// The closest point of triangle abc to p, by the Voronoi region of p (Ericson §5.1.5).
Point closest_on_triangle(const Point& p, const Point& a, const Point& b, const Point& c) {
  const Point ab = b - a, ac = c - a, ap = p - a;
  const double d1 = dot(ab, ap), d2 = dot(ac, ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const Point bp = p - b;
  const double d3 = dot(ab, bp), d4 = dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return along(a, d1 / (d1 - d3), ab);
  const Point cp = p - c;
  const double d5 = dot(ab, cp), d6 = dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return along(a, d2 / (d2 - d6), ac);
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0) return along(b, (d4 - d3) / ((d4 - d3) + (d5 - d6)), c - b);
  const double scale = 1.0 / (va + vb + vc);
  return along(along(a, vb * scale, ab), vc * scale, ac);
}

void keep_closer(Closest& best, const Closest& candidate) {
  if (candidate.distance < best.distance) best = candidate;
}

}  // namespace

double norm(const Point& a) { return std::sqrt(dot(a, a)); }

Point operator-(const Point& a, const Point& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }

Closest point_to_segment(const Point& p, const Point& a, const Point& b) {
  const Point ab = b - a;
  const double length2 = dot(ab, ab);
  const double s = length2 > 0 ? clamp01(dot(p - a, ab) / length2) : 0.0;
  return at(p, along(a, s, ab));
}

Closest point_to_triangle(const Point& p, const Point& a, const Point& b, const Point& c) {
  return at(p, closest_on_triangle(p, a, b, c));
}

SegmentPair segment_to_segment(const Point& a0, const Point& a1, const Point& b0, const Point& b1) {
  // Ericson §5.1.9: minimize |a0 + s da - b0 - t db| over the unit square, clamping in turn.
  const Point da = a1 - a0, db = b1 - b0, r = a0 - b0;
  const double a = dot(da, da), e = dot(db, db), f = dot(db, r);
  double s = 0.0, t = 0.0;
  if (a <= 0 && e > 0) {
    t = clamp01(f / e);
  } else if (a > 0) {
    const double c = dot(da, r);
    if (e <= 0) {
      s = clamp01(-c / a);
    } else {
      const double b = dot(da, db), denominator = a * e - b * b;
      s = denominator > 0 ? clamp01((b * f - c * e) / denominator) : 0.0;
      t = (b * s + f) / e;
      if (t < 0) t = 0.0, s = clamp01(-c / a);
      else if (t > 1) t = 1.0, s = clamp01((b - c) / a);
    }
  }
  SegmentPair pair{0.0, along(a0, s, da), along(b0, t, db)};
  pair.distance = norm(pair.on_first - pair.on_second);
  return pair;
}

Closest point_to_facet(int dim, const Point& p, const Facet& f) {
  const auto& v = f.vertex;
  return dim == 2 ? point_to_segment(p, v[0], v[1]) : point_to_triangle(p, v[0], v[1], v[2]);
}

Closest facet_to_facet(int dim, const Facet& a, const Facet& b) {
  if (dim == 2) {
    const SegmentPair pair = segment_to_segment(a.vertex[0], a.vertex[1], b.vertex[0], b.vertex[1]);
    return {pair.distance, pair.on_second};
  }
  Closest best = point_to_facet(dim, a.vertex[0], b);
  for (int i = 0; i < 3; ++i) {
    keep_closer(best, point_to_facet(dim, a.vertex[i], b));
    keep_closer(best, {point_to_facet(dim, b.vertex[i], a).distance, b.vertex[i]});
    for (int j = 0; j < 3; ++j) {
      const SegmentPair pair =
          segment_to_segment(a.vertex[i], a.vertex[(i + 1) % 3], b.vertex[j], b.vertex[(j + 1) % 3]);
      keep_closer(best, {pair.distance, pair.on_second});
    }
  }
  return best;
}

}  // namespace fsilab::unified
