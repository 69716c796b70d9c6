#pragma once
/// The fast marching method's local solve on a simplex: the arrival time at a vertex x from
/// k = 1..3 vertices y_i whose values d_i are known (an edge, a triangle, or a tetrahedron's
/// face), for |grad d| = 1.
///
/// The front is planar over the simplex (x, y_1 .. y_k): the linear d with d(y_i) = d_i and
/// |grad d| = 1 within the simplex's span gives d(x) = T, the larger root of a quadratic. It
/// is taken when it is upwind and causal: the characteristic through x comes from inside the
/// face (-grad d in the cone of the edges y_i - x) and T >= max d_i (the front reaches x after
/// the face's vertices, which keeps the marching order). Otherwise the least value over the
/// face's own faces is taken, down to the edge updates d_i + |y_i - x|. This is the Hopf–Lax
/// minimum of d(P) + |x - P| over points P of the face where the front is causal, and exact
/// for linear distance fields (plane fronts) wherever the upwind face is known.

#include "unified/facet_distance.hpp"

namespace fsilab::unified {

/// Arrival time at x from the k known vertices y with values d (k = 1, 2 or 3).
double simplex_update(const Point& x, int k, const Point* y, const double* d, bool causal = true);

}  // namespace fsilab::unified
