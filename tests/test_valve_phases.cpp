// The valve's four phases (core/valve_phases.hpp) on opening curves whose instants are known:
// piecewise-linear ones (the crossings of the 2 %, 25 % and 90 % levels follow by hand from
// the knots), a smooth one (the levels crossed at asin(level) of a sine), curves that never
// close or never open, and curves with a dip, a ripple or noise that must not add phases.
#include "core/valve_phases.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <utility>

using namespace fsilab;

namespace {

using Knots = std::vector<std::pair<double, double>>;

/// The piecewise-linear A(t) through the knots (times increasing).
double piecewise_linear(const Knots& knots, double t) {
  for (std::size_t i = 1; i < knots.size(); ++i)
    if (t <= knots[i].first) {
      const auto [t0, a0] = knots[i - 1];
      const auto [t1, a1] = knots[i];
      return a0 + (a1 - a0) * (t - t0) / (t1 - t0);
    }
  return knots.back().second;
}

struct Series {
  std::vector<double> t, a;
};

/// Samples at t = i / 1000 s, which lands on every knot below (all multiples of 1 ms).
template <class F>
Series sample_ms(double end, F area) {
  Series s;
  for (int i = 0; i / 1000.0 <= end + 1e-12; ++i) {
    s.t.push_back(i / 1000.0);
    s.a.push_back(area(s.t.back()));
  }
  return s;
}

/// A native-valve-like cycle, A_max = 1: opens in 50 ms, fully open to 0.2 s, three quarters
/// closed by 0.37 s (slowly), shut at 0.4 s (rapidly), closed until the next systole at
/// 1.124 s, then opening again at the same rate.
const Knots kCycle = {{0.0, 0.0}, {0.05, 1.0}, {0.2, 1.0}, {0.37, 0.25}, {0.40, 0.0}, {1.124, 0.0}, {1.174, 1.0}};

// Its instants, from the knots: the closed level 0.02, the split 0.25, fully open 0.9.
constexpr double kOpeningStart = 0.02 * 0.05;                    // 0.001
constexpr double kFullyOpen = 0.9 * 0.05;                        // 0.045
constexpr double kSlowClosingStart = 0.2 + 0.1 / 0.75 * 0.17;    // 0.22267
constexpr double kRapidClosingStart = 0.37;                      // the knot at 0.25
constexpr double kClosure = 0.37 + (0.25 - 0.02) / 0.25 * 0.03;  // 0.3976
constexpr double kReopening = 1.124 + 0.02 * 0.05;               // 1.125

constexpr double kExact = 1e-9;  // interpolation is exact on a linear piece; rounding only

void expect_phase(const ValvePhase& p, double start, double end, double tol) {
  ASSERT_TRUE(p.start && p.end);
  EXPECT_NEAR(*p.start, start, tol);
  EXPECT_NEAR(*p.end, end, tol);
  EXPECT_NEAR(*p.duration(), end - start, 2 * tol);
}

void expect_cycle(const ValvePhases& p, double tol) {
  expect_phase(p.rapid_opening, kOpeningStart, kFullyOpen, tol);
  expect_phase(p.quasi_steady, kFullyOpen, kSlowClosingStart, tol);
  expect_phase(p.slow_closing, kSlowClosingStart, kRapidClosingStart, tol);
  expect_phase(p.rapid_closing, kRapidClosingStart, kClosure, tol);
  ASSERT_TRUE(p.closure_time && p.reopening_time);
  EXPECT_NEAR(*p.closure_time, kClosure, tol);
  EXPECT_NEAR(*p.reopening_time, kReopening, tol);
}

}  // namespace

TEST(ValvePhases, PiecewiseLinearCycle) {
  const Series s = sample_ms(1.174, [](double t) { return piecewise_linear(kCycle, t); });
  const ValvePhases p = detect_valve_phases(s.t, s.a);
  EXPECT_DOUBLE_EQ(p.max_area, 1.0);
  expect_cycle(p, kExact);
  ASSERT_TRUE(p.contact_time);
  EXPECT_NEAR(*p.contact_time, kClosure, kExact);  // no flag: contact is the closure
  EXPECT_FALSE(p.release_time);
}

TEST(ValvePhases, ContactFlagAfterTheAreaCloses) {
  const Series s = sample_ms(1.174, [](double t) { return piecewise_linear(kCycle, t); });
  std::vector<int> contact(s.t.size(), 0);
  for (std::size_t i = 399; i < 1124; ++i) contact[i] = 1;  // on at 0.399 s, released at 1.124 s
  const ValvePhases p = detect_valve_phases(s.t, s.a, contact);
  expect_cycle(p, kExact);
  ASSERT_TRUE(p.contact_time && p.release_time);
  EXPECT_NEAR(*p.contact_time, 0.399, kExact);
  EXPECT_NEAR(*p.release_time, 1.124, kExact);
}

