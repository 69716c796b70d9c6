#pragma once
/// One side of the Dirichlet–Neumann coupling (DESIGN §3.3): the flow takes the interface
/// motion and gives the interface load, a structure (the elastic solid, the rigid hinged
/// leaflet) takes the load and gives the motion. Each redoes its step from the state of
/// t^{n-1} as often as the coupling iterates, so begin_step keeps that state and redo_step
/// returns to it; what a step's solves cost is summed in report() from begin_step on.
///
/// Interface data (interface_map.hpp fixes the layouts):
///  * motion: the displacement of the interface vertices from their reference positions, an
///    InterfaceVector (this rank's entries, dim per vertex);
///  * load: the fluid's residual-form nodal forces at the interface vertices the fluid owns on
///    this rank (InterfaceMap::fluid_owned_vertices order, dim per vertex) — the rows whose sum
///    is the fluid's force on the body, so that a structure feels the force the fluid reports.

#include "core/stopwatch.hpp"
#include "coupling/interface_vector.hpp"

#include <Eigen/Core>

#include <string>
#include <utility>
#include <vector>

namespace fsilab::coupling {

using InterfaceLoad = Eigen::VectorXd;

/// The cost of a participant's solves within one step.
struct ParticipantReport {
  int iterations = 0;  ///< nonlinear (Newton) iterations
  long linear_iterations = 0;
  int factorizations = 0;
  /// Wall seconds per phase ("fluid", "mesh_motion", ...), in the order first spent.
  std::vector<std::pair<std::string, double>> seconds;

  void add_seconds(const std::string& phase, double s);
  double seconds_in(const std::string& phase) const;  ///< 0 for a phase not spent

  /// Adds the wall seconds of its own lifetime to a phase: { auto t = report.time("fluid"); ... }
  class Timer {
   public:
    Timer(ParticipantReport& report, std::string phase)
        : report_(&report), phase_(std::move(phase)), start_(SteadyClock::now()) {}
    Timer(const Timer&) = delete;
    Timer& operator=(const Timer&) = delete;
    ~Timer() { report_->add_seconds(phase_, seconds_since(start_)); }

   private:
    ParticipantReport* report_;
    std::string phase_;
    SteadyClock::time_point start_;
  };
  [[nodiscard]] Timer time(std::string phase) { return Timer(*this, std::move(phase)); }
};

class Participant {
 public:
  virtual ~Participant() = default;

  /// Step n, from t - dt to t, starts from the current state: it is what redo_step returns to.
  /// Resets the report.
  virtual void begin_step(long n, double t, double dt) = 0;
  /// Back to the state begin_step kept (a coupling iteration redoes the step).
  virtual void redo_step() = 0;
  /// Solves the step with the interface data last set. Throws Diverged when it fails.
  virtual void solve() = 0;

  /// The Dirichlet side's input and output; a participant that has none throws std::logic_error.
  virtual void set_interface_motion(const InterfaceVector& x);
  virtual void interface_load(InterfaceLoad& load) const;
  /// The Neumann side's.
  virtual void set_interface_load(const InterfaceLoad& load);
  virtual void interface_motion(InterfaceVector& x) const;

  virtual const ParticipantReport& report() const = 0;
};

}  // namespace fsilab::coupling
