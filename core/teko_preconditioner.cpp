#include "core/teko_preconditioner.hpp"

#include <Stratimikos_DefaultLinearSolverBuilder.hpp>
#include <Stratimikos_MueLuHelpers.hpp>
#include <Teko_InverseLibrary.hpp>
#include <Teuchos_AbstractFactoryStd.hpp>
#include <Thyra_Ifpack2PreconditionerFactory.hpp>
#include <Teko_StridedTpetraOperator.hpp>
#include <Teko_TpetraInverseFactoryOperator.hpp>
#include <Teuchos_ParameterList.hpp>

#include <numeric>
#include <stdexcept>

namespace fsilab {

using Teuchos::ParameterList;
using Teuchos::RCP;

namespace {

// SIMPLEC for a stabilized P1-P1 saddle point: the GLS pressure block C is nonzero, so the
// explicit Schur complement C - B diag(F)^-1 B^T is a usable pressure operator without a
// separate pressure Laplacian, and ILU(k) suffices for both blocks on the meshes of this
// project. The row-sum diagonal (SIMPLEC rather than SIMPLE) keeps the convection's
// off-diagonal weight in diag(F).
ParameterList default_library(int fill_level, int velocity_components) {
  ParameterList library;
  ParameterList& ilu = library.sublist("ILU");
  ilu.set("Type", std::string("Ifpack2"));
  ilu.set("Prec Type", std::string("RILUK"));
  ilu.sublist("Ifpack2 Settings").set("fact: iluk level-of-fill", fill_level);
  const auto simplec_with = [&](const char* name, const char* velocity, const char* pressure) {
    ParameterList& entry = library.sublist(name);
    entry.set("Type", std::string("NS SIMPLE"));
    entry.set("Inverse Velocity Type", std::string(velocity));
    entry.set("Inverse Pressure Type", std::string(pressure));
    entry.set("Explicit Velocity Inverse Type", std::string("AbsRowSum"));
    entry.set("Alpha", 0.9);
  };
  simplec_with("SIMPLEC", "ILU", "ILU");

  // The scalable variant: one AMG V-cycle per block, whose iterations stay nearly flat under
  // refinement where ILU's grow with 1/h (benchmarks/RESULTS.md, "3D at scale"). Unsmoothed
  // aggregation, because smoothed aggregation's prolongator damping needs the spectral radius
  // of D^-1 A, which the unified continuum's velocity block does not give a finite value for
  // (the 3D valve's leaflets); unsmoothed is also the fewer iterations on the pipe (46
  // against 68 per solve at 232,716 dofs). Gauss-Seidel smoothing with tiny diagonals
  // guarded, for the same blocks.
  // "SIMPLEC-SA" keeps smoothed aggregation for the systems where it works: its iterations
  // grow less on FSI3 (1.31 and 1.07 per refinement against 1.50 and 1.39).
  const auto amg = [&](const char* name, int equations, const char* algorithm) {
    ParameterList& entry = library.sublist(name);
    entry.set("Type", std::string("MueLu"));
    entry.set("number of equations", equations);
    entry.set("verbosity", std::string("none"));
    entry.set("multigrid algorithm", std::string(algorithm));
    entry.set("smoother: type", std::string("RELAXATION"));
    ParameterList& smoother = entry.sublist("smoother: params");
    smoother.set("relaxation: type", std::string("Symmetric Gauss-Seidel"));
    smoother.set("relaxation: sweeps", 1);
    smoother.set("relaxation: fix tiny diagonal entries", true);
    entry.set("coarse: max size", 1000);
    entry.set("aggregation: drop tol", 0.02);
    // A Jacobian on the same graph (the next chord refresh, the next step) keeps the
    // aggregates: with the graph fixed, a rebuild is then only the Galerkin products and the
    // smoothers, not the aggregation.
    entry.set("reuse: type", std::string("tP"));
    // Amesos2's distributed coarse solve is wrong as packaged (core/linear_solver.hpp);
    // overlapping Schwarz with exact per-rank solves is exact on one rank and close on more.
    entry.set("coarse: type", std::string("SCHWARZ"));
    entry.sublist("coarse: params").set("subdomain solver name", std::string("AMESOS2"));
    entry.sublist("coarse: params").set("schwarz: overlap level", 1);
  };
  amg("AMG velocity", velocity_components, "unsmoothed");
  amg("AMG pressure", 1, "unsmoothed");
  amg("SA velocity", velocity_components, "sa");
  amg("SA pressure", 1, "sa");
  simplec_with("SIMPLEC-AMG", "AMG velocity", "AMG pressure");
  simplec_with("SIMPLEC-SA", "SA velocity", "SA pressure");
  return library;
}

/// Stratimikos with Ifpack2 and MueLu registered, so that a library entry may say Type:
/// Ifpack2 or Type: MueLu (Teko's own builder knows Ifpack2 only).
RCP<Stratimikos::DefaultLinearSolverBuilder> solver_builder() {
  auto builder = Teuchos::rcp(new Stratimikos::DefaultLinearSolverBuilder);
  using Factory = Thyra::PreconditionerFactoryBase<double>;
  builder->setPreconditioningStrategyFactory(
      Teuchos::abstractFactoryStd<Factory, Thyra::Ifpack2PreconditionerFactory<la::CrsMatrix>>(), "Ifpack2");
  Stratimikos::enableMueLu<la::LocalOrdinal, la::GlobalOrdinal, la::Node>(*builder);
  return builder;
}

}  // namespace

struct TekoPreconditioner::Impl {
  std::vector<int> blocks;
  RCP<Teko::InverseFactory> inverse;
  RCP<Teko::TpetraHelpers::StridedTpetraOperator> strided;
  RCP<Teko::TpetraHelpers::InverseFactoryOperator> preconditioner;
};

TekoPreconditioner::TekoPreconditioner(std::vector<int> blocks, const ParameterList& library,
                                       const std::string& inverse, int fill_level)
    : impl_(std::make_unique<Impl>()) {
  impl_->blocks = std::move(blocks);
  ParameterList entries = default_library(fill_level, impl_->blocks.empty() ? 1 : impl_->blocks.front());
  // A case's entry replaces the default of its name whole (setParameters would merge the two,
  // leaving keys of the default's Type in an entry of another Type).
  for (auto it = library.begin(); it != library.end(); ++it) {
    const std::string& name = library.name(it);
    if (!library.isSublist(name))
      throw std::runtime_error("solver: 'teko' entry \"" + name +
                               "\" must be a sublist (an inverse-library entry with a Type)");
    if (entries.isParameter(name)) entries.remove(name);
    entries.set(name, library.sublist(name));
  }
  if (!entries.isSublist(inverse)) {
    std::string names;
    for (auto it = entries.begin(); it != entries.end(); ++it) names += (names.empty() ? "" : ", ") + entries.name(it);
    throw std::runtime_error("solver: 'teko inverse' \"" + inverse +
                             "\" is not an entry of the Teko library; its entries are " + names);
  }
  try {
    impl_->inverse = Teko::InverseLibrary::buildFromParameterList(entries, solver_builder())->getInverseFactory(inverse);
  } catch (const std::exception& e) {
    throw std::runtime_error("solver: Teko rejected the inverse library (entry \"" + inverse + "\"): " + e.what());
  }
}

TekoPreconditioner::~TekoPreconditioner() = default;

void TekoPreconditioner::set_operator(const RCP<const la::CrsMatrix>& matrix, bool same_graph, bool same_object) {
  Impl& s = *impl_;
  const int per_node = std::accumulate(s.blocks.begin(), s.blocks.end(), 0);
  if (matrix->getNodeNumRows() % per_node != 0)
    throw std::runtime_error("solver: the Teko block layout has " + std::to_string(per_node) +
                             " unknowns per node, but a rank owns " + std::to_string(matrix->getNodeNumRows()) +
                             " rows, not a multiple of it");
  // Teko copies the matrix into its blocks. On the same graph the blocks are refreshed (a
  // new matrix object needs its content replaced) and the inverse is rebuilt on Teko's kept
  // state, where each block's inverse may reuse what depends on the graph only.
  if (s.strided.is_null() || !same_graph) {
    s.strided = Teuchos::rcp(new Teko::TpetraHelpers::StridedTpetraOperator(s.blocks, matrix));
    s.preconditioner = Teuchos::rcp(new Teko::TpetraHelpers::InverseFactoryOperator(s.inverse));
    s.preconditioner->buildInverseOperator(Teuchos::rcp_static_cast<const la::Operator>(s.strided));
    return;
  }
  if (same_object) s.strided->RebuildOps();
  else s.strided->SetContent(s.blocks, matrix);
  s.preconditioner->rebuildInverseOperator(Teuchos::rcp_static_cast<const la::Operator>(s.strided));
}

RCP<const la::Operator> TekoPreconditioner::op() const { return impl_->preconditioner; }

}  // namespace fsilab
