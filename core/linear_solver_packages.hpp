#pragma once
/// Internal to the linear-solver facade: the parameter lists handed to Belos, Ifpack2 and
/// MueLu, derived from the validated options; each package's expert sublist goes on top.

#include "core/linear_solver_options.hpp"

#include <string>
#include <utility>

#include <Teuchos_ParameterList.hpp>

namespace fsilab::linear_solver {

Teuchos::ParameterList belos_parameters(const Options& o);

/// Belos's factory name of the facade's method ("GMRES" -> "PSEUDOBLOCK GMRES").
std::string belos_name(const std::string& method);

/// Ifpack2's preconditioner type and its parameters, for the ILU, relaxation and Schwarz
/// choices (throws std::logic_error for the others).
std::pair<std::string, Teuchos::ParameterList> ifpack2_setup(const Options& o);

/// MueLu's parameters on a communicator of `ranks` ranks.
Teuchos::ParameterList muelu_parameters(const Options& o, int ranks);

}  // namespace fsilab::linear_solver
