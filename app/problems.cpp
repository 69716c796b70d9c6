// The registry of problems: one line per problem, naming the module's entry point.
#include "app/problems.hpp"

#include "coupling/hinged_stepper.hpp"
#include "coupling/partitioned_fsi.hpp"
#include "coupling/run_added_mass_model.hpp"
#include "fluid/run_fluid.hpp"
#include "solid/run_solid.hpp"
#include "unified/run_unified.hpp"
#include "verification/run_elliptic.hpp"

namespace fsilab::app {

const std::map<std::string, ProblemFunction>& problems() {
  static const std::map<std::string, ProblemFunction> registry = {
      {"poisson", verification::run_poisson},
      {"linear-elasticity", verification::run_linear_elasticity},
      {"fluid", fluid::run_fluid},
      {"solid", solid::run_solid},
      // One case, every strategy: the monolithic solver or a partitioned coupling scheme.
      // The added-mass model problem: a wall of sine modes over a potential flow.
      {"added-mass-model", coupling::run_added_mass_model},
      {"fsi",
       [](const CaseFile& c, RunRecord& r) {
         if (c.settings.at("strategy") == "unified") unified::run_unified(c, r);
         else if (c.settings.contains("hinges")) coupling::run_hinged_fsi(c, r);  // rigid leaflets
         else coupling::run_fsi(c, r);
       }},
  };
  return registry;
}

}  // namespace fsilab::app
