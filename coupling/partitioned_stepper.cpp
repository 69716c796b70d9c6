#include "coupling/partitioned_stepper.hpp"

#include "core/quantity.hpp"
#include "core/time_series.hpp"
#include "fluid/mesh_quality.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <iostream>

namespace fsilab::coupling {

namespace {

using nlohmann::json;

}  // namespace

PartitionedStepper::PartitionedStepper(PartitionedProblem& problem, RunRecord& record)
    : problem_(&problem),
      record_(&record),
      coupling_(*problem.flow, *problem.structure),
      checkpoint_(problem.fluid_mesh, *problem.fluid, *problem.solid, *problem.interface, *problem.predictor,
                  *problem.scheme, problem.solid_case.dt),
      solid_ghosted_(problem.solid_operator->space().overlap_map()) {
  problem.predictor->push(problem.interface->new_vector());
  if (!problem.valve.is_null())
    valve_ = std::make_unique<PartitionedValve>(problem, problem.valve, problem.fluid_parameters.inflow.boundaries);
}

void PartitionedStepper::advance(long n, double t, double dt, StepReport& row, StepQuantities& quantities) {
  PartitionedProblem& p = *problem_;
  scheme_at_step_start_ = p.scheme->carried_state();
  coupling_.begin_step(n, t, dt);
  InterfaceVector x = p.predictor->predict();
  const fixed_point::IterationReport report = p.scheme->solve_step(coupling_.map(), x, p.criteria);
  const ParticipantReport& flow = p.flow->report();
  const ParticipantReport& structure = p.structure->report();
  for (const ParticipantReport* r : {&flow, &structure})
    for (const auto& [phase, seconds] : r->seconds) record_->add_phase_seconds(phase, seconds);
  record_->add_phase_seconds("acceleration", report.acceleration_seconds);
  if (p.verbose && p.fluid_mesh.rank() == 0) {
    std::string res;
    for (double rn : report.residual_norms) res += fmt::format(" {:.2e}", rn);
    std::cout << fmt::format("  step {} t {:.4f}: {} {} its, residuals{}\n", n, t, report.scheme, report.iterations,
                             res);
  }
  if (!report.converged() && report.status != fixed_point::IterationStatus::single_pass)
    throw Diverged(fmt::format("coupling {}: {}", to_string(report.status), report.reason));  // the loop names the step
  p.predictor->push(x);

  totals_.coupling += report.iterations;
  totals_.max_coupling = std::max<long>(totals_.max_coupling, report.iterations);
  totals_.fluid += flow.iterations;
  totals_.solid += structure.iterations;
  totals_.fluid_factorizations += flow.factorizations;
  row.iterations.coupling = report.iterations;
  row.iterations.nonlinear = flow.iterations + structure.iterations;
  row.iterations.linear = flow.linear_iterations + structure.linear_iterations;
  measure(x, quantities);
  if (valve_) {
    const bool was_closed = valve_->closed();
    valve_->after_step(t, quantities);
    if (valve_->closed() != was_closed) {
      // A closure or a release changes the interface's motion at once (the tips stop, or are
      // let go): extrapolated from the steps before, the first iterate would carry the tips on
      // into the plug, and the scheme's secant history describes the map before the switch.
      p.predictor->restore({x});
      p.scheme->reset();
    }
  }
  row.values.push_back({"min_quality", fluid::mesh_quality(p.fluid_mesh).min_quality});
  row.values.push_back({"fluid_newton", static_cast<double>(flow.iterations)});
  row.values.push_back({"solid_newton", static_cast<double>(structure.iterations)});
  row.values.push_back({"coupling_residual", report.residual_norms.empty() ? 0.0 : report.residual_norms.back()});
  if (!report.updates.empty()) row.values.push_back({"omega", report.updates.back().omega});
  row.values.push_back({"fluid_seconds", flow.seconds_in("fluid")});
  row.values.push_back({"solid_seconds", structure.seconds_in("solid")});
  row.values.push_back({"mesh_motion_seconds", flow.seconds_in("mesh_motion")});
}

bool PartitionedStepper::on_diverged(double) {
  coupling_.rewind();
  problem_->scheme->restore(scheme_at_step_start_);
  return true;
}

void PartitionedStepper::measure(const InterfaceVector& x, StepQuantities& quantities) {
  PartitionedProblem& p = *problem_;
  if (p.probe) {
    p.solid_operator->space().to_ghosted(p.solid->displacement(), solid_ghosted_);
    const auto a = p.probe->evaluate(solid_ghosted_);
    quantities.push_back({"ux_A", a[0]});
    quantities.push_back({"uy_A", a[1]});
    if (a.size() > 2) quantities.push_back({"uz_A", a[2]});
  }
  if (!p.body.empty()) {
    const auto f = p.fluid->force_on(p.body);
    quantities.push_back({"drag", f[0]});
    quantities.push_back({"lift", f[1]});
    if (p.fluid_mesh.dim == 3) quantities.push_back({"side_force", f[2]});
  }
  for (const auto& [name, tags] : p.flow_rates) quantities.push_back({name, p.fluid->flow_rate(tags)});
  const InterfaceMap::Largest largest = p.interface->largest(x);
  quantities.push_back({"u_interface_max", largest.value});
  quantities.push_back({"x_interface_max", largest.position[0]});  // where: a travelling bulge moves
}

json PartitionedStepper::totals() const {
  return {{"total_coupling", totals_.coupling},
          {"max_coupling", totals_.max_coupling},
          {"total_fluid", totals_.fluid},
          {"total_solid", totals_.solid},
          {"total_fluid_factorizations", totals_.fluid_factorizations}};
}

void PartitionedStepper::restore_totals(const json& j) {
  totals_.coupling = j.at("total_coupling");
  totals_.max_coupling = j.at("max_coupling");
  totals_.fluid = j.at("total_fluid");
  totals_.solid = j.at("total_solid");
  totals_.fluid_factorizations = j.value("total_fluid_factorizations", 0L);
}

void PartitionedStepper::write_checkpoint(const std::string& path, long step, double time, const json& run) {
  if (!valve_) return checkpoint_.write(path, step, time, run);
  json with_valve = run;
  with_valve["valve"] = valve_->state();
  checkpoint_.write(path, step, time, with_valve);
}

ResumedState PartitionedStepper::read_checkpoint(const std::string& path, double dt, bool new_dt_allowed) {
  ResumedState resumed;
  resumed.state = checkpoint_.read(path, new_dt_allowed, &resumed.new_dt);
  resumed.run = resumed.state.metadata.at("run");
  if (valve_) valve_->restore(resumed.run.at("valve"));
  if (resumed.new_dt)
    resumed.note = fmt::format(", dt {} -> {}: predictor from the last state, {} starts afresh",
                               resumed.state.metadata.at("case").at("dt").get<double>(), dt, problem_->scheme->name());
  return resumed;
}

json PartitionedStepper::quantity(const std::string&, const std::vector<double>& t, const std::vector<double>& y,
                                  const json& reference) const {
  json q = reference.is_array() ? series_quantity(t, y, reference) : compared_value(y.back(), reference);
  const Maximum high = maximum(t, y);
  std::vector<double> negated(y.size());
  for (std::size_t i = 0; i < y.size(); ++i) negated[i] = -y[i];
  const Maximum low = maximum(t, negated);
  q["max"] = high.value;
  q["t_max"] = high.time;
  q["min"] = -low.value;
  q["t_min"] = low.time;
  return q;
}

void PartitionedStepper::finish(RunRecord& record, long steps) {
  const PartitionedProblem& p = *problem_;
  const double mean = steps > 0 ? static_cast<double>(totals_.coupling) / static_cast<double>(steps) : 0.0;
  record.set_quantity("coupling_iterations",
                      {{"total", totals_.coupling}, {"mean", mean}, {"max", totals_.max_coupling}});
  record.set_quantity("fluid_newton_iterations", {{"total", totals_.fluid}});
  record.set_quantity("solid_newton_iterations", {{"total", totals_.solid}});
  if (p.fluid_parameters.nonlinear.refactor_contraction > 0.0)  // else it equals the fluid's Newton iterations
    record.set_quantity("fluid_factorizations", {{"total", totals_.fluid_factorizations}});
  record.set_quantity("coupling_scheme", {{"name", p.scheme->name()}, {"settings", p.scheme->settings()}});
  if (valve_) record.set_quantity("valve_contact", {{"events", valve_->events()}});
  if (p.fluid_mesh.rank() == 0)
    std::cout << fmt::format("  coupling iterations: mean {:.2f}, max {}\n", mean, totals_.max_coupling);
}

}  // namespace fsilab::coupling
