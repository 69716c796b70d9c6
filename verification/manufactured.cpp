#include "verification/manufactured.hpp"

#include <cmath>

namespace fsilab::verification {

namespace {
const double kPi = std::acos(-1.0);
}

TrigProduct::TrigProduct(int dim, int components) : dim_(dim), components_(components) {
  for (int k = 0; k < components; ++k) {
    // Phases chosen so that no component vanishes on a whole side of the unit box.
    phase_.push_back({0.3 + 0.2 * k, 0.7 - 0.1 * k, 0.5 + 0.15 * k});
    slope_.push_back({1.0 + k, 0.5 - k, 0.25});
  }
}

double TrigProduct::value(int k, const double* x) const {
  double p = 1.0, l = 0.0;
  for (int j = 0; j < dim_; ++j) {
    p *= std::sin(kPi * x[j] + phase_[k][j]);
    l += slope_[k][j] * x[j];
  }
  return p + l;
}

void TrigProduct::gradient(int k, const double* x, double* g) const {
  double s[3], c[3];
  for (int j = 0; j < dim_; ++j) {
    s[j] = std::sin(kPi * x[j] + phase_[k][j]);
    c[j] = std::cos(kPi * x[j] + phase_[k][j]);
  }
  for (int j = 0; j < dim_; ++j) {
    double p = kPi * c[j];
    for (int m = 0; m < dim_; ++m)
      if (m != j) p *= s[m];
    g[j] = p + slope_[k][j];
  }
}

void TrigProduct::hessian(int k, const double* x, double* H) const {
  double s[3], c[3];
  for (int j = 0; j < dim_; ++j) {
    s[j] = std::sin(kPi * x[j] + phase_[k][j]);
    c[j] = std::cos(kPi * x[j] + phase_[k][j]);
  }
  for (int i = 0; i < dim_; ++i)
    for (int j = 0; j < dim_; ++j) {
      double p = 1.0;
      for (int m = 0; m < dim_; ++m) {
        if (i == j && m == i) p *= -kPi * kPi * s[m];
        else if (m == i || m == j) p *= kPi * c[m];
        else p *= s[m];
      }
      H[i * dim_ + j] = p;
    }
}

double TrigProduct::poisson_source(const double* x) const {
  double H[9];
  hessian(0, x, H);
  double laplace = 0.0;
  for (int j = 0; j < dim_; ++j) laplace += H[j * dim_ + j];
  return -laplace;
}

double TrigProduct::elasticity_source(int i, const double* x, double mu, double lambda) const {
  double H[9];
  hessian(i, x, H);
  double laplace = 0.0;
  for (int j = 0; j < dim_; ++j) laplace += H[j * dim_ + j];
  double grad_div = 0.0;  // d_i sum_j d_j u_j
  for (int j = 0; j < dim_; ++j) {
    hessian(j, x, H);
    grad_div += H[i * dim_ + j];
  }
  return -(mu * laplace + (mu + lambda) * grad_div);
}

}  // namespace fsilab::verification
