#pragma once
/// The valves' inflow waveforms (DESIGN §3.1, issue 19 A): one heart cycle given by stated
/// parameters, and a (time, value) table. Both are dimensionless shapes that scale the inflow's
/// mean_velocity (fluid_parameters.hpp, InflowSettings).

#include <array>
#include <vector>

namespace fsilab::fluid {

/// One heart cycle at the cycle time tau in [0, period):
///   sin(pi/2 tau/t_p)                          0 <= tau < t_p    systolic rise to 1 at the peak
///   cos(pi/2 (tau - t_p)/(t_s - t_p))          t_p <= tau < t_s  fall to 0 at the end of systole
///   -a sin(pi (tau - t_s)/t_b)                 t_s <= tau < t_s + t_b  the end-systolic backflow
///   0                                          after it (diastole)
/// The quarter waves meet at the peak with zero slope (a smooth maximum); every join is
/// continuous. The backflow is the reversed flow that closes a native valve.
struct CardiacWaveform {
  double peak_time = 0.1;           ///< t_p [s]
  double systole = 0.33;            ///< t_s: the length of forward ejection [s]
  double backflow_amplitude = 0.1;  ///< a, a fraction of the peak
  double backflow_duration = 0.04;  ///< t_b [s]
  double value(double tau) const;
};

/// Linear interpolation in rows (time, value) of strictly increasing times. Periodic: the rows
/// are one period T long from the first time on, and the last value joins the first at
/// t_0 + T; otherwise the first value holds before the table and the last after it.
struct WaveformTable {
  std::vector<std::array<double, 2>> rows;
  bool periodic = true;
  double value(double t, double period) const;
};

}  // namespace fsilab::fluid
