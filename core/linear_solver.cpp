#include "core/linear_solver.hpp"

#include "core/teko_preconditioner.hpp"
#include "core/umfpack_lu.hpp"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <utility>
#include <vector>

#include <Amesos2.hpp>
#include <BelosLinearProblem.hpp>
#include <BelosSolverFactory.hpp>
#include <BelosTpetraAdapter.hpp>
#include <Ifpack2_Factory.hpp>
#include <Tpetra_ComputeGatherMap.hpp>
#include <MueLu_CreateTpetraPreconditioner.hpp>
#include <Teuchos_Array.hpp>
#include <Teuchos_CommHelpers.hpp>
#include <Teuchos_ParameterList.hpp>
#include <nlohmann/json.hpp>

namespace fsilab {
namespace {

using Teuchos::ParameterList;
using Teuchos::RCP;
using RowMatrix = Tpetra::RowMatrix<la::Scalar, la::LocalOrdinal, la::GlobalOrdinal, la::Node>;
using Ifpack2Preconditioner =
    Ifpack2::Preconditioner<la::Scalar, la::LocalOrdinal, la::GlobalOrdinal, la::Node>;
using MueLuPreconditioner =
    MueLu::TpetraOperator<la::Scalar, la::LocalOrdinal, la::GlobalOrdinal, la::Node>;
using DirectSolver = Amesos2::Solver<la::CrsMatrix, la::MultiVector>;  // on one rank only
using BelosProblem = Belos::LinearProblem<la::Scalar, la::MultiVector, la::Operator>;
using BelosSolver = Belos::SolverManager<la::Scalar, la::MultiVector, la::Operator>;

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

[[noreturn]] void fail(const std::string& what) {
  throw std::runtime_error("linear solver: " + what);
}

// ---------------------------------------------------------------------------------------
// Reading the parameter list. Case files are written by hand (1 for 1.0, "gmres" for
// "GMRES"), so numbers accept any numeric type and choices any letter case; everything
// else is an error that names the key.

const std::vector<std::string> known_keys = {
    "type",       "direct package",  "method",   "tolerance", "max iterations",
    "restart",    "preconditioner",  "preconditioner side",   "fill level",
    "overlap",    "relaxation type", "sweeps",   "damping",   "belos",
    "ifpack2",    "amesos2",         "muelu",    "block sizes", "teko",
    "teko inverse"};

std::string join(const std::vector<std::string>& words) {
  std::string out;
  for (const auto& w : words) out += (out.empty() ? "\"" : ", \"") + w + "\"";
  return out;
}

double get_number(const ParameterList& p, const std::string& key, double fallback) {
  if (!p.isParameter(key)) return fallback;
  const auto& entry = p.getEntry(key);
  if (entry.isType<double>()) return Teuchos::getValue<double>(entry);
  if (entry.isType<int>()) return Teuchos::getValue<int>(entry);
  if (entry.isType<long long>()) return static_cast<double>(Teuchos::getValue<long long>(entry));
  if (entry.isType<float>()) return Teuchos::getValue<float>(entry);
  fail("'" + key + "' must be a number");
}

int get_count(const ParameterList& p, const std::string& key, int fallback, int minimum) {
  if (!p.isParameter(key)) return fallback;
  const double value = get_number(p, key, fallback);
  if (value != std::floor(value) || value < minimum || value > std::numeric_limits<int>::max())
    fail("'" + key + "' must be an integer >= " + std::to_string(minimum));
  return static_cast<int>(value);
}

/// Returns the canonical spelling (the first of a pair) of the choice made under `key`.
std::string get_choice(const ParameterList& p, const std::string& key, const std::string& fallback,
                       const std::vector<std::pair<std::string, std::string>>& choices) {
  std::string value = fallback;
  if (p.isParameter(key)) {
    if (!p.isType<std::string>(key)) fail("'" + key + "' must be a string");
    value = p.get<std::string>(key);
  }
  std::vector<std::string> allowed;
  for (const auto& [canonical, alias] : choices) {
    if (lower(value) == lower(canonical) || (!alias.empty() && lower(value) == lower(alias)))
      return canonical;
    allowed.push_back(canonical);
  }
  fail("'" + key + "' = \"" + value + "\" is not one of " + join(allowed));
}

ParameterList get_sublist(const ParameterList& p, const std::string& key) {
  if (!p.isParameter(key)) return ParameterList(key);
  if (!p.isSublist(key)) fail("'" + key + "' must be a sublist (a map of package parameters)");
  return p.sublist(key);
}

enum class Preconditioner { none, ilu, relaxation, schwarz, muelu, teko };

/// The validated settings; everything a package sees is derived from these.
struct Options {
  bool direct = false;
  std::string direct_package;
  std::string method;  // the facade's spelling: GMRES, BiCGStab, CG
  double tolerance = 1e-8;
  int max_iterations = 1000;
  int restart = 50;
  Preconditioner preconditioner = Preconditioner::ilu;
  std::string preconditioner_name;
  bool right_preconditioning = true;
  int fill_level = 0;
  int overlap = 0;
  std::string relaxation_type;  // Ifpack2's spelling
  int sweeps = 1;
  double damping = 1.0;
  ParameterList belos, ifpack2, amesos2, muelu, teko;
  std::string teko_inverse = "SIMPLEC";
  std::vector<int> block_sizes;  // the interleaved unknowns per node, for Teko
  bool teko_without_blocks = false;  // Teko asked for on a system of one kind of unknown
};

// Amesos2 names we may see on some build; only those that Amesos2::query accepts are offered.
const std::vector<std::string> amesos2_candidates = {
    "KLU2", "Tacho", "Basker", "ShyLUBasker", "SuperLU", "SuperLU_DIST", "SuperLU_MT",
    "UMFPACK", "MUMPS", "PardisoMKL", "LAPACK", "Cholmod", "STRUMPACK"};

// Built, but not usable: a segfault is worse than a clear refusal.
const std::vector<std::pair<std::string, std::string>> amesos2_broken = {
    {"Tacho", "crashes in its numeric factorization (Trilinos 13.2 as built here) beyond "
              "about a thousand rows"}};

std::string checked_direct_package(const ParameterList& p) {
  std::vector<std::pair<std::string, std::string>> available;
  // UMFPACK is called directly (core/umfpack_lu.hpp), whatever Amesos2 was built with.
  available.emplace_back("UMFPACK", "");
  for (const auto& name : amesos2_candidates) {
    if (name == "UMFPACK") continue;
    const bool broken = std::any_of(amesos2_broken.begin(), amesos2_broken.end(),
                                    [&](const auto& b) { return b.first == name; });
    if (!broken && Amesos2::query(name)) available.emplace_back(name, "");
  }
  if (p.isType<std::string>("direct package"))
    for (const auto& [name, why] : amesos2_broken)
      if (lower(p.get<std::string>("direct package")) == lower(name))
        fail("'direct package' = \"" + name + "\" " + why + "; use one of " +
             join([&] {
               std::vector<std::string> names;
               for (const auto& a : available) names.push_back(a.first);
               return names;
             }()));
  return get_choice(p, "direct package", "UMFPACK", available);
}

Options read_options(const ParameterList& p) {
  for (auto it = p.begin(); it != p.end(); ++it) {
    const std::string& key = p.name(it);
    if (std::find(known_keys.begin(), known_keys.end(), key) == known_keys.end())
      fail("unknown key '" + key + "'; known keys are " + join(known_keys));
  }
  Options o;
  o.direct = get_choice(p, "type", "krylov", {{"krylov", "iterative"}, {"direct", ""}}) == "direct";
  o.direct_package = o.direct ? checked_direct_package(p) : "KLU2";
  o.method = get_choice(p, "method", "GMRES", {{"GMRES", ""}, {"BiCGStab", ""}, {"CG", ""}});
  o.tolerance = get_number(p, "tolerance", o.tolerance);
  if (!(o.tolerance > 0.0 && o.tolerance < 1.0)) fail("'tolerance' must lie in (0, 1)");
  o.max_iterations = get_count(p, "max iterations", o.max_iterations, 1);
  o.restart = get_count(p, "restart", o.restart, 1);

  o.preconditioner_name = get_choice(p, "preconditioner", "ILU",
                                     {{"none", ""},
                                      {"ILU", ""},
                                      {"relaxation", ""},
                                      {"block relaxation", ""},
                                      {"block-jacobi-ilu0", ""},
                                      {"MueLu", ""},
                                      {"Teko", ""}});
  const std::string& name = o.preconditioner_name;
  o.preconditioner = name == "none"         ? Preconditioner::none
                     : name == "ILU"        ? Preconditioner::ilu
                     : name == "relaxation" ? Preconditioner::relaxation
                     : name == "MueLu"      ? Preconditioner::muelu
                     : name == "Teko"       ? Preconditioner::teko
                                            : Preconditioner::schwarz;
  o.right_preconditioning =
      get_choice(p, "preconditioner side", "right", {{"right", ""}, {"left", ""}}) == "right";
  o.fill_level = get_count(p, "fill level", 0, 0);
  if (name == "block-jacobi-ilu0" && o.fill_level != 0)
    fail("'fill level' must be 0 for \"block-jacobi-ilu0\"; use \"block relaxation\"");
  o.overlap = get_count(p, "overlap", 0, 0);
  o.relaxation_type = get_choice(p, "relaxation type", "Jacobi",
                                 {{"Jacobi", ""},
                                  {"Symmetric Gauss-Seidel", "SGS"},
                                  {"Gauss-Seidel", "GS"}});
  o.sweeps = get_count(p, "sweeps", 1, 1);
  o.damping = get_number(p, "damping", 1.0);

  o.belos = get_sublist(p, "belos");
  o.ifpack2 = get_sublist(p, "ifpack2");
  o.amesos2 = get_sublist(p, "amesos2");
  o.muelu = get_sublist(p, "muelu");
  o.teko = get_sublist(p, "teko");
  if (p.isParameter("teko inverse")) {
    if (!p.isType<std::string>("teko inverse")) fail("'teko inverse' must be a string (an entry of the 'teko' library)");
    o.teko_inverse = p.get<std::string>("teko inverse");
  }
  if (p.isParameter("block sizes")) {
    if (!p.isType<Teuchos::Array<int>>("block sizes"))
      fail("'block sizes' must be a list of integers, e.g. [2, 1] for (u, v) and p per vertex");
    const auto sizes = p.get<Teuchos::Array<int>>("block sizes");
    if (sizes.size() < 2 || std::any_of(sizes.begin(), sizes.end(), [](int n) { return n < 1; }))
      fail("'block sizes' must list at least two blocks of at least one unknown each");
    o.block_sizes.assign(sizes.begin(), sizes.end());
  }
  return o;
}

// ---------------------------------------------------------------------------------------
// Package parameter lists derived from the options; the expert sublists go on top.

ParameterList belos_parameters(const Options& o) {
  ParameterList p;
  p.set("Convergence Tolerance", o.tolerance);
  p.set("Maximum Iterations", o.max_iterations);
  // The tolerance is relative to ||b||, whatever the initial guess (a Newton or time step
  // passes its previous solution), so that it means what the case file says.
  p.set("Implicit Residual Scaling", std::string("Norm of RHS"));
  if (o.method == "GMRES") {
    p.set("Explicit Residual Scaling", std::string("Norm of RHS"));
    p.set("Num Blocks", o.restart);
    // Belos also stops after 20 restarts by default; let max iterations be the only cap.
    p.set("Maximum Restarts", o.max_iterations / o.restart + 1);
  }
  if (o.method == "CG") {
    // An indefinite (preconditioned) operator is reported as non-convergence, not thrown.
    p.set("Assert Positive Definiteness", false);
  }
  p.setParameters(o.belos);
  return p;
}

std::string belos_name(const std::string& method) {
  if (method == "GMRES") return "PSEUDOBLOCK GMRES";
  if (method == "CG") return "PSEUDOBLOCK CG";
  return "BICGSTAB";
}

std::pair<std::string, ParameterList> ifpack2_setup(const Options& o) {
  ParameterList p;
  std::string type;
  switch (o.preconditioner) {
    case Preconditioner::ilu:
      type = "RILUK";
      p.set("fact: iluk level-of-fill", o.fill_level);
      break;
    case Preconditioner::relaxation:
      type = "RELAXATION";
      p.set("relaxation: type", o.relaxation_type);
      p.set("relaxation: sweeps", o.sweeps);
      p.set("relaxation: damping factor", o.damping);
      break;
    case Preconditioner::schwarz: {
      type = "SCHWARZ";
      p.set("schwarz: overlap level", o.overlap);
      p.set("inner preconditioner name", std::string("RILUK"));
      ParameterList inner;
      inner.set("fact: iluk level-of-fill", o.fill_level);
      p.set("inner preconditioner parameters", inner);
      break;
    }
    default:
      throw std::logic_error("ifpack2_setup: not an Ifpack2 preconditioner");
  }
  p.setParameters(o.ifpack2);
  return {type, p};
}

ParameterList muelu_parameters(const Options& o, int ranks) {
  ParameterList p;
  p.set("verbosity", std::string("none"));  // MueLu prints its hierarchy by default
  // Keep the aggregates and the tentative prolongator for set_operator() calls with the
  // same graph (ALE, Newton): they depend on the graph, not on the values.
  p.set("reuse: type", std::string("tP"));
  if (ranks > 1 && !o.muelu.isParameter("coarse: type")) {
    // MueLu's default coarse solver is Amesos2 KLU2 on the distributed coarse matrix, which
    // is wrong here (see GatheredDirectSolver): CG stalls. Overlapping Schwarz with exact
    // Amesos2 solves per rank stays on its single-process path; a smaller coarse level
    // keeps it close to an exact coarse solve.
    p.set("coarse: type", std::string("SCHWARZ"));
    ParameterList coarse;
    coarse.set("subdomain solver name", std::string("AMESOS2"));
    coarse.set("schwarz: overlap level", 1);
    p.set("coarse: params", coarse);
    p.set("coarse: max size", 500);
  }
  p.setParameters(o.muelu);
  return p;
}

std::string describe(const Options& o) {
  if (o.direct) return "direct " + o.direct_package;
  std::string s = "krylov " + o.method;
  if (o.method == "GMRES") s += "(" + std::to_string(o.restart) + ")";
  switch (o.preconditioner) {
    case Preconditioner::none: return s;
    case Preconditioner::ilu: return s + " + ILU(" + std::to_string(o.fill_level) + ")";
    case Preconditioner::relaxation: return s + " + " + o.relaxation_type;
    case Preconditioner::schwarz:
      return s + " + block Jacobi ILU(" + std::to_string(o.fill_level) + "), overlap " +
             std::to_string(o.overlap);
    case Preconditioner::muelu: return s + " + MueLu";
    case Preconditioner::teko: {
      std::string layout;
      for (int n : o.block_sizes) layout += (layout.empty() ? "" : "+") + std::to_string(n);
      return s + " + Teko " + o.teko_inverse + " (blocks " + layout + ")";
    }
  }
  return s;
}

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

// ---------------------------------------------------------------------------------------

/// Amesos2 13.2 as packaged here solves wrongly once its matrix spans several ranks (KLU2
/// returns a wrong x without a word, Tacho crashes), while its single-process path is right.
/// So the matrix is gathered onto rank 0 here, renumbered 0..N-1 in a matrix on
/// MPI_COMM_SELF, and Amesos2 only ever sees that one. On one rank it costs a copy.
class GatheredDirectSolver {
 public:
  GatheredDirectSolver(std::string package, ParameterList params)
      : package_(std::move(package)), params_(std::move(params)) {}
  /// `same_graph`: keep the gather pattern and Amesos2's symbolic factorization.
  void factor(const RCP<const la::CrsMatrix>& A, bool same_graph);
  void solve(const la::MultiVector& b, la::MultiVector& x) const;

