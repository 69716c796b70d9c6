#include "coupling/run_added_mass_model.hpp"

#include "core/progress.hpp"
#include "core/quantity.hpp"
#include "coupling/added_mass_model.hpp"
#include "fixed_point/factory.hpp"
#include "coupling/predictor.hpp"

#include <fmt/format.h>

#include <cmath>
#include <iostream>
#include <memory>

namespace fsilab::coupling {

namespace {

using nlohmann::json;

// The wall at the axis: the channel is closed and the model has left its range.
void check_wall(const AddedMassModel& wall, double height, long step) {
  const double largest = wall.displacement().cwiseAbs().sum();  // bounds max_x |w(x)|
  if (!std::isfinite(largest) || largest >= height)
    throw Diverged(
        fmt::format("step {} (t = {:.6g} s): the wall displacement reached {:.3g} m, beyond the "
                    "channel height {:.3g} m: the coupling is unstable",
                    step, wall.time(), largest, height));
}

/// Step n of the partitioned wall: the scheme iterates the Dirichlet–Neumann pass to the step's
/// interface state, which the wall then takes; the row gets the coupling's entries.
void coupled_step(AddedMassModel& wall, fixed_point::Acceleration& scheme, InterfacePredictor& predictor,
                  const fixed_point::ConvergenceCriteria& criteria, long n, double dt, StepReport& row) {
  const fixed_point::FixedPointMap H = [&wall](const InterfaceVector& x, InterfaceVector& x_tilde) {
    x_tilde.local() = wall.pass(x.local());
  };
  InterfaceVector x = predictor.predict();
  const fixed_point::IterationReport report = scheme.solve_step(H, x, criteria);
  if (!report.converged() && report.status != fixed_point::IterationStatus::single_pass)
    throw Diverged(fmt::format("step {} (t = {:.6g} s): coupling {}: {}", n, wall.time() + dt, to_string(report.status),
                               report.reason));
  predictor.push(x);
  wall.advance(x.local());
  row.iterations.coupling = report.iterations;
  row.values.push_back({"coupling_residual", report.residual_norms.empty() ? 0.0 : report.residual_norms.back()});
  if (!report.updates.empty()) row.values.push_back({"omega", report.updates.back().omega});
}

}  // namespace

void run_added_mass_model(const CaseFile& case_file, RunRecord& record) {
  const json& settings = case_file.settings;
  const json& cs = settings.at("coupling");
  const std::string strategy = settings.at("strategy");
  const AddedMassModelParameters parameters = AddedMassModelParameters::from_json(settings.at("model"));
  const double dt = settings.at("time").at("dt");
  const double end = settings.at("time").at("end");
  long steps = std::lround(end / dt);
  if (settings.at("time").contains("steps")) steps = std::min(steps, settings["time"]["steps"].get<long>());

  AddedMassModel wall(parameters, dt), reference(parameters, dt);
  const int order = cs.at("predictor_order");
  const AddedMassPrediction prediction = wall.predict(order);
  record.set_mesh(0, 0, {{"interface", wall.modes()}});
  record.set_quantity("prediction", prediction.to_json());

  const bool monolithic = strategy == "unified";
  std::unique_ptr<fixed_point::Acceleration> scheme;
  if (!monolithic) scheme = fixed_point::make_acceleration(strategy, cs.value(strategy, json::object()));
  const fixed_point::ConvergenceCriteria criteria =
      fixed_point::criteria_from_json(cs.value("convergence", json::object()));
  InterfacePredictor predictor(order);
  predictor.push(InterfaceVector(MPI_COMM_SELF, Eigen::VectorXd::Zero(wall.modes())));
  if (record.rank() == 0)
    std::cout << fmt::format(
        "  added-mass model, {}: {} modes, density ratio {}, sigma_1 {:.4g} (critical ratio {:.4g}), "
        "explicit amplification {:.4g}\n",
        strategy, wall.modes(), parameters.density_ratio, prediction.sigma_max, prediction.critical_density_ratio,
        prediction.explicit_amplification);

  Progress progress(MPI_COMM_SELF, end, steps);
  long total_coupling = 0, max_coupling = 0;
  double largest = 0.0, largest_reference = 0.0, largest_difference = 0.0;
  for (long n = 1; n <= steps; ++n) {
    StepReport row;
    row.step = n;
    if (monolithic) {
      wall.advance(wall.monolithic_step());
      row.iterations.nonlinear = 1;  // one linear solve, exact
    } else {
      coupled_step(wall, *scheme, predictor, criteria, n, dt, row);
      total_coupling += row.iterations.coupling;
      max_coupling = std::max<long>(max_coupling, row.iterations.coupling);
    }
    reference.advance(reference.monolithic_step());
    row.time = wall.time();
    const double w = wall.midpoint_displacement(), w_ref = reference.midpoint_displacement();
    largest = std::max(largest, std::abs(w));
    largest_reference = std::max(largest_reference, std::abs(w_ref));
    largest_difference = std::max(largest_difference, std::abs(w - w_ref));
    row.values.insert(row.values.begin(), {{"w_mid", w}, {"w_mid_monolithic", w_ref}, {"energy", wall.energy()}});
    record.end_step(row);
    progress.update(row);
    check_wall(wall, parameters.height, n);
  }

  json w_mid = compared_value(largest, largest_reference);
  w_mid["reference"]["source"] = "the monolithic step of the same model, dt and end";
  w_mid["largest_difference"] = largest_difference;
  record.set_quantity("w_mid", w_mid);
  if (!monolithic) {
    const double mean = steps > 0 ? static_cast<double>(total_coupling) / static_cast<double>(steps) : 0.0;
    record.set_quantity("coupling_iterations", {{"total", total_coupling}, {"mean", mean}, {"max", max_coupling}});
    record.set_quantity("coupling_scheme", {{"name", scheme->name()}, {"settings", scheme->settings()}});
    if (record.rank() == 0)
      std::cout << fmt::format(
          "  coupling iterations: mean {:.2f}, max {}; largest |w(L/2)| {:.6e} m "
          "(monolithic {:.6e}, largest difference {:.2e})\n",
          mean, max_coupling, largest, largest_reference, largest_difference);
  } else if (record.rank() == 0) {
    std::cout << fmt::format("  largest |w(L/2)| {:.6e} m\n", largest);
  }
}

}  // namespace fsilab::coupling
