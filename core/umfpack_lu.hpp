#pragma once
/// Sparse LU by UMFPACK (SuiteSparse's multifrontal solver), for the serial matrices the
/// direct path of the LinearSolver gathers onto rank 0.
///
/// Why not only Amesos2's KLU2: KLU is left-looking without supernodes, which suits circuit
/// matrices; the finite element systems here (fluid, unified continuum) have dense fronts,
/// which UMFPACK's frontal kernels factor with dense BLAS, so the factorization that dominates
/// an FSI run costs less (benchmarks/RESULTS.md, "Notes moved out of the code"). The symbolic
/// analysis is kept while the pattern stays.
///
/// The matrix comes as CSR; UMFPACK reads CSC, so it is handed the CSR arrays as the CSC of
/// A^T and solves the transposed system, which is A x = b.

#include <memory>
#include <vector>

namespace fsilab {

class UmfpackLU {
 public:
  UmfpackLU() = default;
  ~UmfpackLU();
  UmfpackLU(const UmfpackLU&) = delete;
  UmfpackLU& operator=(const UmfpackLU&) = delete;

  /// Symbolic analysis of the pattern (row_begin: n + 1 offsets, columns sorted per row).
  /// The arrays are copied. Throws std::runtime_error with UMFPACK's status.
  void analyze(int n, std::vector<int> row_begin, std::vector<int> columns);
  /// Numeric factorization with these values (same pattern as analyze). Throws if singular.
  void factor(const double* values);
  /// x = A^{-1} b for the last factored values.
  void solve(const double* b, double* x) const;

  bool analyzed() const { return symbolic_ != nullptr; }

 private:
  int n_ = 0;
  std::vector<int> row_begin_, columns_;
  std::vector<double> values_;
  void* symbolic_ = nullptr;
  void* numeric_ = nullptr;
};

}  // namespace fsilab
