#pragma once
/// A SUNDIALS N_Vector whose content is an InterfaceVector, so that KINSOL's reductions
/// (dot products, norms, min) go through the same helpers as the other schemes and are
/// reduced over the interface's communicator; element-wise operations stay rank-local.
/// The serial N_Vector cannot be used on several ranks (its dot product is rank-local) and
/// the parallel one would be a second layout to keep in step with InterfaceVector.
///
/// Only the operations KINSOL's fixed-point solver uses are provided (KINCheckNvector's list
/// plus dot product, constant, weighted norms); fused operations fall back on SUNDIALS'
/// generic loops over these.

#include <sundials/sundials_context.h>
#include <sundials/sundials_nvector.h>

#include "coupling/interface_vector.hpp"

namespace fsilab::coupling {

/// A new N_Vector holding a copy of `values`; free it with N_VDestroy.
N_Vector make_interface_nvector(const InterfaceVector& values, SUNContext context);

/// The InterfaceVector inside an N_Vector made by make_interface_nvector (or cloned from one).
InterfaceVector& interface_vector(N_Vector v);

}  // namespace fsilab::coupling
