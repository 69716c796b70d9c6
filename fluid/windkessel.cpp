#include "fluid/windkessel.hpp"

#include "fluid/fluid_parameters.hpp"

#include <stdexcept>

namespace fsilab::fluid {

Windkessel::Windkessel(const WindkesselSettings& s, double Q0)
    : R_p_(s.R_p), C_(s.C), R_d_(s.R_d), p_distal_(s.p_distal), state_{s.p0, Q0} {
  if (!(s.C > 0.0) || !(s.R_d > 0.0) || !(s.R_p >= 0.0))
    throw std::invalid_argument("fluid.windkessel: expected C > 0, R_d > 0 and R_p >= 0");
}

double Windkessel::advance(double Q, double k) {
  // The trapezoid solved for p_c^n: (C/k + 1/(2 R_d)) p_c^n = (C/k - 1/(2 R_d)) p_c^{n-1}
  //   + (Q^n + Q^{n-1})/2 + p_distal / R_d.
  const double a = C_ / k, b = 0.5 / R_d_;
  state_.p_c = ((a - b) * state_.p_c + 0.5 * (Q + state_.Q) + p_distal_ / R_d_) / (a + b);
  state_.Q = Q;
  return outlet_pressure();
}

}  // namespace fsilab::fluid