 private:
  /// The gathered matrix in CSR with rows and columns numbered 0..N-1 (rank 0).
  struct SerialCsr {
    std::vector<int> row_begin, columns;
    std::vector<double> values;
  };
  SerialCsr serial_csr(const la::CrsMatrix& gathered) const;
  RCP<la::CrsMatrix> renumbered(const la::CrsMatrix& gathered);
  void throw_if_failed_on_root(const la::Comm& comm, const std::string& why, bool failed) const;

  std::string package_;
  ParameterList params_;
  RCP<const la::Map> gather_map_;  // the rows of A, all on rank 0 (A's communicator)
  RCP<const la::Import> import_;   // row map of A -> gather_map_
  RCP<const la::Map> serial_map_;  // 0..N-1 on MPI_COMM_SELF, rank 0 only
  RCP<DirectSolver> solver_;       // rank 0 only
  std::unique_ptr<UmfpackLU> umfpack_;  // rank 0 only, when package_ is UMFPACK
};

void GatheredDirectSolver::throw_if_failed_on_root(const la::Comm& comm, const std::string& why,
                                                   bool failed) const {
  // Rank 0 alone can fail; the others must hear of it rather than wait in the next collective.
  int flag = failed ? 1 : 0;
  Teuchos::broadcast(comm, 0, &flag);
  if (flag != 0)
    fail(package_ + " failed" + (why.empty() ? std::string(" on rank 0") : ": " + why));
}

void GatheredDirectSolver::factor(const RCP<const la::CrsMatrix>& A, bool same_graph) {
  if (!same_graph || gather_map_.is_null()) {
    if (!A->getRangeMap()->isSameAs(*A->getRowMap()) ||
        !A->getDomainMap()->isSameAs(*A->getRowMap()))
      throw std::invalid_argument(
          "LinearSolver: a direct solve needs the row, range and domain maps to agree");
    gather_map_ = Tpetra::Details::computeGatherMap<la::Map>(A->getRowMap(), Teuchos::null);
    import_ = Teuchos::rcp(new la::Import(A->getRowMap(), gather_map_));
    serial_map_ = Teuchos::null;
    solver_ = Teuchos::null;
  }
  auto gathered =
      Tpetra::importAndFillCompleteCrsMatrix<la::CrsMatrix>(A, *import_, gather_map_, gather_map_);
  std::string why;
  bool failed = false;
  if (A->getComm()->getRank() == 0) {
    try {
      if (package_ == "UMFPACK") {
        SerialCsr csr = serial_csr(*gathered);
        if (!umfpack_ || !same_graph || !umfpack_->analyzed()) {
          umfpack_ = std::make_unique<UmfpackLU>();
          umfpack_->analyze(static_cast<int>(csr.row_begin.size()) - 1, csr.row_begin, csr.columns);
        }
        umfpack_->factor(csr.values.data());
      } else {
      auto serial = renumbered(*gathered);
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
    } catch (const std::exception& e) {
      failed = true;
      why = e.what();
      solver_ = Teuchos::null;
      umfpack_.reset();
    }
  }
  throw_if_failed_on_root(*A->getComm(), why, failed);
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
    serial_map_ = Teuchos::rcp(
        new la::Map(gather_map_->getGlobalNumElements(), 0, la::make_comm(MPI_COMM_SELF)));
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
      if (umfpack_) {
        for (std::size_t c = 0; c < columns; ++c) {
          auto from = b_root.getData(c);
          auto to = x_root.getDataNonConst(c);
          umfpack_->solve(from.getRawPtr(), to.getRawPtr());
        }
      } else {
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
    } catch (const std::exception& e) {
      failed = true;
      why = e.what();
    }
  }
  throw_if_failed_on_root(*b.getMap()->getComm(), why, failed);
  x.doExport(x_root, *import_, Tpetra::INSERT);
}

}  // namespace

// ---------------------------------------------------------------------------------------

struct LinearSolver::Impl {
  Options options;
  RCP<const la::CrsMatrix> matrix;
  const void* graph = nullptr;  // identity of the graph the symbolic setup was made for
  Tpetra::global_size_t num_entries = 0;
  double pending_setup_seconds = 0.0;

