// The valves' inflow waveforms (fluid/inflow_waveform.hpp): the cardiac cycle at its stated
// instants, continuous at its joins and periodic; the table interpolated, wrapped or held; and
// the case schema refusing what would make either meaningless, naming the key and the row.
#include "core/case_file.hpp"
#include "fluid/fluid_parameters.hpp"
#include "support/case_errors.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace fs = std::filesystem;
using fsilab::fluid::CardiacWaveform;
using fsilab::fluid::InflowSettings;
using fsilab::fluid::Waveform;
using fsilab::fluid::WaveformTable;
using fsilab::test::error_of;
using fsilab::test::expect_contains;

namespace {

const fs::path output_dir = fs::path(FSILAB_TEST_OUTPUT_DIR);

// A fluid case on the unit square with the given inflow keys (indented under `inflow:`).
std::string fluid_case(const std::string& inflow, const std::string& more = "") {
  return "problem: fluid\n"
         "geometry: {generator: unit-box, dim: 2, h: 0.5}\n"
         "fluid:\n"
         "  rho: 1060\n"
         "  mu: 0.0027\n"
         "  no_slip: [bottom, top]\n"
         "  inflow:\n"
         "    boundaries: [left]\n"
         "    profile: plug\n"
         "    mean_velocity: 1.1\n" +
         inflow + more;
}

fs::path write_case(const std::string& name, const std::string& text) {
  return fsilab::test::write_case(output_dir, name, text);
}

fsilab::fluid::FluidParameters parameters_of(const std::string& name, const std::string& text) {
  return fsilab::fluid::fluid_parameters_from_json(fsilab::load_case(write_case(name, text)).settings.at("fluid"));
}

InflowSettings valve_cycle() {
  InflowSettings in;
  in.waveform = Waveform::cardiac;
  in.period = 1.124;
  in.cardiac = {0.1, 0.33, 0.1, 0.04};
  return in;
}

}  // namespace

TEST(CardiacWaveform, TakesItsStatedValuesAtTheStatedInstants) {
  const InflowSettings in = valve_cycle();
  EXPECT_EQ(in.value(0.0), 0.0);
  EXPECT_NEAR(in.value(0.05), std::sin(M_PI / 4), 1e-15);   // half way up the quarter wave
  EXPECT_NEAR(in.value(0.1), 1.0, 1e-15);                   // the systolic peak
  EXPECT_NEAR(in.value(0.215), std::cos(M_PI / 4), 1e-14);  // half way down
  EXPECT_NEAR(in.value(0.33), 0.0, 1e-15);                  // end of systole
  EXPECT_NEAR(in.value(0.35), -0.1, 1e-15);                 // the backflow's peak
  EXPECT_NEAR(in.value(0.37), 0.0, 1e-15);                  // backflow over
  EXPECT_EQ(in.value(0.6), 0.0);                            // diastole
  EXPECT_EQ(in.value(1.12), 0.0);
  // The peak is the maximum of the cycle and the backflow's trough its minimum.
  for (double t = 0.0; t < 1.124; t += 1e-3) {
    EXPECT_LE(in.value(t), 1.0);
    EXPECT_GE(in.value(t), -0.1 - 1e-15);
  }
}

TEST(CardiacWaveform, IsContinuousAtEveryJoinAndSmoothAtThePeak) {
  const InflowSettings in = valve_cycle();
  // The steepest slope of the cycle is the rise's, pi/2 / peak_time; across a continuous join
  // the values 2 eps apart differ by at most that times 2 eps.
  const double eps = 1e-9, slope = 0.5 * M_PI / 0.1;
  // The joins: the start of the cycle (against the diastole before it), the peak, the end of
  // systole, the end of the backflow.
  for (double t : {1.124, 0.1, 0.33, 0.37})
    EXPECT_LE(std::abs(in.value(t + eps) - in.value(t - eps)), 2.0 * eps * slope * (1 + 1e-6)) << "at t = " << t;
  // Zero slope at the peak: the one-sided differences over h are f'' h / 2, O(h) and not O(1)
  // (f'' at most (pi/2 / peak_time)^2 there).
  const double h = 1e-6, curvature = slope * slope;
  const double left = (in.value(0.1) - in.value(0.1 - h)) / h;
  const double right = (in.value(0.1 + h) - in.value(0.1)) / h;
  EXPECT_GT(left, 0.0);
  EXPECT_LT(right, 0.0);
  EXPECT_LE(std::abs(left), 0.5 * curvature * h * (1 + 1e-3));
  EXPECT_LE(std::abs(right), 0.5 * curvature * h * (1 + 1e-3));
}

