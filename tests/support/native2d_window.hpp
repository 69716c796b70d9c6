#pragma once
// The native 2D valve as its short tests run it: a coarse mesh (5 / 2 / 0.5 mm, short inlet
// and aorta), a contact threshold larger than the open valve's gap, so that it closes after
// the first step, and a cycle shortened to 10 ms, so that it releases within the window. The
// tests add the strategy, the steps and the output.

#include <string>

namespace fsilab::test {

/// The command line's --set options of that window.
inline std::string native2d_window_sets() {
  return "--set geometry.parameters.h=0.005 --set geometry.parameters.h_valve=0.002 "
         "--set geometry.parameters.h_leaflet=0.0005 --set geometry.parameters.L_in=0.02 "
         "--set geometry.parameters.L_ao=0.03 --set valve.contact_threshold=0.05 --set valve.cycle=0.01";
}

}  // namespace fsilab::test
