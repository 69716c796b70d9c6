#include "core/valve_phases.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace fsilab {

namespace {

void check_input(const std::vector<double>& t, const std::vector<double>& a, const std::vector<int>& contact,
                 const ValvePhaseThresholds& th) {
  const std::string where = "detect_valve_phases: ";
  if (t.empty()) throw std::invalid_argument(where + "the time series is empty");
  if (a.size() != t.size())
    throw std::invalid_argument(where + "opening area has " + std::to_string(a.size()) + " samples, time has " +
                                std::to_string(t.size()) + " (expected the same)");
  if (!contact.empty() && contact.size() != t.size())
    throw std::invalid_argument(where + "contact flag has " + std::to_string(contact.size()) + " samples, time has " +
                                std::to_string(t.size()) + " (expected the same, or none)");
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (!std::isfinite(a[i]) || a[i] < 0.0)
      throw std::invalid_argument(where + "opening area at sample " + std::to_string(i) + " is " +
                                  std::to_string(a[i]) + " (expected a finite value >= 0)");
    if (i > 0 && !(t[i] > t[i - 1]))
      throw std::invalid_argument(where + "time at sample " + std::to_string(i) + " (" + std::to_string(t[i]) +
                                  ") does not increase (expected strictly increasing times)");
  }
  if (!(0.0 <= th.closed && th.closed < th.rapid_closing && th.rapid_closing < th.fully_open && th.fully_open <= 1.0))
    throw std::invalid_argument(where + "thresholds closed " + std::to_string(th.closed) + ", rapid_closing " +
                                std::to_string(th.rapid_closing) + ", fully_open " + std::to_string(th.fully_open) +
                                " (expected 0 <= closed < rapid_closing < fully_open <= 1)");
}

/// The time in [t[i], t[i+1]] at which the linear interpolant of A equals `level`
/// (A[i] and A[i+1] on either side of it).
double crossing(const std::vector<double>& t, const std::vector<double>& a, std::size_t i, double level) {
  const double da = a[i + 1] - a[i];
  if (da == 0.0) return t[i];
  const double s = std::clamp((level - a[i]) / da, 0.0, 1.0);
  return t[i] + s * (t[i + 1] - t[i]);
}

/// Where the closing ends: the first sample k >= from with A[k] <= closed or the flag on.
struct Closure {
  std::size_t sample = 0;
  double time = 0.0;
};
std::optional<Closure> find_closure(const std::vector<double>& t, const std::vector<double>& a,
                                    const std::vector<int>& contact, std::size_t from, double closed) {
  for (std::size_t k = from; k < t.size(); ++k) {
    const bool touching = !contact.empty() && contact[k] != 0;
    if (touching) return Closure{k, t[k]};
    if (a[k] <= closed) return Closure{k, k > 0 ? crossing(t, a, k - 1, closed) : t[k]};
  }
  return std::nullopt;
}

/// The last fall below `level` in samples [from, last]: the crossing after the last sample at
/// or above it; none if A is still at or above it at `last` (or never reaches it).
std::optional<double> last_fall(const std::vector<double>& t, const std::vector<double>& a, std::size_t from,
                                std::size_t last, double level, std::size_t& sample) {
  for (std::size_t i = last + 1; i-- > from;)
    if (a[i] >= level) {
      if (i == last) return std::nullopt;
      sample = i;
      return crossing(t, a, i, level);
    }
  return std::nullopt;
}

/// The opening phase: its start, and the first sample at or above the fully-open level.
std::size_t detect_opening(const std::vector<double>& t, const std::vector<double>& a, double closed, double open,
                           ValvePhases& p) {
  std::size_t first_open = 0;
  while (a[first_open] < open) ++first_open;  // A_max >= open, so this stops
  if (first_open == 0) {
    p.quasi_steady.start = t[0];  // open from the first sample: the opening was not seen
    return 0;
  }
  std::size_t start = 0;
  while (a[start] <= closed) ++start;  // a[first_open] > closed, so this stops
  p.rapid_opening.start = start == 0 ? t[0] : crossing(t, a, start - 1, closed);
  p.rapid_opening.end = crossing(t, a, first_open - 1, open);
  p.quasi_steady.start = p.rapid_opening.end;
  return first_open;
}

