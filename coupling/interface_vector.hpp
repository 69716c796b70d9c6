#pragma once
/// In the partitioned driver the fixed-point iterate is the interface data: the displacement
/// components of the interface vertices each rank owns (interface_map.hpp fixes the order).

#include "fixed_point/vector.hpp"

namespace fsilab::coupling {

using InterfaceVector = fixed_point::Vector;

}  // namespace fsilab::coupling