TEST(ValvePhases, ContactFlagEndsTheClosingBeforeTheAreaDoes) {
  const Series s = sample_ms(1.174, [](double t) { return piecewise_linear(kCycle, t); });
  std::vector<int> contact(s.t.size(), 0);
  for (std::size_t i = 390; i < 1124; ++i) contact[i] = 1;  // A(0.39) = 0.083: still 8 % open
  const ValvePhases p = detect_valve_phases(s.t, s.a, contact);
  expect_phase(p.rapid_closing, kRapidClosingStart, 0.39, kExact);
  EXPECT_NEAR(*p.closure_time, 0.39, kExact);
  EXPECT_NEAR(*p.contact_time, 0.39, kExact);
  EXPECT_NEAR(*p.reopening_time, kReopening, kExact);  // A is back above 2 % after the release
}

TEST(ValvePhases, SmoothOpeningCurve) {
  // A = sin(pi t / T) on [0, T], then shut: the level L is crossed at T asin(L) / pi and at T
  // minus that. Samples at 0.1 ms, shifted so that none falls on the peak.
  const double T = 0.4, dt = 1e-4;
  Series s;
  for (double t = 0.3 * dt; t < 0.6; t += dt) {
    s.t.push_back(t);
    s.a.push_back(t < T ? std::sin(M_PI * t / T) : 0.0);
  }
  const ValvePhases p = detect_valve_phases(s.t, s.a);
  auto at = [&](double level) { return T * std::asin(level) / M_PI; };
  const double tol = 1e-6;  // linear interpolation of the sine and a sampled A_max: ~1e-8 s
  expect_phase(p.rapid_opening, at(0.02), at(0.9), tol);
  expect_phase(p.quasi_steady, at(0.9), T - at(0.9), tol);
  expect_phase(p.slow_closing, T - at(0.9), T - at(0.25), tol);
  expect_phase(p.rapid_closing, T - at(0.25), T - at(0.02), tol);
  EXPECT_FALSE(p.reopening_time);
}

TEST(ValvePhases, DipOnThePlateauIsNoClosing) {
  // The leaflets flutter in the jet: A dips to 0.85 A_max at 0.11 s and recovers.
  Knots knots = kCycle;
  knots.insert(knots.begin() + 2, {{0.10, 1.0}, {0.11, 0.85}, {0.12, 1.0}});
  const Series s = sample_ms(1.174, [&](double t) { return piecewise_linear(knots, t); });
  expect_cycle(detect_valve_phases(s.t, s.a), kExact);
}

TEST(ValvePhases, NoiseOnTheClosedValveIsNoReopening) {
  // A gap of up to 1.5 % of A_max flickering through diastole, below the 2 % closed level.
  const Series s = sample_ms(1.174, [](double t) {
    const double noise = t > 0.4 && t < 1.124 ? 0.0075 * (1.0 + std::sin(2 * M_PI * 97.0 * t)) : 0.0;
    return piecewise_linear(kCycle, t) + noise;
  });
  expect_cycle(detect_valve_phases(s.t, s.a), kExact);
}

TEST(ValvePhases, RippleShiftsInstantsByLessThanItsAmplitudeOverTheSlope) {
  // A ripple of 0.4 % of A_max at 230 Hz everywhere. A level crossed at slope |A'| moves by at
  // most (ripple + the 0.4 % it adds to A_max) / |A'|: 0.8e-2 / 4.4 s = 1.8 ms on the slowest
  // flank (slow closing), so 2 ms bounds every instant; the phases stay four, the closure and
  // the reopening one each.
  const Series s = sample_ms(1.174, [](double t) {
    return std::max(0.0, piecewise_linear(kCycle, t) + 0.004 * std::sin(2 * M_PI * 230.0 * t));
  });
  expect_cycle(detect_valve_phases(s.t, s.a), 2e-3);
}

TEST(ValvePhases, NeverClosing) {
  // Closing begins (A falls to half) but the series ends before the valve shuts.
  const Series s = sample_ms(0.3, [](double t) {
    return piecewise_linear({{0, 0}, {0.05, 1}, {0.2, 1}, {0.3, 0.5}}, t);
  });
  const ValvePhases p = detect_valve_phases(s.t, s.a);
  expect_phase(p.rapid_opening, kOpeningStart, kFullyOpen, kExact);
  expect_phase(p.quasi_steady, kFullyOpen, 0.22, kExact);  // 1 - 5 (t - 0.2) = 0.9
  ASSERT_TRUE(p.slow_closing.start);
  EXPECT_NEAR(*p.slow_closing.start, 0.22, kExact);
  EXPECT_FALSE(p.slow_closing.end);
  EXPECT_FALSE(p.slow_closing.duration());
  EXPECT_FALSE(p.rapid_closing.start || p.rapid_closing.end);
  EXPECT_FALSE(p.closure_time || p.contact_time || p.reopening_time);
}

