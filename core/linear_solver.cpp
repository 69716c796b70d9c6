#include "core/linear_solver.hpp"

#include "core/gathered_direct_solver.hpp"
#include "core/linear_solver_options.hpp"
#include "core/linear_solver_packages.hpp"
#include "core/mumps_lu.hpp"
#include "core/stopwatch.hpp"
#include "core/teko_preconditioner.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <utility>
#include <vector>

#include <BelosLinearProblem.hpp>
#include <BelosSolverFactory.hpp>
#include <BelosTpetraAdapter.hpp>
#include <Ifpack2_Factory.hpp>
#include <MueLu_CreateTpetraPreconditioner.hpp>
#include <Teuchos_ParameterList.hpp>

namespace fsilab {

using linear_solver::fail;
using linear_solver::GatheredDirectSolver;
using linear_solver::Options;
using linear_solver::Preconditioner;

namespace {

using Teuchos::ParameterList;
using Teuchos::RCP;
using RowMatrix = Tpetra::RowMatrix<la::Scalar, la::LocalOrdinal, la::GlobalOrdinal, la::Node>;
using Ifpack2Preconditioner = Ifpack2::Preconditioner<la::Scalar, la::LocalOrdinal, la::GlobalOrdinal, la::Node>;
using MueLuPreconditioner = MueLu::TpetraOperator<la::Scalar, la::LocalOrdinal, la::GlobalOrdinal, la::Node>;
using BelosProblem = Belos::LinearProblem<la::Scalar, la::MultiVector, la::Operator>;
using BelosSolver = Belos::SolverManager<la::Scalar, la::MultiVector, la::Operator>;

/// max over columns of ||b - A x|| / ||b|| (columns with b = 0 count ||r||).
double relative_residual(const la::CrsMatrix& A, const la::MultiVector& b, const la::MultiVector& x,
                         const std::vector<double>& b_norms) {
  la::MultiVector r(b, Teuchos::Copy);
  A.apply(x, r, Teuchos::NO_TRANS, -1.0, 1.0);
  std::vector<double> r_norms(b.getNumVectors());
  r.norm2(Teuchos::ArrayView<double>(r_norms));
  double worst = 0.0;
  for (std::size_t j = 0; j < r_norms.size(); ++j) {
    const double rel = b_norms[j] > 0.0 ? r_norms[j] / b_norms[j] : r_norms[j];
    if (!(rel <= worst)) worst = rel;  // lets a NaN through
  }
  return worst;
}

}  // namespace

struct LinearSolver::Impl {
  Options options;
  RCP<const la::CrsMatrix> matrix;
  const void* graph = nullptr;  // identity of the graph the symbolic setup was made for
  Tpetra::global_size_t num_entries = 0;
  double pending_setup_seconds = 0.0;

  std::unique_ptr<GatheredDirectSolver> direct;
  std::unique_ptr<MumpsLU> mumps;
  RCP<Ifpack2Preconditioner> ifpack2;
  RCP<MueLuPreconditioner> muelu;
  std::unique_ptr<TekoPreconditioner> teko;
  RCP<BelosSolver> krylov;
  int dim = 0;  // of the system's domain; 0: not known

  /// The packages' objects for the options as they stand (after "auto" is resolved).
  void configure();