/// Contact, release and reopening after the closure at sample k: the contact flag's first
/// sample on while the valve stays closed, its first sample off after that, and the first
/// time A rises above the closed level with the flag off.
void detect_contact_and_reopening(const std::vector<double>& t, const std::vector<double>& a,
                                  const std::vector<int>& contact, std::size_t k, double closed, ValvePhases& p) {
  if (contact.empty()) p.contact_time = p.closure_time;
  for (std::size_t m = k; m < t.size(); ++m) {
    const bool touching = !contact.empty() && contact[m] != 0;
    if (touching && !p.contact_time) p.contact_time = t[m];
    if (!touching && !contact.empty() && p.contact_time && !p.release_time) p.release_time = t[m];
    if (m > k && !touching && a[m] > closed) {
      // Rising out of the closed level, or already above it when the contact was released
      // (then not before the release: a closed valve's area is zero by definition).
      const bool released_here = !contact.empty() && contact[m - 1] != 0;
      p.reopening_time = a[m - 1] <= closed && !released_here ? crossing(t, a, m - 1, closed) : t[m];
      return;
    }
  }
}

}  // namespace

ValvePhases detect_valve_phases(const std::vector<double>& t, const std::vector<double>& a,
                                const std::vector<int>& contact, const ValvePhaseThresholds& th) {
  check_input(t, a, contact, th);
  ValvePhases p;
  p.thresholds = th;
  const auto peak = std::max_element(a.begin(), a.end());
  p.max_area = *peak;
  p.max_area_time = t[static_cast<std::size_t>(peak - a.begin())];
  if (!(p.max_area > 0.0)) return p;  // never opens: no phase to report

  const double closed = th.closed * p.max_area, quarter = th.rapid_closing * p.max_area;
  const double open = th.fully_open * p.max_area;
  const std::size_t first_open = detect_opening(t, a, closed, open, p);

  const auto closure = find_closure(t, a, contact, first_open, closed);
  const std::size_t last = closure ? closure->sample : t.size() - 1;
  if (closure) p.closure_time = closure->time;
  const std::optional<double> end = p.closure_time;

  std::size_t fall = first_open;
  const auto slow_start = last_fall(t, a, first_open, last, open, fall);
  p.quasi_steady.end = slow_start ? slow_start : end;
  if (slow_start) {
    const auto rapid_start = last_fall(t, a, fall, last, quarter, fall);
    p.slow_closing = {slow_start, rapid_start ? rapid_start : end};
    if (rapid_start) p.rapid_closing = {rapid_start, end};
  }
  if (closure) detect_contact_and_reopening(t, a, contact, closure->sample, closed, p);
  return p;
}

nlohmann::json to_json(const ValvePhases& p) {
  auto value = [](const std::optional<double>& v) { return v ? nlohmann::json(*v) : nlohmann::json(nullptr); };
  auto phase = [&](const ValvePhase& ph) {
    return nlohmann::json{{"start", value(ph.start)}, {"end", value(ph.end)}, {"duration", value(ph.duration())}};
  };
  return {{"max_area", p.max_area},
          {"max_area_time", p.max_area_time},
          {"thresholds",
           {{"closed", p.thresholds.closed},
            {"rapid_closing", p.thresholds.rapid_closing},
            {"fully_open", p.thresholds.fully_open}}},
          {"phases",
           {{"rapid_opening", phase(p.rapid_opening)},
            {"quasi_steady", phase(p.quasi_steady)},
            {"slow_closing", phase(p.slow_closing)},
            {"rapid_closing", phase(p.rapid_closing)}}},
          {"closure_time", value(p.closure_time)},
          {"contact_time", value(p.contact_time)},
          {"release_time", value(p.release_time)},
          {"reopening_time", value(p.reopening_time)}};
}

}  // namespace fsilab
