#pragma once
/// The fast marching method on one rank's cells (the Eikonal distance's local solver), for
/// |grad d| = 1 on triangles or tetrahedra, from given start values.
///
/// march(): a binary heap of trial vertices by tentative value; the least is accepted, and each
/// cell around it gives its other vertices the causal update from the cell's accepted vertices
/// (simplex_update.hpp). Causal updates are never below their inputs, so the accepted values
/// come in increasing order and are the one solution of "d_v is its start value or the least
/// causal update of the cells around v" whatever order the start vertices arrive in.
///
/// correct(): where a cell's corner at v is obtuse (two of its edges at v make more than a
/// right angle), the characteristic through v may come through the opposite face from a vertex
/// downwind of v, which the march never uses; a plane front in an unstructured tetrahedral
/// mesh meets that at about a tenth of the vertices. A worklist then lowers each such vertex
/// to the least update over its cells from all their vertices, causal or not (the Hopf–Lax
/// minimum over the opposite faces, Bornemann & Rasch 2006), and revisits the neighbours of
/// every vertex it lowers, until none falls. Where no corner is obtuse the marched values
/// satisfy that already, so the worklist starts from the obtuse corners' vertices only.

#include "core/mesh.hpp"

#include <functional>
#include <limits>
#include <queue>
#include <utility>
#include <vector>

namespace fsilab::unified {

class FastMarching {
 public:
  /// Keeps a reference to `mesh` and learns the cells around each vertex.
  explicit FastMarching(const Mesh& mesh);

  /// Reads the current coordinates (which corners are obtuse): once per solve, before march().
  void begin();

  /// Marches from the vertices `start` (their values in d); lowers d where the causal updates
  /// do, never at `fixed` vertices, and appends the vertices it lowers to `lowered`. Infinite
  /// values are unknown. The march ends at `limit`: the vertices still in the heap then are
  /// beyond it and get infinity back, unknown.
  void march(std::vector<double>& d, const std::vector<char>& fixed, const std::vector<int>& start,
             std::vector<int>& lowered, double limit = std::numeric_limits<double>::infinity());

  /// Lowers d where a non-causal update through an obtuse corner does (see above), starting
  /// from the obtuse corners' vertices in the cells around the `lowered` ones: only there can
  /// a new value have opened a non-causal update.
  /// Values above `limit` are not taken: beyond the march's limit d stays unknown, and a
  /// correction that spread there would make the ranks trade values the march then drops.
  void correct(std::vector<double>& d, const std::vector<char>& fixed, const std::vector<int>& lowered,
               double limit = std::numeric_limits<double>::infinity());

 private:
  void update_around(int a, std::vector<double>& d, const std::vector<char>& fixed);
  /// The update of v from the vertices of cell c with finite values, `accepted` ones only
  /// when `causal` (the march), all of them otherwise (the correction).
  double cell_update(int c, int v, const std::vector<double>& d, bool causal) const;

  const Mesh& mesh_;
  std::vector<int> cell_offsets_, vertex_cells_;  ///< cells around each vertex (CSR)
  std::vector<char> trial_;                       ///< in the heap, not yet accepted
  std::vector<char> obtuse_;                      ///< a vertex with an obtuse corner in a cell
  using Entry = std::pair<double, int>;           ///< (tentative value, vertex)
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> heap_;
};

}  // namespace fsilab::unified
