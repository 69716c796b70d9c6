#pragma once
/// What a valve run of the unified continuum measures each step (issue 19 §E): the contact
/// switch (contact.hpp) and the leaflets' minimal distance, the opening (the open measure of
/// the closing surface), the flow rate through the inlet, the transvalvular pressure drop
/// (mean pressure upstream minus downstream), and the largest von Mises stress of each
/// leaflet (paper eq. 16, of the leaflet's cells at its surface, where bending puts it).

#include "core/run_record.hpp"
#include "core/time_loop.hpp"
#include "unified/contact.hpp"

#include <nlohmann/json.hpp>

#include <memory>
#include <string>
#include <vector>

namespace fsilab::unified {

class UnifiedContinuum;

class ValveMonitor {
 public:
  /// `valve`: the case's valve section; `inlet`: the inflow's facet groups (collective).
  ValveMonitor(const UnifiedContinuum& uc, const nlohmann::json& valve, const std::vector<std::string>& inlet);

  /// The factor on the inflow at time t: 1 while the valve is open; once it has closed, the
  /// inflow (the end-systolic backflow) goes to zero over `inflow_stop` with a cosine ramp —
  /// the paper's "zero in diastole once the valve is closed". A Dirichlet inlet makes the
  /// ventricle a closed chamber, so a backflow still prescribed behind a closed valve would
  /// have to come out of the valve's deflection alone.
  double inflow_factor(double t) const;
  /// Whether the inflow is imposed in the step that ends at t: with `diastole_inlet: pressure`
  /// not once the closed valve's inflow has stopped, until the release. The ventricle then
  /// relaxes to the outlet's pressure instead of staying a sealed chamber: a Dirichlet inlet
  /// keeps the closure's suction locked in behind the valve (-525 Pa on the coarse mesh), and
  /// at the release it pulls the freed tips together.
  bool inflow_imposed(double t) const;
  /// After the step that ended at t: switches the contact, adds the step's quantities.
  void after_step(UnifiedContinuum& uc, double t, StepQuantities& quantities);

  /// The phases of the opening (core/valve_phases.hpp) and the contact events, into summary.json.
  void finish(RunRecord& record) const;
  /// Contact events (time, closed/released) so far.
  const nlohmann::json& events() const { return events_; }
  /// The switch's state, the events and the opening's series, for a checkpoint, and back.
  nlohmann::json state() const;
  void restore(UnifiedContinuum& uc, const nlohmann::json& state);

 private:
  double von_mises_max(const UnifiedContinuum& uc, const std::vector<char>& cells) const;

  std::unique_ptr<ValveContact> contact_;
  std::vector<std::vector<int>> leaflets_;
  std::vector<std::vector<char>> leaflet_cells_;  ///< per leaflet, per local cell: at its surface
  std::vector<int> closing_, inlet_, upstream_, downstream_;
  double shear_modulus_ = 0.0;
  double inflow_stop_ = 0.0;
  bool free_diastole_ = false;  ///< diastole_inlet: pressure
  nlohmann::json events_ = nlohmann::json::array();
  std::vector<double> times_, areas_;  ///< the opening's series, for its phases
  std::vector<int> contacts_;
};

}  // namespace fsilab::unified
