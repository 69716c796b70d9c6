#include "coupling/partitioned_fsi.hpp"

#include "core/progress.hpp"
#include "core/quantity.hpp"
#include "coupling/partitioned_problem.hpp"
#include "coupling/partitioned_stepper.hpp"

#include <fmt/format.h>

#include <cmath>
#include <iostream>

namespace fsilab {
// INTERIM until core/time_loop.cpp lands on main: removed at the merge.
nlohmann::json TimeStepper::quantity(const std::string&, const std::vector<double>& t, const std::vector<double>& y,
                                     const nlohmann::json& reference) const {
  return series_quantity(t, y, reference);
}
}  // namespace fsilab

namespace fsilab::coupling {

namespace {
using nlohmann::json;
}

// INTERIM: today's loop over the stepper, until run_time_loop lands.
void run_fsi(const CaseFile& case_file, RunRecord& record) {
  const json& settings = case_file.settings;
  const json& cs = settings.at("coupling");
  PartitionedProblem problem(settings, record);
  PartitionedStepper stepper(problem, record);
  const double dt = problem.solid_case.dt;
  std::vector<double> times;
  std::vector<std::pair<std::string, std::vector<double>>> series;
  long n0 = 0, first_step = 1;
  double t0 = 0.0;
  if (cs.contains("restart")) {
    const std::string path = cs.at("restart");
    const ResumedState r = stepper.read_checkpoint(path, dt, cs.at("restart_new_dt").get<bool>());
    if (r.new_dt) {
      n0 = r.state.step;
      t0 = r.state.time;
    }
    first_step = r.state.step + 1;
    stepper.restore_totals(r.run.at("totals"));
    times = r.run.at("times").get<std::vector<double>>();
    series = r.run.at("series").get<decltype(series)>();
    record.resume(r.state.step, r.run.value("record", json()));
    if (problem.fluid_mesh.rank() == 0)
      std::cout << fmt::format("  resumed from {} at step {} (t = {}){}\n", path, r.state.step, r.state.time, r.note);
  }
  const auto time_of = [&](long n) { return t0 + static_cast<double>(n - n0) * dt; };
  long steps = n0 + std::lround((problem.solid_case.end_time - t0) / dt);
  if (problem.solid_case.max_steps > 0) steps = std::min(steps, problem.solid_case.max_steps);
  const int checkpoint_interval = cs.at("checkpoint_interval");
  auto write_checkpoint = [&](long n) {
    auto timer = record.phase("checkpoint");
    json run = {{"totals", stepper.totals()}, {"times", times}, {"series", series}};
    run["record"] = record.carried();
    stepper.write_checkpoint((record.directory() / "checkpoint.h5").string(), n, time_of(n), run);
  };
  Progress progress(problem.fluid_mesh.comm, problem.solid_case.end_time, steps);
  progress.resumed_from(first_step - 1, time_of(first_step - 1));
  for (long n = first_step; n <= steps; ++n) {
    const double t = time_of(n);
    StepReport row, diagnostics;
    StepQuantities quantities;
    stepper.advance(n, t, dt, diagnostics, quantities);
    row.step = n;
    row.time = t;
    row.iterations = diagnostics.iterations;
    times.push_back(t);
    for (std::size_t k = 0; k < quantities.size(); ++k) {
      if (k == series.size()) series.push_back({quantities[k].first, {}});
      series[k].second.push_back(quantities[k].second);
      row.values.push_back(quantities[k]);
    }
    for (const auto& v : diagnostics.values) row.values.push_back(v);
    record.end_step(row);
    progress.update(row);
    if (checkpoint_interval > 0 && n % checkpoint_interval == 0) write_checkpoint(n);
  }
  if (checkpoint_interval == 0 || steps % checkpoint_interval != 0) write_checkpoint(steps);
  const json reference = cs.value("reference", json::object());
  for (const auto& [name, y] : series) {
    json q = stepper.quantity(name, times, y, reference.value(name, json()));
    if (q.contains("reference") && cs.contains("reference_source")) q["reference"]["source"] = cs.at("reference_source");
    record.set_quantity(name, q);
  }
  stepper.finish(record, steps);
}

}  // namespace fsilab::coupling
