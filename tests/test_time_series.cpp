// The shared periodic statistics (core/time_series.hpp: mean, amplitude, frequency over the
// last full period) on signals whose answer is known. The first is the former fluid test:
// 3 + 2 sin(2 pi 4.4 t) sampled at 200 Hz after a decaying start; interpolated crossings
// must recover the frequency to far better than one sample spacing would (0.5 % of the
// period), and the refined extremes the amplitude to better than the samples do.
#include "core/time_series.hpp"
#include "core/quantity.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace fsilab;

namespace {

/// y(t) sampled at t = i dt, i = 0..steps.
template <class F>
void sample(double dt, int steps, F f, std::vector<double>& t, std::vector<double>& y) {
  for (int i = 0; i <= steps; ++i) {
    t.push_back(i * dt);
    y.push_back(f(t.back()));
  }
}

}  // namespace

TEST(TimeSeries, LastPeriodOfASine) {
  std::vector<double> t, y;
  sample(
      0.005, 600, [](double x) { return 3.0 + 2.0 * std::sin(2 * M_PI * 4.4 * x) + 5.0 * std::exp(-10 * x); }, t, y);
  const PeriodicStats s = last_period(t, y);
  ASSERT_TRUE(s.found);
  EXPECT_NEAR(s.frequency, 4.4, 1e-3 * 4.4);
  EXPECT_NEAR(s.mean, 3.0, 0.01);
  EXPECT_NEAR(s.amplitude, 2.0, 0.02);  // samples miss the true peak by up to 1 - cos(pi 4.4 / 200)
  EXPECT_NEAR(s.amplitude, 2.0, 2e-3);  // the parabola does much better
  EXPECT_LE(s.period_end, t.back());
  EXPECT_GE(s.period_begin, 0.5 * t.back());
  EXPECT_EQ(s.periods, 12);  // 13.2 periods in 3 s; the first crossing opens the count
  const Maximum m = maximum(t, y);
  EXPECT_GT(m.value, 5.0);  // the start is the largest
  EXPECT_LT(m.time, 0.1);   // within the decaying start
}

TEST(TimeSeries, NoPeriodInAMonotoneSignal) {
  std::vector<double> t = {0, 1, 2, 3}, y = {0, 1, 2, 3};
  EXPECT_FALSE(last_period(t, y).found);
}

TEST(TimeSeries, NoPeriodInAFlatOrShortSignal) {
  EXPECT_FALSE(last_period({0, 1, 2, 3, 4}, {1, 1, 1, 1, 1}).found);
  EXPECT_FALSE(last_period({0, 1, 2}, {0, 1, 0}).found);
}

// A high-frequency ripple of a tenth of the amplitude (what a non-dissipative scheme leaves)
// crosses the mid level several times per period; the hysteresis band must not count them.
TEST(TimeSeries, RippleDoesNotCreatePeriods) {
  std::vector<double> t, y;
  sample(
      1e-3, 4000,
      [](double x) { return -0.06 + 0.06 * std::cos(2 * M_PI * 1.1 * x) + 0.006 * std::sin(2 * M_PI * 37 * x); }, t, y);
  const PeriodicStats s = last_period(t, y);
  ASSERT_TRUE(s.found);
  EXPECT_NEAR(s.frequency, 1.1, 0.05 * 1.1);  // the ripple moves each crossing a little
  EXPECT_EQ(s.periods, 3);                    // 4.4 periods in 4 s, starting at the maximum
}

// Three cycles of a start-up transient, then a slow decay: the crossings of the second
// half's level all lie in the first half, which holds no period of a periodic state.
TEST(TimeSeries, TransientAloneIsNotAPeriod) {
  std::vector<double> t, y;
  sample(
      0.01, 1000, [](double x) { return x < 3 ? std::sin(2 * M_PI * x) : 0.01 * std::exp(-(x - 3)); }, t, y);
  EXPECT_FALSE(last_period(t, y).found);
}

