#pragma once
/// A Teko block preconditioner for a system whose unknowns are interleaved per node, e.g.
/// (u, v, p) at every vertex of a P1-P1 flow or unified-continuum discretization. Teko
/// splits the matrix into blocks by the layout (here {2, 1}: velocity, then pressure) and
/// applies a block factorization such as SIMPLEC: an approximate velocity inverse, and an
/// approximate inverse of the explicit Schur complement S = C - B diag(F)^-1 B^T.
///
/// The default library holds one entry, "SIMPLEC" (Teko's "NS SIMPLE" with the absolute
/// row-sum diagonal, alpha 0.9, Ifpack2 ILU(k) for both blocks); a case may add or replace
/// entries with Teko's own parameter names and pick one by name. Teko stays behind a pimpl:
/// its Thyra templates are costly to compile.

#include "core/linalg.hpp"

#include <memory>
#include <string>
#include <vector>

namespace Teuchos {
class ParameterList;
}

namespace fsilab {

class TekoPreconditioner {
 public:
  /// `blocks`: unknowns per node of each block, in their interleaved order ({2, 1} in 2D);
  /// `library`: Teko inverse-library entries over the defaults; `inverse`: the entry used;
  /// `fill_level`: the ILU(k) of the default entry's blocks. Throws for an unknown entry.
  TekoPreconditioner(std::vector<int> blocks, const Teuchos::ParameterList& library, const std::string& inverse,
                     int fill_level);
  ~TekoPreconditioner();

  /// Builds the preconditioner for `matrix`. On the graph of the last one (`same_graph`)
  /// Teko rebuilds on its kept state, from the blocks it already extracted where the values
  /// changed in place (`same_object`).
  void set_operator(const Teuchos::RCP<const la::CrsMatrix>& matrix, bool same_graph, bool same_object);

  /// The preconditioner as an operator (an approximation of the inverse), for Belos.
  Teuchos::RCP<const la::Operator> op() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace fsilab
