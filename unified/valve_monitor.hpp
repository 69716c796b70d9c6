#pragma once
/// What a valve run of the unified continuum measures each step (issue 19 §E): the contact
/// switch (contact.hpp) and the leaflets' minimal distance, the opening (the open measure of
/// the closing surface), the flow rate through the inlet, the transvalvular pressure drop
/// (mean pressure upstream minus downstream), and the largest von Mises stress of each
/// leaflet (paper eq. 16, of the leaflet's cells at its surface, where bending puts it).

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

  /// After the step that ended at t: switches the contact, adds the step's quantities.
  void after_step(UnifiedContinuum& uc, double t, StepQuantities& quantities);

  /// Contact events (time, closed/released) so far.
  const nlohmann::json& events() const { return events_; }
  std::vector<double> state() const;
  void restore(const std::vector<double>& state, const nlohmann::json& events);

 private:
  double von_mises_max(const UnifiedContinuum& uc, const std::vector<char>& cells) const;

  std::unique_ptr<ValveContact> contact_;
  std::vector<std::vector<int>> leaflets_;
  std::vector<std::vector<char>> leaflet_cells_;  ///< per leaflet, per local cell: at its surface
  std::vector<int> closing_, inlet_, upstream_, downstream_;
  double shear_modulus_ = 0.0;
  nlohmann::json events_ = nlohmann::json::array();
};

}  // namespace fsilab::unified