TEST(CardiacWaveform, RepeatsWithItsPeriod) {
  const InflowSettings in = valve_cycle();
  for (double t : {0.02, 0.1, 0.2, 0.34, 0.5}) {
    EXPECT_NEAR(in.value(t + 1.124), in.value(t), 1e-12) << t;
    EXPECT_NEAR(in.value(t + 3 * 1.124), in.value(t), 1e-12) << t;
  }
}

TEST(WaveformTable, InterpolatesLinearlyAndWrapsOrHolds) {
  WaveformTable table{{{0.0, 0.0}, {0.1, 1.0}, {0.3, 0.5}}, true};
  EXPECT_NEAR(table.value(0.05, 0.4), 0.5, 1e-15);
  EXPECT_NEAR(table.value(0.1, 0.4), 1.0, 1e-15);
  EXPECT_NEAR(table.value(0.2, 0.4), 0.75, 1e-15);
  EXPECT_NEAR(table.value(0.35, 0.4), 0.25, 1e-15);  // from the last row to the first one period on
  EXPECT_NEAR(table.value(0.45, 0.4), 0.5, 1e-14);   // the next period
  EXPECT_NEAR(table.value(0.4, 0.4), 0.0, 1e-14);    // continuous at the wrap
  EXPECT_NEAR(table.value(-0.35, 0.4), 0.5, 1e-14);  // and before the first period
  table.periodic = false;
  EXPECT_EQ(table.value(-1.0, 0.4), 0.0);
  EXPECT_EQ(table.value(0.35, 0.4), 0.5);
  EXPECT_EQ(table.value(7.0, 0.4), 0.5);
  EXPECT_NEAR(table.value(0.2, 0.4), 0.75, 1e-15);
}

TEST(InflowKeys, CardiacDefaultsAreTheValveCycle) {
  const auto p = parameters_of("cardiac_defaults.yaml", fluid_case("    waveform: cardiac\n"));
  EXPECT_EQ(p.inflow.waveform, Waveform::cardiac);
  EXPECT_EQ(p.inflow.period, 1.124);
  EXPECT_EQ(p.inflow.cardiac.peak_time, 0.1);
  EXPECT_EQ(p.inflow.cardiac.systole, 0.33);
  EXPECT_EQ(p.inflow.cardiac.backflow_amplitude, 0.1);
  EXPECT_EQ(p.inflow.cardiac.backflow_duration, 0.04);
  EXPECT_EQ(p.inflow.mean_velocity, 1.1);  // the peak plug velocity
  EXPECT_NEAR(p.inflow.value(1.124 + 0.1), 1.0, 1e-12);
  // The benchmarks' period stays 2 s.
  EXPECT_EQ(parameters_of("ramp.yaml", fluid_case("    waveform: cosine-ramp\n")).inflow.period, 2.0);
}

TEST(InflowKeys, TableIsReadWithItsPeriodTheSpanUnlessGiven) {
  const auto p = parameters_of("table.yaml", fluid_case("    waveform: table\n"
                                                        "    table: [[0, 0], [0.1, 1], [0.5, 0]]\n"));
  EXPECT_EQ(p.inflow.waveform, Waveform::table);
  EXPECT_EQ(p.inflow.period, 0.5);
  EXPECT_TRUE(p.inflow.table.periodic);
  EXPECT_NEAR(p.inflow.value(0.55), 0.5, 1e-14);
  const auto held = parameters_of("table_held.yaml", fluid_case("    waveform: table\n    periodic: false\n"
                                                                "    table: [[0, 0], [0.1, 1], [0.5, 0.2]]\n"));
  EXPECT_EQ(held.inflow.value(3.0), 0.2);
}

TEST(InflowKeys, CardiacTimesOutOfOrderAreRefused) {
  const fs::path late_peak = write_case("late_peak.yaml", fluid_case("    waveform: cardiac\n"
                                                                     "    cardiac: {peak_time: 0.4, systole: 0.33}\n"));
  expect_contains(error_of(late_peak),
                  {"late_peak.yaml", "fluid.inflow.cardiac.systole",
                   "expected a systole longer than fluid.inflow.cardiac.peak_time = 0.4 s", "found 0.33"});
  const fs::path long_backflow =
      write_case("long_backflow.yaml", fluid_case("    waveform: cardiac\n    period: 0.35\n"));
  expect_contains(error_of(long_backflow),
                  {"fluid.inflow.cardiac.backflow_duration",
                   "systole + backflow_duration below fluid.inflow.period = 0.35 s", "found 0.33 + 0.04 s"});
  const fs::path negative = write_case("negative_backflow.yaml", fluid_case("    waveform: cardiac\n"
                                                                            "    cardiac:\n"
                                                                            "      backflow_amplitude: -0.1\n"));
  expect_contains(error_of(negative), {"negative_backflow.yaml:13", "fluid.inflow.cardiac.backflow_amplitude",
                                       "expected a number >= 0", "found the number -0.1"});
  const fs::path stray = write_case("stray_cardiac.yaml", fluid_case("    waveform: sine\n"
                                                                     "    cardiac: {peak_time: 0.1}\n"));
  expect_contains(error_of(stray), {"fluid.inflow.cardiac", "unless fluid.inflow.waveform is cardiac"});
}

