#pragma once
/// Assembly of element kernels into distributed Tpetra matrices and vectors.
///
/// A rank assembles its own cells into the owned + shared rows (Tpetra's FE classes); the
/// closing exchange sums the shared rows into their owners. The sparsity graph of a space is
/// built once and shared by every matrix on that space. Element kernels fill Eigen fixed-size
/// matrices whose dof order is the FunctionSpace's: node-major, components interleaved.

#include "core/function_space.hpp"
#include "core/linalg.hpp"

#include <Eigen/Dense>

#include <cstdint>
#include <vector>

namespace fsilab {

template <int N>
using ElementMatrix = Eigen::Matrix<double, N, N, (N == 1 ? Eigen::ColMajor : Eigen::RowMajor)>;
template <int N>
using ElementVector = Eigen::Matrix<double, N, 1>;

/// Dirichlet data: owned local dof indices (FunctionSpace order) and their values.
struct DirichletBC {
  std::vector<int> dofs;
  std::vector<double> values;
};

class Assembler {
 public:
  explicit Assembler(const FunctionSpace& space);

  const FunctionSpace& space() const { return *space_; }
  int dofs_per_cell() const { return dofs_per_cell_; }

  /// A zero matrix on the space's graph, open for assembly (beginAssembly() called).
  Teuchos::RCP<la::FECrsMatrix> new_matrix() const;
  /// A zero vector on the owned + shared map, open for assembly.
  Teuchos::RCP<la::FEMultiVector> new_rhs() const;

  /// Cell c's dofs in overlap-local numbering (owned + shared map of the space).
  const int* cell_dofs(int c) const { return &cell_dofs_[static_cast<size_t>(c) * dofs_per_cell_]; }

  /// Sum kernel(c, Ae) over the rank's cells into A (which must be open for assembly).
  template <int N, class Kernel>
  void add_cells(la::FECrsMatrix& A, Kernel&& kernel) const;
  /// The same with the matrix optional: without one, the kernel still fills Ae for its own use
  /// (a residual A(w) w - b(w) needs the element matrix, not the global one) and nothing is
  /// summed.
  template <int N, class Kernel>
  void add_cells(la::FECrsMatrix* A, Kernel&& kernel) const;
  /// Sum kernel(c, be) over the rank's cells into b (open for assembly).
  template <int N, class Kernel>
  void add_cells(la::FEMultiVector& b, Kernel&& kernel) const;

  /// Close assembly: shared rows summed into their owners, matrix fill-completed.
  static void finish(la::FECrsMatrix& A);
  /// Close assembly of a right-hand side and return it as a plain vector on the owned map.
  /// An FEMultiVector aliases its owned part inside the owned + shared storage, and solvers
  /// that copy their right-hand side (Belos, Amesos2) copy the wrong part in parallel.
  static Teuchos::RCP<la::Vector> finish(la::FEMultiVector& b);

  /// Impose u = g on the dofs of bc, symmetrically: b -= A g (lifting), then the Dirichlet
  /// rows and columns are zeroed, the diagonal set to 1 and b = g there. A and b assembled.
  static void apply_dirichlet(la::CrsMatrix& A, la::MultiVector& b, const DirichletBC& bc);

  /// Dofs (owned, local) of every node on facets with any of the given markers;
  /// for a vector space only `component` (or all when component < 0).
  std::vector<int> boundary_dofs(const std::vector<int>& markers, int component = -1) const;

 private:
  /// The assembly-mode (owned + shared) local matrix as raw CSR arrays: writing into them
  /// directly skips the per-row lookups and view set-up of Tpetra's sumIntoLocalValues in the
  /// inner loop of every assembly.
  struct LocalCsr {
    const std::size_t* row_begin;
    const int* columns;
    double* values;
  };
  static LocalCsr local_csr(la::FECrsMatrix& A);
  /// Position of column `col` in row `row`: rows are short and sorted, so a bisection then a
  /// few steps beats a hash.
  static std::size_t find_entry(const LocalCsr& csr, int row, int col) {
    std::size_t lo = csr.row_begin[row], hi = csr.row_begin[row + 1];
    while (hi - lo > 8) {
      const std::size_t mid = (lo + hi) / 2;
      if (csr.columns[mid] <= col) lo = mid;
      else hi = mid;
    }
    while (csr.columns[lo] != col) ++lo;
    return lo;
  }
  void sum_into(const LocalCsr& csr, int c, const double* Ae_rowmajor) const {
    const int* dofs = cell_dofs(c);
    const int n = dofs_per_cell_;
    if (!entry_offsets_.empty()) {  // precomputed: no search at all
      const std::uint16_t* offset = &entry_offsets_[static_cast<std::size_t>(c) * n * n];
      for (int i = 0; i < n; ++i) {
        double* row = csr.values + csr.row_begin[dofs[i]];
        for (int j = 0; j < n; ++j) row[offset[i * n + j]] += Ae_rowmajor[i * n + j];
      }
      return;
    }
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j)
        csr.values[find_entry(csr, dofs[i], column_of_dof_[dofs[j]])] += Ae_rowmajor[i * n + j];
  }

  const FunctionSpace* space_;
  int dofs_per_cell_;
  std::vector<int> cell_dofs_;
  std::vector<int> column_of_dof_;  ///< overlap dof -> column of the assembly-mode matrix
  /// For small elements, the offset within its row of every element-matrix entry, cell by
  /// cell: the scatter, which otherwise dominates assembly, then needs no search. Valid for
  /// every matrix of this Assembler, since they all share one static graph. Left empty where
  /// it would cost more memory than it saves time (large element matrices).
  std::vector<std::uint16_t> entry_offsets_;
  Teuchos::RCP<la::FECrsGraph> graph_;
};

// ---------------------------------------------------------------------------------------------

template <int N, class Kernel>
void Assembler::add_cells(la::FECrsMatrix& A, Kernel&& kernel) const {
  ElementMatrix<N> Ae(dofs_per_cell_, dofs_per_cell_);
  const LocalCsr csr = local_csr(A);
  const int ncells = space_->mesh().num_cells();
  for (int c = 0; c < ncells; ++c) {
    Ae.setZero();
    kernel(c, Ae);
    sum_into(csr, c, Ae.data());  // row-major storage
  }
}

template <int N, class Kernel>
void Assembler::add_cells(la::FECrsMatrix* A, Kernel&& kernel) const {
  if (A) {
    add_cells<N>(*A, kernel);
    return;
  }
  ElementMatrix<N> Ae(dofs_per_cell_, dofs_per_cell_);
  const int ncells = space_->mesh().num_cells();
  for (int c = 0; c < ncells; ++c) {
    Ae.setZero();
    kernel(c, Ae);
  }
}

template <int N, class Kernel>
void Assembler::add_cells(la::FEMultiVector& b, Kernel&& kernel) const {
  ElementVector<N> be(dofs_per_cell_);
  auto values = b.getDataNonConst(0);
  const int ncells = space_->mesh().num_cells();
  for (int c = 0; c < ncells; ++c) {
    be.setZero();
    kernel(c, be);
    const int* dofs = cell_dofs(c);
    for (int i = 0; i < dofs_per_cell_; ++i) values[dofs[i]] += be[i];
  }
}

}  // namespace fsilab
