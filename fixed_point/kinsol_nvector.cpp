#include "fixed_point/kinsol_nvector.hpp"

#include <cmath>
#include <new>

namespace fsilab::fixed_point {

namespace {

Eigen::VectorXd& values(N_Vector v) { return vector_of(v).local(); }

N_Vector_ID get_id(N_Vector) { return SUNDIALS_NVEC_CUSTOM; }

N_Vector clone_empty(N_Vector w) {
  N_Vector v = N_VNewEmpty(w->sunctx);
  if (v == nullptr) return nullptr;
  if (N_VCopyOps(w, v) != 0) {
    N_VFreeEmpty(v);
    return nullptr;
  }
  return v;
}

N_Vector clone(N_Vector w) {
  // No exception may cross SUNDIALS' C code: a failed allocation returns nullptr.
  N_Vector v = clone_empty(w);
  if (v == nullptr) return nullptr;
  try {
    v->content = new Vector(Vector::zeros_like(vector_of(w)));
  } catch (...) {
    N_VFreeEmpty(v);
    return nullptr;
  }
  return v;
}

void destroy(N_Vector v) {
  if (v == nullptr) return;
  delete static_cast<Vector*>(v->content);
  v->content = nullptr;
  N_VFreeEmpty(v);
}

void space(N_Vector v, sunindextype* real_words, sunindextype* integer_words) {
  *real_words = static_cast<sunindextype>(vector_of(v).local_size());
  *integer_words = 1;
}

sunindextype global_length(N_Vector v) { return static_cast<sunindextype>(vector_of(v).global_size()); }

void linear_sum(realtype a, N_Vector x, realtype b, N_Vector y, N_Vector z) {
  values(z) = a * values(x) + b * values(y);
}
void constant(realtype c, N_Vector z) { values(z).setConstant(c); }
void product(N_Vector x, N_Vector y, N_Vector z) { values(z) = values(x).cwiseProduct(values(y)); }
void quotient(N_Vector x, N_Vector y, N_Vector z) { values(z) = values(x).cwiseQuotient(values(y)); }
void scale(realtype c, N_Vector x, N_Vector z) { values(z) = c * values(x); }
void absolute(N_Vector x, N_Vector z) { values(z) = values(x).cwiseAbs(); }
void inverse(N_Vector x, N_Vector z) { values(z) = values(x).cwiseInverse(); }
void add_constant(N_Vector x, realtype b, N_Vector z) { values(z) = values(x).array() + b; }

realtype dot_product(N_Vector x, N_Vector y) { return dot(vector_of(x), vector_of(y)); }
realtype maximum_norm(N_Vector x) { return max_norm(vector_of(x)); }

/// Σ (x_i w_i)² over all ranks.
double weighted_square_sum(N_Vector x, N_Vector w) {
  return sum_over_ranks(vector_of(x).comm(), values(x).cwiseProduct(values(w)).squaredNorm());
}
realtype wrms_norm(N_Vector x, N_Vector w) {
  return std::sqrt(weighted_square_sum(x, w) / static_cast<double>(global_length(x)));
}
realtype wl2_norm(N_Vector x, N_Vector w) { return std::sqrt(weighted_square_sum(x, w)); }
realtype l1_norm(N_Vector x) { return sum_over_ranks(vector_of(x).comm(), values(x).cwiseAbs().sum()); }
realtype minimum(N_Vector x) {
  const auto& v = values(x);
  const double local = v.size() ? v.minCoeff() : HUGE_VAL;
  return -max_over_ranks(vector_of(x).comm(), -local);
}

}  // namespace

Vector& vector_of(N_Vector v) { return *static_cast<Vector*>(v->content); }

N_Vector make_fixed_point_nvector(const Vector& initial, SUNContext context) {
  N_Vector v = N_VNewEmpty(context);
  if (v == nullptr) throw std::bad_alloc();
  v->content = new Vector(initial);
  N_Vector_Ops ops = v->ops;
  ops->nvgetvectorid = get_id;
  ops->nvclone = clone;
  ops->nvcloneempty = clone_empty;
  ops->nvdestroy = destroy;
  ops->nvspace = space;
  ops->nvgetlength = global_length;
  ops->nvlinearsum = linear_sum;
  ops->nvconst = constant;
  ops->nvprod = product;
  ops->nvdiv = quotient;
  ops->nvscale = scale;
  ops->nvabs = absolute;
  ops->nvinv = inverse;
  ops->nvaddconst = add_constant;
  ops->nvdotprod = dot_product;
  ops->nvmaxnorm = maximum_norm;
  ops->nvwrmsnorm = wrms_norm;
  ops->nvwl2norm = wl2_norm;
  ops->nvl1norm = l1_norm;
  ops->nvmin = minimum;
  return v;
}

}  // namespace fsilab::fixed_point
