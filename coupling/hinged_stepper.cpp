#include "coupling/hinged_stepper.hpp"

#include "core/quantity.hpp"
#include "core/time_series.hpp"
#include "fluid/mesh_quality.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <stdexcept>

namespace fsilab::coupling {

namespace {

using nlohmann::json;

constexpr double kDegree = M_PI / 180.0;

double lock_value(solid::Stop stop) {
  return stop == solid::Stop::open ? 1.0 : stop == solid::Stop::closed ? -1.0 : 0.0;
}

}  // namespace

HingedStepper::HingedStepper(HingedProblem& problem, RunRecord& record)
    : problem_(&problem),
      record_(&record),
      coupling_(*problem.flow, *problem.leaflets),
      ghosted_(problem.fluid->space().overlap_map()) {
  // A run that starts away from the mesh's angle first moves the fluid mesh there; the mesh
  // velocity this writes is replaced by the first step's.
  InterfaceVector x0 = problem.interface->new_vector();
  problem.leaflets->interface_motion(x0);
  if (fixed_point::max_norm(x0) > 0.0) {
    problem.flow->begin_step(0, 0.0, 1.0);
    problem.flow->set_interface_motion(x0);
  }
  problem.predictor->push(x0);
  for (int k = 0; k < problem.leaflets->size(); ++k) stops_.push_back(problem.leaflets->leaflet(k).leaflet().stop());
}

void HingedStepper::advance(long n, double t, double dt, StepReport& row, StepQuantities& quantities) {
  HingedProblem& p = *problem_;
  coupling_.begin_step(n, t, dt);
  InterfaceVector x = p.predictor->predict();
  const fixed_point::IterationReport report = p.scheme->solve_step(coupling_.map(), x, p.criteria);
  const ParticipantReport& flow = p.flow->report();
  const ParticipantReport& leaflets = p.leaflets->report();
  for (const ParticipantReport* r : {&flow, &leaflets})
    for (const auto& [phase, seconds] : r->seconds) record_->add_phase_seconds(phase, seconds);
  record_->add_phase_seconds("acceleration", report.acceleration_seconds);
  if (p.verbose && p.fluid_mesh.rank() == 0) {
    std::string res;
    for (double rn : report.residual_norms) res += fmt::format(" {:.2e}", rn);
    std::cout << fmt::format("  step {} t {:.4f}: {} {} its, residuals{}\n", n, t, report.scheme, report.iterations,
                             res);
  }
  if (!report.converged() && report.status != fixed_point::IterationStatus::single_pass)
    throw Diverged(fmt::format("coupling {}: {}", to_string(report.status), report.reason));
  p.predictor->push(x);
  if (p.reset_at_stops && stops_changed()) {
    // A lock or a release changes the interface's motion at once (a disc stops, or is let go):
    // extrapolated from the steps before, the next first iterate carries the old motion on, and
    // the scheme's secant history describes the map before the switch.
    p.predictor->restore({x});
    p.scheme->reset();
  }

  total_coupling_ += report.iterations;
  max_coupling_ = std::max<long>(max_coupling_, report.iterations);
  total_fluid_ += flow.iterations;
  row.iterations.coupling = report.iterations;
  row.iterations.nonlinear = flow.iterations;
  row.iterations.linear = flow.linear_iterations;
  measure(quantities);
  row.values.push_back({"min_quality", fluid::mesh_quality(p.fluid_mesh).min_quality});
  row.values.push_back({"fluid_newton", static_cast<double>(flow.iterations)});
  row.values.push_back({"coupling_residual", report.residual_norms.empty() ? 0.0 : report.residual_norms.back()});
  if (!report.updates.empty()) row.values.push_back({"omega", report.updates.back().omega});
  row.values.push_back({"fluid_seconds", flow.seconds_in("fluid")});
  row.values.push_back({"mesh_motion_seconds", flow.seconds_in("mesh_motion")});
  row.values.push_back({"leaflet_seconds", leaflets.seconds_in("leaflet")});
}

bool HingedStepper::stops_changed() {
  bool changed = false;
  for (int k = 0; k < problem_->leaflets->size(); ++k) {
    const solid::Stop now = problem_->leaflets->leaflet(k).leaflet().stop();
    changed = changed || now != stops_[static_cast<std::size_t>(k)];
    stops_[static_cast<std::size_t>(k)] = now;
  }
  return changed;
}

double HingedStepper::mean_pressure(const std::vector<std::unique_ptr<PointProbe>>& line) {
  double sum = 0.0;
  for (const auto& probe : line) sum += probe->evaluate(ghosted_).back();  // pressure is the last component
  return sum / static_cast<double>(line.size());
}

void HingedStepper::measure(StepQuantities& quantities) {
  HingedProblem& p = *problem_;
  for (int k = 0; k < p.leaflets->size(); ++k) {
    const RigidLeafletParticipant& l = p.leaflets->leaflet(k);
    const std::string& name = p.leaflet_names[static_cast<std::size_t>(k)];
    quantities.push_back({name + "_angle", l.leaflet().angle() / kDegree});
    quantities.push_back({name + "_rate", l.leaflet().angular_velocity() / kDegree});
    quantities.push_back({name + "_lock", lock_value(l.leaflet().stop())});
    quantities.push_back({name + "_moment", l.moment_at(l.leaflet().angle())});
  }
  for (const auto& [name, tags] : p.flow_rates) quantities.push_back({name, p.fluid->flow_rate(tags)});
  p.fluid->space().to_ghosted(p.fluid->solution(), ghosted_);
  quantities.push_back({"dp", mean_pressure(p.upstream) - mean_pressure(p.downstream)});
}

json HingedStepper::totals() const {
  return {{"total_coupling", total_coupling_}, {"max_coupling", max_coupling_}, {"total_fluid", total_fluid_}};
}

void HingedStepper::restore_totals(const json& j) {
  total_coupling_ = j.at("total_coupling");
  max_coupling_ = j.at("max_coupling");
  total_fluid_ = j.at("total_fluid");
}

void HingedStepper::write_checkpoint(const std::string&, long, double, const json&) {}

ResumedState HingedStepper::read_checkpoint(const std::string& path, double, bool) {
  throw std::runtime_error(fmt::format(
      "coupling.restart: the partitioned model with hinged leaflets writes no checkpoints yet, so {} cannot be "
      "resumed",
      path));
}

json HingedStepper::quantity(const std::string&, const std::vector<double>& t, const std::vector<double>& y,
                             const json& reference) const {
  json q = compared_value(y.back(), reference);
  std::vector<double> negated(y.size());
  for (std::size_t i = 0; i < y.size(); ++i) negated[i] = -y[i];
  const Maximum high = maximum(t, y), low = maximum(t, negated);
  q["max"] = high.value;
  q["t_max"] = high.time;
  q["min"] = -low.value;
  q["t_min"] = low.time;
  return q;
}

void HingedStepper::finish(RunRecord& record, long steps) {
  const HingedProblem& p = *problem_;
  const double mean = steps > 0 ? static_cast<double>(total_coupling_) / static_cast<double>(steps) : 0.0;
  record.set_quantity("coupling_iterations", {{"total", total_coupling_}, {"mean", mean}, {"max", max_coupling_}});
  record.set_quantity("fluid_newton_iterations", {{"total", total_fluid_}});
  record.set_quantity("coupling_scheme", {{"name", p.scheme->name()}, {"settings", p.scheme->settings()}});
  json events = json::object(), inertia = json::object();
  for (int k = 0; k < p.leaflets->size(); ++k) {
    const std::string& name = p.leaflet_names[static_cast<std::size_t>(k)];
    json list = json::array();
    for (const solid::HingeEvent& e : p.leaflets->leaflet(k).leaflet().events())
      list.push_back({{"time", e.time}, {"stop", solid::to_string(e.stop)}, {"event", e.locked ? "lock" : "release"}});
    events[name] = list;
    inertia[name] = p.inertia[static_cast<std::size_t>(k)];
  }
  record.set_quantity("hinge_events", events);
  record.set_quantity("hinge_inertia", {{"value", inertia}, {"unit", p.fluid_mesh.dim == 2 ? "kg m^2/m" : "kg m^2"}});
  if (p.fluid_mesh.rank() == 0)
    std::cout << fmt::format("  coupling iterations: mean {:.2f}, max {}\n", mean, max_coupling_);
}

void run_hinged_fsi(const CaseFile& case_file, RunRecord& record) {
  if (case_file.settings.at("time").value("steady", false))
    throw std::runtime_error("time.steady: the case has a hinges section, whose leaflets need a march in time");
  HingedProblem problem(case_file.settings, record);
  HingedStepper stepper(problem, record);
  run_time_loop(stepper, time_loop_settings(case_file.settings, "coupling"), record);
}

}  // namespace fsilab::coupling
