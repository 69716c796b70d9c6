#pragma once
/// Internal to the linear-solver facade: the direct solve. Amesos2 13.2 as packaged here
/// solves wrongly once its matrix spans several ranks (KLU2 returns a wrong x without a word,
/// Tacho crashes), while its single-process path is right. So the matrix is gathered onto
/// rank 0, renumbered 0..N-1 in a matrix on MPI_COMM_SELF, and factored there, by UMFPACK
/// (core/umfpack_lu.hpp) or by Amesos2 on that one-rank matrix. On one rank it costs a copy.

#include "core/linalg.hpp"
#include "core/umfpack_lu.hpp"

#include <memory>
#include <string>
#include <vector>

#include <Amesos2.hpp>
#include <Teuchos_ParameterList.hpp>

namespace fsilab::linear_solver {

class GatheredDirectSolver {
 public:
  /// `package`: "UMFPACK" or an Amesos2 solver name; `params`: its Amesos2 sublist.
  GatheredDirectSolver(std::string package, Teuchos::ParameterList params)
      : package_(std::move(package)), params_(std::move(params)) {}
  /// Collective. `same_graph`: keep the gather pattern and the symbolic factorization.
  void factor(const Teuchos::RCP<const la::CrsMatrix>& A, bool same_graph);
  /// Collective: x = A^-1 b for every column.
  void solve(const la::MultiVector& b, la::MultiVector& x) const;

 private:
  using DirectSolver = Amesos2::Solver<la::CrsMatrix, la::MultiVector>;  // on one rank only

  /// The gathered matrix in CSR with rows and columns numbered 0..N-1 (rank 0).
  struct SerialCsr {
    std::vector<int> row_begin, columns;
    std::vector<double> values;
  };
  SerialCsr serial_csr(const la::CrsMatrix& gathered) const;
  Teuchos::RCP<la::CrsMatrix> renumbered(const la::CrsMatrix& gathered);
  void factor_on_root(const la::CrsMatrix& gathered, bool same_graph);
  void solve_on_root(const la::MultiVector& b_root, la::MultiVector& x_root) const;
  /// Rank 0 alone can fail; the others must hear of it rather than wait in the next collective.
  void throw_if_failed_on_root(const la::Comm& comm, const std::string& why, bool failed) const;

  std::string package_;
  Teuchos::ParameterList params_;
  Teuchos::RCP<const la::Map> gather_map_;  // the rows of A, all on rank 0 (A's communicator)
  Teuchos::RCP<const la::Import> import_;   // row map of A -> gather_map_
  Teuchos::RCP<const la::Map> serial_map_;  // 0..N-1 on MPI_COMM_SELF, rank 0 only
  Teuchos::RCP<DirectSolver> solver_;       // rank 0 only
  std::unique_ptr<UmfpackLU> umfpack_;      // rank 0 only, when package_ is UMFPACK
};

}  // namespace fsilab::linear_solver
