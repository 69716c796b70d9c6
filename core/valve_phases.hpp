#pragma once
/// The four phases of a native valve's opening and closing (paper §5.1, after Bellhouse and
/// Talbot 1969 and Labrosse et al. 2010), detected from the opening area A(t) alone (2D: the
/// open length of the closing segment). Physics-free: any series of A >= 0 over time will do.
///
/// Levels are fractions of the largest area of the series, A_max (thresholds below):
///   rapid opening   from the first time A rises above the closed level (or from the first
///                   sample, if the valve is already open there) to the first time A reaches
///                   the fully-open level (0.9 A_max);
///   quasi-steady    from there to the last fall below 0.9 A_max before the closure;
///   slow closing    from there to the last fall below 0.25 A_max before the closure: the
///                   first three quarters of the closure, which the paper sees while the flow
///                   is still forward;
///   rapid closing   from there to the closure: the last quarter, driven by the backflow.
/// The closure is the first time, after the valve has been fully open, that A falls to the
/// closed level (0.02 A_max) or the contact flag (if given) switches on, whichever is first.
/// Instants are interpolated linearly between samples, so they are not quantized to steps.
///
/// Why "first" for the opening and "last" for the closing: a wiggle of A around a level (a
/// leaflet fluttering in the jet, solver noise) crosses it several times; taking the
/// crossing nearest the closure for the closing levels, and the first for the opening,
/// gives each phase once, whatever the wiggles in between. The closed level is above zero
/// so that noise on a closed valve's area (a gap of a fraction of a cell) is no reopening.
///
/// A phase is reported only as far as the series shows it: its start is absent where the
/// series never enters it, its end where the series ends inside it (a valve still open at
/// the end has a quasi-steady phase without an end and no closing phases). Only the first
/// cycle is analysed; the reopening of the next one is reported as an instant.

#include <nlohmann/json.hpp>

#include <optional>
#include <vector>

namespace fsilab {

/// Levels as fractions of A_max; 0 <= closed < rapid_closing < fully_open <= 1.
struct ValvePhaseThresholds {
  double closed = 0.02;         ///< A <= closed A_max counts as closed
  double rapid_closing = 0.25;  ///< slow and rapid closing meet at A = rapid_closing A_max
  double fully_open = 0.9;      ///< A >= fully_open A_max counts as fully open
};

struct ValvePhase {
  std::optional<double> start, end;
  std::optional<double> duration() const {
    if (start && end) return *end - *start;
    return std::nullopt;
  }
};

struct ValvePhases {
  ValvePhaseThresholds thresholds;
  double max_area = 0.0, max_area_time = 0.0;  ///< A_max and its (first) sample time
  ValvePhase rapid_opening, quasi_steady, slow_closing, rapid_closing;
  std::optional<double> closure_time;  ///< end of the closing: A at the closed level, or contact
  /// With a contact flag: the first sample with the flag on after full opening; without one:
  /// the closure time (A at the closed level).
  std::optional<double> contact_time;
  std::optional<double> release_time;    ///< with a flag: first sample after contact with it off
  std::optional<double> reopening_time;  ///< A rises above the closed level again after closure
};

/// Phases of the series A(t). `time` strictly increasing, `area` finite and >= 0, the same
/// length; `contact` empty or one entry per sample (nonzero: the leaflets are in contact).
/// Throws std::invalid_argument naming what is wrong with the input.
ValvePhases detect_valve_phases(const std::vector<double>& time, const std::vector<double>& area,
                                const std::vector<int>& contact = {}, const ValvePhaseThresholds& thresholds = {});

/// For summary.json: {"max_area", "max_area_time", "thresholds", "phases": {"rapid_opening":
/// {"start", "end", "duration"}, "quasi_steady", "slow_closing", "rapid_closing"},
/// "closure_time", "contact_time", "release_time", "reopening_time"}; absent values are null.
nlohmann::json to_json(const ValvePhases& phases);

}  // namespace fsilab
