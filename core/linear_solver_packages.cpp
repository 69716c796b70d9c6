#include "core/linear_solver_packages.hpp"

#include <stdexcept>

namespace fsilab::linear_solver {

using Teuchos::ParameterList;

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

}  // namespace fsilab::linear_solver
