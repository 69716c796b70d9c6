#pragma once
// The FSI1 case as the marching tests are sized for: the coarse mesh (h 0.04, 8 mm on the body)
// marched in time, not the case's graded mesh and steady solve (issue 21). Their checks are of
// the march (restarts, ranks, cut-backs, coupling schemes), which the coarse mesh shows as well
// in a fraction of the time.
#include "core/case_file.hpp"

#include <string>
#include <vector>

namespace fsilab::test {

inline std::vector<Override> fsi1_coarse_march() {
  return {{"time.steady", "false", "test"},
          {"geometry.parameters.h", "0.04", "test"},
          {"geometry.parameters.h_body", "0.008", "test"}};
}

/// The same for a command line.
inline std::string fsi1_coarse_march_sets() {
  return "--set time.steady=false --set geometry.parameters.h=0.04 --set geometry.parameters.h_body=0.008";
}

}  // namespace fsilab::test
