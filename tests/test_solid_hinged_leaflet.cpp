// The rigid hinged leaflet (solid/hinged_leaflet.hpp) against closed-form motions:
//  * a torsional spring far from the stops, θ = θ0 cos(ω t): the error is under the stated
//    bound and falls with ARKODE's tolerance;
//  * a constant opening moment from the closed stop: θ = M t² / (2 I), the open stop reached at
//    t* = sqrt(2 I Δθ / M) and held there (θ on the limit, θ' = 0);
//  * the moment reversed at t_r: released at t_r, closed at t_r + t*; with a cycle period the
//    closed stop holds an opening moment off until the next cycle starts (paper §4.2.3);
//  * a spring that swings the leaflet into a stop: an inelastic lock, released at once since the
//    spring pulls it back, then θ = θ_stop cos(ω (t - t_hit));
//  * state()/restore() around coupling iterations with other moments: the same bits as a run
//    that never redid a step;
//  * unphysical input throws std::invalid_argument naming the parameter.
// Sizes of a mechanical valve leaflet (about 1 g, 1 cm from the hinge): I = 5e-8 kg m^2,
// M = 1e-5 N m, 75° of travel.
#include "solid/hinged_leaflet.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <stdexcept>

using namespace fsilab::solid;

namespace {

constexpr double pi = 3.14159265358979323846;
constexpr double inertia = 5e-8;
constexpr double opening_moment = 1e-5;
constexpr double closed = 0.0;
constexpr double open = 75.0 * pi / 180.0;

HingeSettings valve_settings() {
  HingeSettings s;
  s.inertia = inertia;
  s.closed_angle = closed;
  s.open_angle = open;
  return s;
}

/// t* = sqrt(2 I Δθ / M) for a leaflet starting at rest.
double travel_time(double moment) { return std::sqrt(2.0 * inertia * (open - closed) / std::abs(moment)); }

/// The largest |θ - θ0 cos(ω t)| over two periods sampled at 20 instants (a coupling's steps).
double spring_error(double rtol) {
  const double omega = 2.0 * pi * 20.0, theta0 = 0.1;
  HingeSettings s;
  s.inertia = inertia;
  s.closed_angle = -1.0;
  s.open_angle = 1.0;
  s.relative_tolerance = rtol;
  s.absolute_tolerance = 1e-3 * rtol;
  const double K = inertia * omega * omega;
  HingedLeaflet leaflet(
      s, [K](double, double theta, double) { return -K * theta; }, theta0);
  double error = 0.0;
  for (int i = 1; i <= 20; ++i) {
    const double t = i * 2.0 / 20.0 / 20.0;
    leaflet.advance_to(t);
    error = std::max(error, std::abs(leaflet.angle() - theta0 * std::cos(omega * t)));
    EXPECT_FALSE(leaflet.locked());
  }
  return error;
}

bool same_bits(const HingedLeaflet& a, const HingedLeaflet& b) {
  if (a.time() != b.time() || a.angle() != b.angle() || a.angular_velocity() != b.angular_velocity() ||
      a.stop() != b.stop() || a.events().size() != b.events().size())
    return false;
  for (std::size_t i = 0; i < a.events().size(); ++i)
    if (a.events()[i].time != b.events()[i].time || a.events()[i].stop != b.events()[i].stop ||
        a.events()[i].locked != b.events()[i].locked)
      return false;
  return true;
}

::testing::AssertionResult names(const std::string& message, const std::string& parameter) {
  if (message.find(parameter) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "\"" << message << "\" does not name " << parameter;
}

/// The what() of the std::invalid_argument that make() throws ("" when none).
template <class F>
std::string refusal(F make) {
  try {
    make();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(HingedLeaflet, TorsionalSpringMatchesTheCosineAndConvergesWithTheTolerance) {
  const double coarse = spring_error(1e-6), fine = spring_error(1e-9);
  std::printf("spring: max |theta - theta0 cos(wt)| = %.3e (rtol 1e-6), %.3e (rtol 1e-9) of theta0 = 0.1\n", coarse,
              fine);
  // 4.7e-8 and 3.8e-11 measured: the error follows the tolerance across the 20 restarts.
  EXPECT_LT(coarse, 2e-7);
  EXPECT_LT(fine, 2e-10);
  EXPECT_LT(fine, coarse / 300.0);
}

TEST(HingedLeafletStops, ConstantMomentOpensAtTheAnalyticTimeAndLocks) {
  HingedLeaflet leaflet(
      valve_settings(), [](double, double, double) { return opening_moment; }, closed);
  EXPECT_EQ(leaflet.stop(), Stop::closed);  // started on the stop
  const double t_star = travel_time(opening_moment);

  leaflet.advance_to(0.5 * t_star);
  const double t = leaflet.time();
  EXPECT_NEAR(leaflet.angle(), opening_moment * t * t / (2.0 * inertia), 1e-7);
  EXPECT_NEAR(leaflet.angular_velocity(), opening_moment * t / inertia, 1e-6);

  leaflet.advance_to(2.0 * t_star);
  ASSERT_EQ(leaflet.events().size(), 3u);  // locked at t0, released at t0, locked open
  EXPECT_FALSE(leaflet.events()[1].locked);
  EXPECT_EQ(leaflet.events()[1].time, 0.0);
  const HingeEvent& opened = leaflet.events()[2];
  std::printf("open stop reached at t = %.12f s, analytic t* = %.12f s (difference %.2e s)\n", opened.time, t_star,
              opened.time - t_star);
  EXPECT_EQ(opened.stop, Stop::open);
  EXPECT_TRUE(opened.locked);
  EXPECT_NEAR(opened.time, t_star, 1e-12);  // 1.4e-16 s measured: θ is a quadratic
  for (double t_check : {2.5 * t_star, 4.0 * t_star}) {
    leaflet.advance_to(t_check);
    EXPECT_EQ(leaflet.stop(), Stop::open);
    EXPECT_EQ(leaflet.angle(), open);
    EXPECT_EQ(leaflet.angular_velocity(), 0.0);
  }
}

TEST(HingedLeafletStops, ReversedMomentReleasesAndClosesAtTheAnalyticTime) {
  const double t_star = travel_time(opening_moment), t_reverse = 1.5 * t_star;
  auto moment = [=](double t, double, double) { return t < t_reverse ? opening_moment : -opening_moment; };
  HingedLeaflet leaflet(valve_settings(), moment, closed);
  leaflet.advance_to(t_reverse - 0.1 * t_star);
  EXPECT_EQ(leaflet.stop(), Stop::open);
  leaflet.advance_to(4.0 * t_star);

  ASSERT_EQ(leaflet.events().size(), 5u);
  const HingeEvent& released = leaflet.events()[3];
  const HingeEvent& shut = leaflet.events()[4];
  std::printf(
      "released from open at t = %.12f s (moment reversed at %.12f s); closed at t = %.12f s, "
      "analytic %.12f s (difference %.2e s)\n",
      released.time, t_reverse, shut.time, t_reverse + t_star, shut.time - (t_reverse + t_star));
  EXPECT_EQ(released.stop, Stop::open);
  EXPECT_FALSE(released.locked);
  EXPECT_NEAR(released.time, t_reverse, 1e-12);
  EXPECT_EQ(shut.stop, Stop::closed);
  EXPECT_TRUE(shut.locked);
  EXPECT_NEAR(shut.time, t_reverse + t_star, 1e-12);
  EXPECT_EQ(leaflet.angle(), closed);
  EXPECT_EQ(leaflet.angular_velocity(), 0.0);
}

TEST(HingedLeafletStops, ClosedStopHoldsUntilTheNextCycleStarts) {
  // Open, close, then an opening moment again at t_pull, before the next cycle at T.
  const double t_star = travel_time(opening_moment), t_reverse = 1.5 * t_star;
  const double t_pull = t_reverse + 1.5 * t_star, period = 4.0 * t_star;
  auto moment = [=](double t, double, double) {
    return t < t_reverse || t >= t_pull ? opening_moment : -opening_moment;
  };
  // One advance over the whole cycle: the locked leaflet's steps must stay short enough to see
  // the moment turn twice (closing at t_reverse... opening at t_pull) as two sign changes.
  HingeSettings no_cycle = valve_settings();
  no_cycle.max_step = 0.1 * t_star;
  HingeSettings with_cycle = no_cycle;
  with_cycle.cycle_period = period;

  for (const HingeSettings& s : {no_cycle, with_cycle}) {
    HingedLeaflet leaflet(s, moment, closed);
    leaflet.advance_to(period + 2.0 * t_star);
    ASSERT_EQ(leaflet.events().size(), 7u);
    const HingeEvent& reopened = leaflet.events()[5];
    const double expected = s.cycle_period > 0.0 ? period : t_pull;
    std::printf(
        "cycle period %g s: released from closed at t = %.12f s (expected %.12f s), open again at "
        "%.12f s (expected %.12f s)\n",
        s.cycle_period, reopened.time, expected, leaflet.events()[6].time, expected + t_star);
    EXPECT_EQ(reopened.stop, Stop::closed);
    EXPECT_FALSE(reopened.locked);
    EXPECT_NEAR(reopened.time, expected, 1e-12);
    EXPECT_NEAR(leaflet.events()[6].time, expected + t_star, 1e-12);
    EXPECT_EQ(leaflet.stop(), Stop::open);
  }
}

TEST(HingedLeafletStops, SwingIntoAStopLocksInelasticallyAndSpringsBack) {
  // A spring about θ = 0 with amplitude 2 θ_stop: the open stop at θ_stop is hit at ω t = π/6.
  const double omega = 2.0 * pi * 20.0, stop = 0.05, K = inertia * omega * omega;
  HingeSettings s;
  s.inertia = inertia;
  s.closed_angle = -1.0;
  s.open_angle = stop;
  HingedLeaflet leaflet(
      s, [K](double, double theta, double) { return -K * theta; }, 0.0, 2.0 * stop * omega);
  const double t_hit = (pi / 6.0) / omega;
  leaflet.advance_to(t_hit + 0.01);
  ASSERT_EQ(leaflet.events().size(), 2u);
  EXPECT_NEAR(leaflet.events()[0].time, t_hit, 1e-10);  // 3.6e-12 s measured
  EXPECT_TRUE(leaflet.events()[0].locked);
  EXPECT_FALSE(leaflet.events()[1].locked);
  EXPECT_EQ(leaflet.events()[1].time, leaflet.events()[0].time);
  const double t = leaflet.time() - leaflet.events()[0].time;
  std::printf("spring into the stop: hit at %.15f s (analytic %.15f s); theta %.9e after it vs %.9e\n",
              leaflet.events()[0].time, t_hit, leaflet.angle(), stop * std::cos(omega * t));
  EXPECT_NEAR(leaflet.angle(), stop * std::cos(omega * t), 1e-9);  // 2e-11 measured
  EXPECT_FALSE(leaflet.locked());
}

TEST(HingedLeafletRestore, RedoneStepsGiveTheSameBits) {
  // A coupling loop: each step is tried with two wrong fluid moments before the right one.
  // Steps of t*/7 put the lock at the open stop inside a redone step.
  const double dt = travel_time(opening_moment) / 7.0;
  auto right = [](double t, double theta, double) {
    return opening_moment * (1.0 + 0.3 * std::sin(40.0 * t) - 0.5 * theta);
  };
  HingedLeaflet reference(valve_settings(), right, 0.1);
  HingedLeaflet coupled(valve_settings(), right, 0.1);
  for (int n = 0; n < 12; ++n) {
    const HingedLeaflet::State start = coupled.state();
    for (double scale : {1.7, 0.4}) {
      coupled.set_moment([=](double t, double theta, double w) { return scale * right(t, theta, w); });
      coupled.step(dt);
      coupled.restore(start);
    }
    coupled.set_moment(right);
    coupled.step(dt);
    reference.step(dt);
    ASSERT_TRUE(same_bits(coupled, reference))
        << "step " << n << ": " << coupled.angle() << " vs " << reference.angle();
  }
  EXPECT_EQ(reference.stop(), Stop::open);  // the lock was among the redone steps
}

TEST(HingedLeafletInput, UnphysicalInputNamesTheParameter) {
  auto zero = [](double, double, double) { return 0.0; };
  auto with = [&](auto edit, double angle0 = 0.1) {
    return refusal([&] {
      HingeSettings s = valve_settings();
      edit(s);
      HingedLeaflet(s, zero, angle0);
    });
  };
  EXPECT_TRUE(names(with([](HingeSettings& s) { s.inertia = 0.0; }), "inertia"));
  EXPECT_TRUE(names(with([](HingeSettings& s) { s.inertia = -1.0; }), "inertia"));
  EXPECT_TRUE(names(with([](HingeSettings& s) { s.inertia = std::nan(""); }), "inertia"));
  EXPECT_TRUE(names(with([](HingeSettings& s) { s.open_angle = s.closed_angle; }), "open_angle"));
  EXPECT_TRUE(names(with([](HingeSettings& s) { s.open_angle = -0.5; }), "open_angle"));
  EXPECT_TRUE(names(with([](HingeSettings&) {}, open + 0.01), "angle0"));
  EXPECT_TRUE(names(with([](HingeSettings&) {}, closed - 0.01), "angle0"));
  EXPECT_TRUE(names(with([](HingeSettings& s) { s.cycle_period = -1.0; }), "cycle_period"));
  EXPECT_TRUE(names(with([](HingeSettings& s) { s.relative_tolerance = 0.0; }), "relative_tolerance"));
  EXPECT_TRUE(names(refusal([] { HingedLeaflet(valve_settings(), HingeMoment{}, 0.1); }), "moment"));

  HingedLeaflet leaflet(valve_settings(), zero, 0.1);
  leaflet.advance_to(0.01);
  EXPECT_TRUE(names(refusal([&] { leaflet.advance_to(0.005); }), "advance_to"));
}