  void setup_direct(const RCP<const la::CrsMatrix>& m, bool same_graph);
  void setup_preconditioner(const RCP<const la::CrsMatrix>& m, bool same_graph, bool same_object);
  RCP<const la::Operator> preconditioner() const;
  void krylov_solve(const la::MultiVector& b, la::MultiVector& x, SolveStats& stats);
};

void LinearSolver::Impl::setup_direct(const RCP<const la::CrsMatrix>& m, bool same_graph) {
  if (options.direct_package == "MUMPS") {
    if (!mumps) mumps = std::make_unique<MumpsLU>(la::raw_comm(*m->getComm()));
    mumps->factor(*m, same_graph);
    return;
  }
  if (!direct) direct = std::make_unique<GatheredDirectSolver>(options.direct_package, options.amesos2);
  direct->factor(m, same_graph);
}

void LinearSolver::Impl::setup_preconditioner(const RCP<const la::CrsMatrix>& m, bool same_graph, bool same_object) {
  switch (options.preconditioner) {
    case Preconditioner::none:
      return;
    case Preconditioner::muelu:
      if (!muelu.is_null() && same_graph) {
        MueLu::ReuseTpetraPreconditioner(Teuchos::rcp_const_cast<la::CrsMatrix>(m), *muelu);
      } else {
        ParameterList params = linear_solver::muelu_parameters(options, m->getComm()->getSize());
        RCP<la::Operator> op = Teuchos::rcp_const_cast<la::CrsMatrix>(m);
        muelu = MueLu::CreateTpetraPreconditioner(op, params);
      }
      return;
    case Preconditioner::teko:
      if (!teko)
        teko = std::make_unique<TekoPreconditioner>(options.block_sizes, options.teko, options.teko_inverse,
                                                    options.fill_level);
      teko->set_operator(m, same_graph, same_object);
      return;
    default:
      // Ifpack2 drops its symbolic setup whenever the matrix object changes, so only an
      // in-place value change skips initialize().
      if (ifpack2.is_null() || !same_object) {
        auto [type, params] = linear_solver::ifpack2_setup(options);
        ifpack2 = Ifpack2::Factory::create<RowMatrix>(type, RCP<const RowMatrix>(m));
        ifpack2->setParameters(params);
        ifpack2->initialize();
      }
      ifpack2->compute();
      return;
  }
}

RCP<const la::Operator> LinearSolver::Impl::preconditioner() const {
  if (!ifpack2.is_null()) return ifpack2;
  if (!muelu.is_null()) return muelu;
  if (teko) return teko->op();
  return Teuchos::null;
}

void LinearSolver::Impl::krylov_solve(const la::MultiVector& b, la::MultiVector& x, SolveStats& stats) {
  auto problem = Teuchos::rcp(new BelosProblem(matrix, Teuchos::rcpFromRef(x), Teuchos::rcpFromRef(b)));
  if (auto prec = preconditioner(); !prec.is_null()) {
    if (options.right_preconditioning) problem->setRightPrec(prec);
    else problem->setLeftPrec(prec);
  }
  if (!problem->setProblem()) fail("Belos rejected the linear problem");
  krylov->setProblem(problem);
  try {
    stats.converged = krylov->solve() == Belos::Converged;
    if (!stats.converged)
      stats.message = "Belos " + options.method + " stopped after " + std::to_string(krylov->getNumIters()) +
                      " iterations (max iterations " + std::to_string(options.max_iterations) + ")";
  } catch (const Belos::BelosError& e) {
    // A breakdown (NaN, indefinite operator for CG) is a failed solve, not a crash.
    stats.converged = false;
    stats.message = std::string("Belos ") + options.method + " broke down: " + e.what();
  }
  stats.iterations = krylov->getNumIters();
}

LinearSolver::LinearSolver(const Teuchos::ParameterList& params, std::vector<int> dof_blocks, int dim)
    : impl_(std::make_unique<Impl>()) {
  impl_->options = linear_solver::read_options(params);
  Options& o = impl_->options;
  if (o.block_sizes.empty() && dof_blocks.size() >= 2) o.block_sizes = std::move(dof_blocks);
  impl_->dim = dim > 0 ? dim : o.block_sizes.size() >= 2 ? o.block_sizes.front() : 0;
  if (!o.automatic) impl_->configure();
}

void LinearSolver::Impl::configure() {
  Options& o = options;
  if (o.preconditioner == Preconditioner::teko && o.block_sizes.empty()) {
    // A system of one kind of unknown (the mesh motion shares the case's solver section)
    // has no blocks to split; ILU(k) is what Teko would apply to its one block.
    o.preconditioner = Preconditioner::ilu;
    o.teko_without_blocks = true;
  }
  if (!o.direct) {
    Belos::SolverFactory<la::Scalar, la::MultiVector, la::Operator> factory;
    krylov = factory.create(linear_solver::belos_name(o.method),
                            Teuchos::rcp(new ParameterList(linear_solver::belos_parameters(o))));
  }
}

LinearSolver::~LinearSolver() = default;
LinearSolver::LinearSolver(LinearSolver&&) noexcept = default;
LinearSolver& LinearSolver::operator=(LinearSolver&&) noexcept = default;

void LinearSolver::plan(long long rows) {
  if (!impl_->options.automatic) return;
  linear_solver::resolve(impl_->options, rows, impl_->dim);
  impl_->configure();
}

void LinearSolver::set_operator(Teuchos::RCP<const la::CrsMatrix> matrix) {
  const auto start = std::chrono::steady_clock::now();
  if (matrix.is_null()) throw std::invalid_argument("LinearSolver::set_operator: null matrix");
  if (!matrix->isFillComplete()) throw std::invalid_argument("LinearSolver::set_operator: matrix is not fill-complete");
  Impl& s = *impl_;
  const void* graph = matrix->getCrsGraph().get();
  const bool same_graph = !s.matrix.is_null() && graph == s.graph && matrix->getGlobalNumEntries() == s.num_entries;
  const bool same_object = same_graph && matrix.get() == s.matrix.get();
  // Until the setup below succeeds there is no usable operator: a failed factorization must
  // not leave solve() working with half-built package state.
  s.matrix = Teuchos::null;
  plan(static_cast<long long>(matrix->getGlobalNumRows()));

  if (s.options.direct) s.setup_direct(matrix, same_graph);
  else s.setup_preconditioner(matrix, same_graph, same_object);

  s.matrix = matrix;
  s.graph = graph;
  s.num_entries = matrix->getGlobalNumEntries();
  s.pending_setup_seconds += seconds_since(start);
}

SolveStats LinearSolver::solve(const la::MultiVector& b, la::MultiVector& x) {
  Impl& s = *impl_;
  if (s.matrix.is_null()) throw std::logic_error("LinearSolver::solve: set_operator() first");
  if (b.getNumVectors() != x.getNumVectors())
    throw std::invalid_argument("LinearSolver::solve: b and x have different column counts");
  if (!b.getMap()->isSameAs(*s.matrix->getRangeMap()) || !x.getMap()->isSameAs(*s.matrix->getDomainMap()))
    throw std::invalid_argument("LinearSolver::solve: vector maps do not match the matrix");

  const auto start = std::chrono::steady_clock::now();
  SolveStats stats;
  stats.setup_seconds = s.pending_setup_seconds;
  s.pending_setup_seconds = 0.0;

  std::vector<double> b_norms(b.getNumVectors());
  b.norm2(Teuchos::ArrayView<double>(b_norms));
  if (std::all_of(b_norms.begin(), b_norms.end(), [](double n) { return n == 0.0; })) {
    // Belos would divide by ||b|| = 0; the answer is known.
    x.putScalar(0.0);
    stats.converged = true;
    stats.solve_seconds = seconds_since(start);
    return stats;
  }

  if (s.mumps) {
    s.mumps->solve(b, x);
  } else if (s.options.direct) {
    s.direct->solve(b, x);
  } else {
    s.krylov_solve(b, x, stats);
  }
  stats.relative_residual = relative_residual(*s.matrix, b, x, b_norms);
  if (s.options.direct) {
    stats.converged = std::isfinite(stats.relative_residual);
    if (!stats.converged) stats.message = s.options.direct_package + " gave a non-finite solution";
  } else if (!std::isfinite(stats.relative_residual)) {
    stats.converged = false;
    stats.message = "non-finite residual after " + s.options.method;
  }
  stats.solve_seconds = seconds_since(start);
  return stats;
}

std::string LinearSolver::description() const {
  const std::string d = linear_solver::describe(impl_->options);
  return impl_->options.teko_without_blocks ? d + " (Teko asked for; this system has one block)" : d;
}

}  // namespace fsilab
