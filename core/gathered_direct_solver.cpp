#include "core/gathered_direct_solver.hpp"

#include "core/collective.hpp"

#include <algorithm>
#include <stdexcept>
#include <utility>

#include <Tpetra_ComputeGatherMap.hpp>

namespace fsilab::linear_solver {

using Teuchos::ParameterList;
using Teuchos::RCP;

void GatheredDirectSolver::throw_if_failed_on_root(const la::Comm& comm, const std::string& why, bool failed) const {
  const std::string error =
      "linear solver: " + package_ + " failed" + (why.empty() ? std::string(" on rank 0") : ": " + why);
  throw_on_every_rank(comm, failed ? error : std::string());
}

void GatheredDirectSolver::factor(const RCP<const la::CrsMatrix>& A, bool same_graph) {
  if (!same_graph || gather_map_.is_null()) {
    if (!A->getRangeMap()->isSameAs(*A->getRowMap()) || !A->getDomainMap()->isSameAs(*A->getRowMap()))
      throw std::invalid_argument("LinearSolver: a direct solve needs the row, range and domain maps to agree");
    gather_map_ = Tpetra::Details::computeGatherMap<la::Map>(A->getRowMap(), Teuchos::null);
    import_ = Teuchos::rcp(new la::Import(A->getRowMap(), gather_map_));
    serial_map_ = Teuchos::null;
    solver_ = Teuchos::null;
  }
  auto gathered = Tpetra::importAndFillCompleteCrsMatrix<la::CrsMatrix>(A, *import_, gather_map_, gather_map_);
  std::string why;
  bool failed = false;
  if (A->getComm()->getRank() == 0) {
    try {
      factor_on_root(*gathered, same_graph);
    } catch (const std::exception& e) {
      failed = true;
      why = e.what();
      solver_ = Teuchos::null;
      umfpack_.reset();
    }
  }
  throw_if_failed_on_root(*A->getComm(), why, failed);
}

void GatheredDirectSolver::factor_on_root(const la::CrsMatrix& gathered, bool same_graph) {
  if (package_ == "UMFPACK") {
    SerialCsr csr = serial_csr(gathered);
    if (!umfpack_ || !same_graph || !umfpack_->analyzed()) {
      umfpack_ = std::make_unique<UmfpackLU>();
      umfpack_->analyze(static_cast<int>(csr.row_begin.size()) - 1, csr.row_begin, csr.columns);
    }
    umfpack_->factor(csr.values.data());
    return;
  }
  auto serial = renumbered(gathered);
  if (solver_.is_null()) {
    solver_ = Amesos2::create<la::CrsMatrix, la::MultiVector>(package_, serial);
    auto params = Teuchos::rcp(new ParameterList("Amesos2"));
    if (params_.numParams() > 0) params->sublist(package_) = params_;
    solver_->setParameters(params);
    solver_->symbolicFactorization();
  } else {
    solver_->setA(serial, Amesos2::SYMBFACT);
  }
  solver_->numericFactorization();
}

GatheredDirectSolver::SerialCsr GatheredDirectSolver::serial_csr(const la::CrsMatrix& gathered) const {
  const auto& columns = *gathered.getColMap();
  const int rows = static_cast<int>(gathered.getNodeNumRows());
  SerialCsr csr;
  csr.row_begin.assign(rows + 1, 0);
  csr.columns.reserve(gathered.getNodeNumEntries());
  csr.values.reserve(gathered.getNodeNumEntries());
  std::vector<std::pair<int, double>> row;
  for (int i = 0; i < rows; ++i) {
    la::CrsMatrix::local_inds_host_view_type cols;
    la::CrsMatrix::values_host_view_type vals;
    gathered.getLocalRowView(i, cols, vals);
    row.clear();
    for (std::size_t k = 0; k < cols.extent(0); ++k)
      row.emplace_back(gather_map_->getLocalElement(columns.getGlobalElement(cols(k))), vals(k));
    std::sort(row.begin(), row.end());
    for (const auto& [c, v] : row) csr.columns.push_back(c), csr.values.push_back(v);
    csr.row_begin[i + 1] = static_cast<int>(csr.columns.size());
  }
  return csr;
}

RCP<la::CrsMatrix> GatheredDirectSolver::renumbered(const la::CrsMatrix& gathered) {
  using LO = la::LocalOrdinal;
  if (serial_map_.is_null())
    serial_map_ = Teuchos::rcp(new la::Map(gather_map_->getGlobalNumElements(), 0, la::make_comm(MPI_COMM_SELF)));
  const SerialCsr csr = serial_csr(gathered);
  Teuchos::ArrayRCP<size_t> offsets(csr.row_begin.size());
  Teuchos::ArrayRCP<LO> indices(csr.columns.size());
  Teuchos::ArrayRCP<la::Scalar> values(csr.values.size());
  std::copy(csr.row_begin.begin(), csr.row_begin.end(), offsets.begin());
  std::copy(csr.columns.begin(), csr.columns.end(), indices.begin());
  std::copy(csr.values.begin(), csr.values.end(), values.begin());
  auto serial = Teuchos::rcp(new la::CrsMatrix(serial_map_, serial_map_, offsets, indices, values));
  serial->expertStaticFillComplete(serial_map_, serial_map_);
  return serial;
}

void GatheredDirectSolver::solve(const la::MultiVector& b, la::MultiVector& x) const {
  const std::size_t columns = b.getNumVectors();
  la::MultiVector b_root(gather_map_, columns, false), x_root(gather_map_, columns);
  b_root.doImport(b, *import_, Tpetra::INSERT);
  std::string why;
  bool failed = false;
  if (b.getMap()->getComm()->getRank() == 0) {
    try {
      solve_on_root(b_root, x_root);
    } catch (const std::exception& e) {
      failed = true;
      why = e.what();
    }
  }
  throw_if_failed_on_root(*b.getMap()->getComm(), why, failed);
  x.doExport(x_root, *import_, Tpetra::INSERT);
}

void GatheredDirectSolver::solve_on_root(const la::MultiVector& b_root, la::MultiVector& x_root) const {
  const std::size_t columns = b_root.getNumVectors();
  if (umfpack_) {
    for (std::size_t c = 0; c < columns; ++c) {
      auto from = b_root.getData(c);
      auto to = x_root.getDataNonConst(c);
      umfpack_->solve(from.getRawPtr(), to.getRawPtr());
    }
    return;
  }
  la::MultiVector b_serial(serial_map_, columns, false), x_serial(serial_map_, columns);
  for (std::size_t c = 0; c < columns; ++c) {
    auto from = b_root.getData(c);
    auto to = b_serial.getDataNonConst(c);
    std::copy(from.begin(), from.end(), to.begin());
  }
  solver_->solve(&x_serial, &b_serial);
  for (std::size_t c = 0; c < columns; ++c) {
    auto from = x_serial.getData(c);
    auto to = x_root.getDataNonConst(c);
    std::copy(from.begin(), from.end(), to.begin());
  }
}

}  // namespace fsilab::linear_solver