// Unequal steps: the parabola through unevenly spaced samples still finds the extremes.
TEST(TimeSeries, NonUniformSpacing) {
  std::vector<double> t, y;
  double x = 0;
  for (int i = 0; x < 3.0; ++i) {
    t.push_back(x);
    y.push_back(1.0 + 0.5 * std::sin(2 * M_PI * 2.0 * x));
    x += (i % 2 ? 0.004 : 0.007);
  }
  const PeriodicStats s = last_period(t, y);
  ASSERT_TRUE(s.found);
  EXPECT_NEAR(s.frequency, 2.0, 1e-3 * 2.0);
  EXPECT_NEAR(s.mean, 1.0, 1e-3);
  EXPECT_NEAR(s.amplitude, 0.5, 1e-3);
}

// The steady-value comparison every solver reports its quantities with (core/quantity.hpp).
TEST(Quantity, ComparedValueRelativeError) {
  const auto q = compared_value(14.3, 14.29);
  EXPECT_NEAR(q["error"]["relative"].get<double>(), 0.01 / 14.29, 1e-12);
}

// A flutter that grows, overshoots to twice its final amplitude near mid-window and settles
// (FSI3 on a coarse step does this): the saturated oscillation is what is measured.
TEST(TimeSeries, SaturationAfterAnOvershootIsMeasured) {
  std::vector<double> t, y;
  const auto envelope = [](double x) {
    return x < 5.0 ? std::exp(x - 5.0) * 2.0 : 1.0 + std::exp(-4.0 * (x - 5.0));  // 2 at t = 5, then 1
  };
  const auto drift = [](double x) { return 120.0 * std::exp(-std::pow((x - 5.0) / 0.3, 2)); };  // the mean lifts too
  sample(
      0.004, 2500, [&](double x) { return 20.0 + drift(x) + 150.0 * envelope(x) * std::sin(2 * M_PI * 5.3 * x); }, t,
      y);
  const PeriodicStats s = last_period(t, y);
  ASSERT_TRUE(s.found);
  EXPECT_NEAR(s.amplitude, 150.0, 0.01 * 150.0);
  EXPECT_NEAR(s.frequency, 5.3, 0.01 * 5.3);
  EXPECT_NEAR(s.mean, 20.0, 2.0);
}

TEST(TimeSeries, TwoUnequalHumpsPerRepeatGiveTheSameStatisticsWhereverTheRunEnds) {
  // A flapping flag's x-displacement: one dip per half swing at twice the swing's frequency,
  // the dips 5.2 and 4.9 deep in turn (FSI3 level 1: ux_A in mm). Wherever the run ends, the
  // statistics are those of the whole repeat: mean -2.66, amplitude 2.54, frequency 2 x 5.38.
  const double f = 5.38;
  const auto ux = [&](double x) {
    return -2.53 + 2.40 * std::cos(2 * M_PI * 2 * f * x) - 0.135 * std::cos(2 * M_PI * f * x);
  };
  std::vector<double> t, y;
  sample(0.001, 13000, ux, t, y);
  // The extremes of the whole repeat, sampled finely.
  double lo = 0.0, hi = -10.0;
  for (int i = 0; i <= 100000; ++i) {
    const double v = ux(i / (100000.0 * f));
    lo = std::min(lo, v), hi = std::max(hi, v);
  }
  for (const double end : {13.0, 13.0 - 0.5 / (2 * f), 12.0 + 0.3 / f}) {  // after either dip, and between
    std::vector<double> te, ye;
    for (std::size_t i = 0; i < t.size() && t[i] <= end; ++i) te.push_back(t[i]), ye.push_back(y[i]);
    const PeriodicStats s = last_period(te, ye);
    ASSERT_TRUE(s.found) << end;
    EXPECT_NEAR(s.amplitude, 0.5 * (hi - lo), 1e-3 * (hi - lo)) << end;
    EXPECT_NEAR(s.mean, 0.5 * (hi + lo), 1e-3 * (hi - lo)) << end;
    EXPECT_NEAR(s.frequency, 2 * f, 1e-3 * 2 * f) << end;
  }
}
