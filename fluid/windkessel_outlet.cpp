#include "fluid/windkessel_outlet.hpp"

#include "fluid/fluid_parameters.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace fsilab::fluid {

namespace {

/// Times that differ by round-off of the time loop's t = t0 + n dt.
bool same_time(double a, double b) { return std::abs(a - b) <= 1e-12 * std::max({1.0, std::abs(a), std::abs(b)}); }

}  // namespace

WindkesselOutlet::WindkesselOutlet(const WindkesselSettings& settings, double Q0, double t0)
    : model_(settings, Q0), R_p_(settings.R_p), time_(t0), start_(model_.state()), start_time_(t0) {}

void WindkesselOutlet::begin_step(double t, double k) {
  const double t0 = t - k;
  if (same_time(t0, time_)) {
    start_ = model_.state();
    start_time_ = time_;
  } else if (same_time(t0, start_time_)) {
    model_.restore(start_);  // the step again, from where it began
    time_ = start_time_;
  } else {
    throw std::logic_error(
        fmt::format("fluid.windkessel: a step from t = {} while the 0D model is at t = {} (the steps must follow one "
                    "another, and a restart must restore the model's state)",
                    t0, time_));
  }
  end_time_ = t;
  k_ = k;
}

void WindkesselOutlet::end_step(double Q) {
  model_.restore(start_);
  model_.advance(Q, k_);
  time_ = end_time_;
}

void WindkesselOutlet::restore(double t, const Windkessel::State& state) {
  model_.restore(state);
  start_ = state;
  time_ = start_time_ = t;
}

}  // namespace fsilab::fluid