TEST(ValvePhases, StillOpenAtTheEnd) {
  const Series s = sample_ms(0.3, [](double t) { return piecewise_linear({{0, 0}, {0.05, 1}, {0.3, 0.95}}, t); });
  const ValvePhases p = detect_valve_phases(s.t, s.a);
  ASSERT_TRUE(p.quasi_steady.start);
  EXPECT_NEAR(*p.quasi_steady.start, kFullyOpen, kExact);
  EXPECT_FALSE(p.quasi_steady.end);
  EXPECT_FALSE(p.slow_closing.start || p.rapid_closing.start || p.closure_time);
}

TEST(ValvePhases, NeverOpening) {
  const Series s = sample_ms(0.5, [](double) { return 0.0; });
  const ValvePhases p = detect_valve_phases(s.t, s.a);
  EXPECT_EQ(p.max_area, 0.0);
  for (const ValvePhase* ph : {&p.rapid_opening, &p.quasi_steady, &p.slow_closing, &p.rapid_closing})
    EXPECT_FALSE(ph->start || ph->end);
  EXPECT_FALSE(p.closure_time || p.contact_time || p.reopening_time);
}

TEST(ValvePhases, OpeningSeenOnlyAsFarAsTheSeriesShowsIt) {
  // Half open at the first sample: the opening is timed from there. Fully open at the first
  // sample: no opening phase at all; the quasi-steady phase starts with the series.
  const Series half = sample_ms(0.5, [](double t) {
    return piecewise_linear({{0, 0.5}, {0.05, 1}, {0.2, 1}, {0.4, 0}}, t);
  });
  const ValvePhases p = detect_valve_phases(half.t, half.a);
  expect_phase(p.rapid_opening, 0.0, 0.04, kExact);
  const Series full = sample_ms(0.5, [](double t) { return piecewise_linear({{0, 1}, {0.2, 1}, {0.4, 0}}, t); });
  const ValvePhases q = detect_valve_phases(full.t, full.a);
  EXPECT_FALSE(q.rapid_opening.start || q.rapid_opening.end);
  expect_phase(q.quasi_steady, 0.0, 0.22, kExact);
}

TEST(ValvePhases, JsonForTheSummary) {
  const Series s = sample_ms(0.3, [](double t) {
    return piecewise_linear({{0, 0}, {0.05, 1}, {0.2, 1}, {0.3, 0.5}}, t);
  });
  const nlohmann::json j = to_json(detect_valve_phases(s.t, s.a));
  EXPECT_DOUBLE_EQ(j.at("max_area").get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(j.at("thresholds").at("fully_open").get<double>(), 0.9);
  const auto& ro = j.at("phases").at("rapid_opening");
  EXPECT_NEAR(ro.at("duration").get<double>(), kFullyOpen - kOpeningStart, kExact);
  EXPECT_TRUE(j.at("phases").at("slow_closing").at("end").is_null());
  EXPECT_TRUE(j.at("phases").at("rapid_closing").at("start").is_null());
  EXPECT_TRUE(j.at("contact_time").is_null());
}

TEST(ValvePhases, BadInputNamesWhatIsWrong) {
  auto message = [](const std::vector<double>& t, const std::vector<double>& a, const std::vector<int>& c,
                    ValvePhaseThresholds th = {}) {
    try {
      detect_valve_phases(t, a, c, th);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no exception");
  };
  EXPECT_NE(message({}, {}, {}).find("empty"), std::string::npos);
  EXPECT_NE(message({0, 1}, {0}, {}).find("opening area has 1 samples"), std::string::npos);
  EXPECT_NE(message({0, 1}, {0, 1}, {0}).find("contact flag has 1 samples"), std::string::npos);
  EXPECT_NE(message({0, 1}, {0, -1}, {}).find("expected a finite value >= 0"), std::string::npos);
  EXPECT_NE(message({0, 0}, {0, 1}, {}).find("strictly increasing"), std::string::npos);
  EXPECT_NE(message({0, 1}, {0, 1}, {}, {0.3, 0.25, 0.9}).find("closed < rapid_closing"), std::string::npos);
}

TEST(ValvePhases, ReleasedIntoAnOpenGapTheValveReopensAtTheRelease) {
  // The unified contact reports A = 0 while closed; released, A is at once the tips' gap (15 %
  // here): the reopening is the release's sample, not an interpolation back into the closure.
  const Series s = sample_ms(1.174, [](double t) {
    if (t >= 0.39 - 1e-12 && t < 1.124 - 1e-12) return 0.0;
    return t >= 1.124 - 1e-12 ? 0.15 : piecewise_linear(kCycle, t);
  });
  std::vector<int> contact(s.t.size(), 0);
  for (std::size_t i = 390; i < 1124; ++i) contact[i] = 1;
  const ValvePhases p = detect_valve_phases(s.t, s.a, contact);
  ASSERT_TRUE(p.release_time && p.reopening_time);
  EXPECT_NEAR(*p.release_time, 1.124, kExact);
  EXPECT_NEAR(*p.reopening_time, 1.124, kExact);
}
