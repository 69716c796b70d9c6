// The periodic statistics of the benchmarks (mean, amplitude, frequency over the last full
// period) on a signal whose answer is known: 3 + 2 sin(2 pi 4.4 t) sampled at 200 Hz after a
// decaying start. The parabola through each discrete peak must recover the frequency to far
// better than one sample spacing would (0.5 % of the period).
#include "fluid/time_series.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace fsilab::fluid;

TEST(FluidTimeSeries, LastPeriodOfASine) {
  std::vector<double> t, y;
  for (int i = 0; i <= 600; ++i) {
    t.push_back(i * 0.005);
    y.push_back(3.0 + 2.0 * std::sin(2 * M_PI * 4.4 * t.back()) + 5.0 * std::exp(-10 * t.back()));
  }
  const PeriodicStats s = last_period(t, y);
  ASSERT_TRUE(s.found);
  EXPECT_NEAR(s.frequency, 4.4, 1e-3 * 4.4);
  EXPECT_NEAR(s.mean, 3.0, 0.01);
  EXPECT_NEAR(s.amplitude, 2.0, 0.02);  // samples miss the true peak by up to 1 - cos(pi 4.4 / 200)
  const Maximum m = maximum(t, y);
  EXPECT_GT(m.value, 5.0);  // the start is the largest
}

TEST(FluidTimeSeries, NoPeriodInAMonotoneSignal) {
  std::vector<double> t = {0, 1, 2, 3}, y = {0, 1, 2, 3};
  EXPECT_FALSE(last_period(t, y).found);
  const auto q = compared(14.3, 14.29);
  EXPECT_NEAR(q["error"]["relative"].get<double>(), 0.01 / 14.29, 1e-12);
}
