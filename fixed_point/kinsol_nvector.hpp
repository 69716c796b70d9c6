#pragma once
/// A SUNDIALS N_Vector whose content is an Vector, so that KINSOL's reductions
/// (dot products, norms, min) go through the same helpers as the other schemes and are
/// reduced over the interface's communicator; element-wise operations stay rank-local.
/// The serial N_Vector cannot be used on several ranks (its dot product is rank-local) and
/// the parallel one would be a second layout to keep in step with Vector.
///
/// Only the operations KINSOL's fixed-point solver uses are provided (KINCheckNvector's list
/// plus dot product, constant, weighted norms); fused operations fall back on SUNDIALS'
/// generic loops over these.

#include <sundials/sundials_context.h>
#include <sundials/sundials_nvector.h>

#include "fixed_point/vector.hpp"

namespace fsilab::fixed_point {

/// A new N_Vector holding a copy of `values`; free it with N_VDestroy.
N_Vector make_fixed_point_nvector(const Vector& values, SUNContext context);

/// The Vector inside an N_Vector made by make_fixed_point_nvector (or cloned from one).
Vector& vector_of(N_Vector v);

}  // namespace fsilab::fixed_point
