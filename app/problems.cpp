// The registry of problems: one line per problem, naming the module's entry point.
#include "app/problems.hpp"

#include "verification/run_elliptic.hpp"

namespace fsilab::app {

const std::map<std::string, ProblemFunction>& problems() {
  static const std::map<std::string, ProblemFunction> registry = {
      {"poisson", verification::run_poisson},
      {"linear-elasticity", verification::run_linear_elasticity},
  };
  return registry;
}

}  // namespace fsilab::app