  std::unique_ptr<GatheredDirectSolver> direct;
  RCP<Ifpack2Preconditioner> ifpack2;
  RCP<MueLuPreconditioner> muelu;
  std::unique_ptr<TekoPreconditioner> teko;
  RCP<BelosSolver> krylov;

  void setup_direct(const RCP<const la::CrsMatrix>& m, bool same_graph);
  void setup_preconditioner(const RCP<const la::CrsMatrix>& m, bool same_graph, bool same_object);
  RCP<const la::Operator> preconditioner() const;
  void krylov_solve(const la::MultiVector& b, la::MultiVector& x, SolveStats& stats);
};

void LinearSolver::Impl::setup_direct(const RCP<const la::CrsMatrix>& m, bool same_graph) {
  if (!direct)
    direct = std::make_unique<GatheredDirectSolver>(options.direct_package, options.amesos2);
  direct->factor(m, same_graph);
}

void LinearSolver::Impl::setup_preconditioner(const RCP<const la::CrsMatrix>& m, bool same_graph,
                                              bool same_object) {
  switch (options.preconditioner) {
    case Preconditioner::none:
      return;
    case Preconditioner::muelu:
      if (!muelu.is_null() && same_graph) {
        MueLu::ReuseTpetraPreconditioner(Teuchos::rcp_const_cast<la::CrsMatrix>(m), *muelu);
      } else {
        ParameterList params = muelu_parameters(options, m->getComm()->getSize());
        RCP<la::Operator> op = Teuchos::rcp_const_cast<la::CrsMatrix>(m);
        muelu = MueLu::CreateTpetraPreconditioner(op, params);
      }
      return;
    case Preconditioner::teko:
      if (!teko)
        teko = std::make_unique<TekoPreconditioner>(options.block_sizes, options.teko, options.teko_inverse,
                                                    options.fill_level);
      teko->set_operator(m, same_object);
      return;
    default:
      // Ifpack2 drops its symbolic setup whenever the matrix object changes, so only an
      // in-place value change skips initialize().
      if (ifpack2.is_null() || !same_object) {
        auto [type, params] = ifpack2_setup(options);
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

void LinearSolver::Impl::krylov_solve(const la::MultiVector& b, la::MultiVector& x,
                                      SolveStats& stats) {
  auto problem = Teuchos::rcp(new BelosProblem(matrix, Teuchos::rcpFromRef(x),
                                               Teuchos::rcpFromRef(b)));
  if (auto prec = preconditioner(); !prec.is_null()) {
    if (options.right_preconditioning)
      problem->setRightPrec(prec);
    else
      problem->setLeftPrec(prec);
  }
  if (!problem->setProblem()) fail("Belos rejected the linear problem");
  krylov->setProblem(problem);
  try {
    stats.converged = krylov->solve() == Belos::Converged;
    if (!stats.converged)
      stats.message = "Belos " + options.method + " stopped after " +
                      std::to_string(krylov->getNumIters()) + " iterations (max iterations " +
                      std::to_string(options.max_iterations) + ")";
  } catch (const Belos::BelosError& e) {
    // A breakdown (NaN, indefinite operator for CG) is a failed solve, not a crash.
    stats.converged = false;
    stats.message = std::string("Belos ") + options.method + " broke down: " + e.what();
  }
  stats.iterations = krylov->getNumIters();
}

LinearSolver::LinearSolver(const Teuchos::ParameterList& params, std::vector<int> dof_blocks)
    : impl_(std::make_unique<Impl>()) {
  impl_->options = read_options(params);
  Options& o = impl_->options;
  if (o.block_sizes.empty() && dof_blocks.size() >= 2) o.block_sizes = std::move(dof_blocks);
  if (o.preconditioner == Preconditioner::teko && o.block_sizes.empty()) {
    // A system of one kind of unknown (the mesh motion shares the case's solver section)
    // has no blocks to split; ILU(k) is what Teko would apply to its one block.
    o.preconditioner = Preconditioner::ilu;
    o.teko_without_blocks = true;
  }
  if (!impl_->options.direct) {
    Belos::SolverFactory<la::Scalar, la::MultiVector, la::Operator> factory;
    impl_->krylov = factory.create(belos_name(impl_->options.method),
                                   Teuchos::rcp(new ParameterList(belos_parameters(impl_->options))));
  }
}

LinearSolver::~LinearSolver() = default;
LinearSolver::LinearSolver(LinearSolver&&) noexcept = default;
LinearSolver& LinearSolver::operator=(LinearSolver&&) noexcept = default;

void LinearSolver::set_operator(Teuchos::RCP<const la::CrsMatrix> matrix) {
  const auto start = std::chrono::steady_clock::now();
  if (matrix.is_null()) throw std::invalid_argument("LinearSolver::set_operator: null matrix");
  if (!matrix->isFillComplete())
    throw std::invalid_argument("LinearSolver::set_operator: matrix is not fill-complete");
  Impl& s = *impl_;
  const void* graph = matrix->getCrsGraph().get();
  const bool same_graph = !s.matrix.is_null() && graph == s.graph &&
                          matrix->getGlobalNumEntries() == s.num_entries;
  const bool same_object = same_graph && matrix.get() == s.matrix.get();
  // Until the setup below succeeds there is no usable operator: a failed factorization must
  // not leave solve() working with half-built package state.
  s.matrix = Teuchos::null;

  if (s.options.direct)
    s.setup_direct(matrix, same_graph);
  else
    s.setup_preconditioner(matrix, same_graph, same_object);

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
  if (!b.getMap()->isSameAs(*s.matrix->getRangeMap()) ||
      !x.getMap()->isSameAs(*s.matrix->getDomainMap()))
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

  if (s.options.direct) {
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
  const std::string d = describe(impl_->options);
  return impl_->options.teko_without_blocks ? d + " (Teko asked for; this system has one block)" : d;
}

// ---------------------------------------------------------------------------------------

namespace {

template <typename T>
Teuchos::Array<T> array_of(const nlohmann::json& values) {
  Teuchos::Array<T> out;
  for (const auto& v : values) out.push_back(v.get<T>());
  return out;
}

void set_from_json(ParameterList& list, const std::string& key, const nlohmann::json& value,
                   const std::string& path) {
  using Type = nlohmann::json::value_t;
  switch (value.type()) {
    case Type::object:
      for (const auto& [k, v] : value.items()) set_from_json(list.sublist(key), k, v, path + "." + k);
      if (value.empty()) list.sublist(key);
      return;
    case Type::string: list.set(key, value.get<std::string>()); return;
    case Type::boolean: list.set(key, value.get<bool>()); return;
    case Type::number_float: list.set(key, value.get<double>()); return;
    case Type::number_integer:
    case Type::number_unsigned: {
      // Trilinos reads counts as int; a larger integer can only be meant as a number.
      const auto i = value.get<long long>();
      if (value.type() == Type::number_integer && i >= std::numeric_limits<int>::min() &&
          i <= std::numeric_limits<int>::max())
        list.set(key, static_cast<int>(i));
      else if (value.type() == Type::number_unsigned &&
               value.get<unsigned long long>() <= static_cast<unsigned long long>(
                                                      std::numeric_limits<int>::max()))
        list.set(key, static_cast<int>(value.get<unsigned long long>()));
      else
        list.set(key, value.get<double>());
      return;
    }
    case Type::array: {
      auto all = [&](auto pred) { return std::all_of(value.begin(), value.end(), pred); };
      if (value.empty()) fail("'" + path + "': an empty array has no element type");
      if (all([](const auto& v) { return v.is_number_integer(); }))
        list.set(key, array_of<int>(value));
      else if (all([](const auto& v) { return v.is_number(); }))
        list.set(key, array_of<double>(value));
      else if (all([](const auto& v) { return v.is_string(); }))
        list.set(key, array_of<std::string>(value));
      else
        fail("'" + path + "': arrays must hold only numbers or only strings");
      return;
    }
    default:
      fail("'" + path + "': null and binary values have no parameter-list equivalent");
  }
}

}  // namespace

Teuchos::ParameterList solver_parameters_from_json(const nlohmann::json& section) {
  if (!section.is_object()) fail("the solver section must be a map of keys to values");
  ParameterList list("solver");
  for (const auto& [key, value] : section.items()) {
    // "fill_level" is "fill level": a key with spaces cannot be written in a --set path.
    std::string name = key;
    std::replace(name.begin(), name.end(), '_', ' ');
    if (name == key || std::find(known_keys.begin(), known_keys.end(), name) == known_keys.end()) name = key;
    if (list.isParameter(name) || list.isSublist(name)) fail("'" + key + "' is given twice (as '" + name + "' too)");
    set_from_json(list, name, value, key);
  }
  return list;
}

}  // namespace fsilab