TEST(InflowKeys, BadTablesAreRefusedNamingTheRow) {
  const fs::path order = write_case("table_order.yaml", fluid_case("    waveform: table\n"
                                                                   "    table: [[0, 0], [0.3, 1], [0.2, 0]]\n"));
  expect_contains(error_of(order), {"table_order.yaml:12", "fluid.inflow.table", "expected strictly increasing times",
                                    "found row 3 (time 0.2) after row 2 (time 0.3)"});
  const fs::path width = write_case("table_width.yaml", fluid_case("    waveform: table\n"
                                                                   "    table: [[0, 0], [0.3, 1, 2]]\n"));
  expect_contains(error_of(width),
                  {"fluid.inflow.table", "expected a list of [time, value] rows of numbers", "found row 2"});
  const fs::path text = write_case("table_text.yaml", fluid_case("    waveform: table\n"
                                                                 "    table: [[0, 0], [0.3, high]]\n"));
  expect_contains(error_of(text), {"fluid.inflow.table", "found row 2"});
  const fs::path one = write_case("table_one.yaml", fluid_case("    waveform: table\n    table: [[0, 1]]\n"));
  expect_contains(error_of(one), {"fluid.inflow.table", "expected at least two [time, value] rows", "found 1 row"});
  const fs::path missing = write_case("table_missing.yaml", fluid_case("    waveform: table\n"));
  expect_contains(error_of(missing),
                  {"missing required key 'fluid.inflow.table'", "required when fluid.inflow.waveform is table"});
  const fs::path span = write_case("table_span.yaml", fluid_case("    waveform: table\n    period: 0.4\n"
                                                                 "    table: [[0, 0], [0.5, 1]]\n"));
  expect_contains(error_of(span), {"fluid.inflow.table", "spanning at most fluid.inflow.period = 0.4 s",
                                   "found rows 1 to 2 spanning 0.5 s"});
}

TEST(WindkesselKeys, AreReadAndBadOnesRefused) {
  const std::string outlet = "  windkessel: {boundaries: [right], R_p: 1.0e5, C: 1.0e-6, R_d: 1.0e6, p0: 10}\n";
  const auto p = parameters_of("windkessel.yaml", fluid_case("", outlet));
  EXPECT_EQ(p.windkessel.boundaries, std::vector<std::string>{"right"});
  EXPECT_EQ(p.windkessel.R_p, 1e5);
  EXPECT_EQ(p.windkessel.C, 1e-6);
  EXPECT_EQ(p.windkessel.R_d, 1e6);
  EXPECT_EQ(p.windkessel.p_distal, 0.0);
  EXPECT_EQ(p.windkessel.p0, 10.0);
  const fs::path no_c =
      write_case("windkessel_no_c.yaml", fluid_case("", "  windkessel: {boundaries: [right], R_p: 1, R_d: 1}\n"));
  expect_contains(error_of(no_c), {"missing required key 'fluid.windkessel.C'", "a number > 0 [m^3/Pa (2D: m^2/Pa)]"});
  const fs::path zero_rd =
      write_case("windkessel_rd.yaml", fluid_case("", "  windkessel: {boundaries: [right], R_p: 1, C: 1, R_d: 0}\n"));
  expect_contains(error_of(zero_rd), {"fluid.windkessel.R_d", "expected a number > 0", "found the number 0"});
  const fs::path steady = write_case("windkessel_steady.yaml", fluid_case("", "  steady: true\n" + outlet));
  expect_contains(error_of(steady), {"fluid.windkessel", "unless fluid.steady is false"});
  const fs::path both = write_case("windkessel_traction.yaml",
                                   fluid_case("", outlet + "  traction: {boundaries: [right], pressure: 1}\n"));
  expect_contains(error_of(both), {"fluid.windkessel.boundaries", "without a fluid.traction pressure", "'right'"});
}
