#include "unified/run_unified.hpp"

#include "core/linear_solver.hpp"
#include "core/mesh_source.hpp"
#include "core/partition.hpp"
#include "core/time_loop.hpp"
#include "fluid/boundary_conditions.hpp"
#include "fluid/mesh_quality.hpp"
#include "fluid/windkessel_outlet.hpp"
#include "solid/solid_case.hpp"
#include "unified/field_output.hpp"
#include "unified/hinge_constraint.hpp"
#include "unified/starting_configuration.hpp"
#include "unified/unified_continuum.hpp"
#include "unified/valve_monitor.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <map>
#include <memory>

namespace fsilab::unified {

namespace {

using nlohmann::json;

UnifiedSettings unified_settings(const json& u) {
  UnifiedSettings s;
  s.tolerance = u.at("tolerance");
  s.max_iterations = u.at("max_iterations");
  s.max_cut_backs = u.at("max_cut_backs");
  s.quality_threshold = u.at("quality_threshold");
  s.quality_steps = u.at("quality_steps");
  s.split = u.at("iteration") == "split";
  s.split_relaxation.scheme = u.at("split_relaxation");
  s.split_relaxation.omega = u.at("split_omega");
  s.refactor_contraction = u.at("refactor_contraction");
  s.extrapolate = u.at("start") == "extrapolated";
  s.solid_incompressible = u.at("solid_incompressible");
  s.rate_form = u.at("solid_stress") == "rate";
  if (s.rate_form && !s.solid_incompressible)
    throw std::runtime_error(
        "unified.solid_stress is 'rate': the rate form (7) is the incompressible neo-Hookean response, so the case "
        "needs unified.solid_incompressible: true (or unified.solid_stress: deformation-gradient for a "
        "compressible law)");
  s.solid_volume_penalty = u.at("solid_volume_penalty");
  if (s.solid_volume_penalty > 0.0 && (!s.solid_incompressible || s.rate_form))
    throw std::runtime_error(
        "unified.solid_volume_penalty is set: it adds to the incompressible solid's deformation-gradient law, so the "
        "case needs unified.solid_incompressible: true and unified.solid_stress: deformation-gradient");
  return s;
}

/// The unified continuum under the core time loop: one step is UnifiedContinuum::step, the
/// row its iterations, cut-backs and mesh quality, the quantities the probe's displacement
/// and the body's drag and lift (in 3D also uz_A and the side force, the body force's z part).
class UnifiedStepper final : public TimeStepper {
 public:
  /// `steady`: the one step is the steady solve at its end time (time.steady).
  UnifiedStepper(UnifiedContinuum& uc, RunRecord& record, const UnifiedSettings& settings, bool steady,
                 const std::vector<double>& probe, std::vector<int> body, std::unique_ptr<FieldOutput> output,
                 int output_interval, std::unique_ptr<ValveMonitor> valve)
      : uc_(uc),
        record_(record),
        settings_(settings),
        steady_(steady),
        has_probe_(!probe.empty()),
        body_(std::move(body)),
        output_(std::move(output)),
        output_interval_(output_interval),
        valve_(std::move(valve)) {
    for (std::size_t a = 0; a < probe.size() && a < 3; ++a) probe_[a] = probe[a];
    if (output_) output_->write(0.0);
  }

  /// A Windkessel closes the outlet `markers` from now on (explicit, windkessel_outlet.hpp).
  void close_outlet(std::vector<int> markers, const fluid::WindkesselSettings& settings) {
    windkessel_markers_ = std::move(markers);
    windkessel_ = std::make_unique<fluid::WindkesselOutlet>(settings, uc_.flow_rate(windkessel_markers_));
  }

  void advance(long n, double t, double dt, StepReport& row, StepQuantities& quantities) override {
    if (windkessel_) {
      windkessel_->begin_step(t, dt);
      uc_.set_boundary_pressure(windkessel_markers_, windkessel_->applied_pressure());
    }
    const UnifiedStepResult r = steady_ ? uc_.solve_steady(t) : uc_.step(t, dt);
    if (windkessel_) windkessel_->end_step(uc_.flow_rate(windkessel_markers_));
    record_.add_phase_seconds("assembly", r.assembly_seconds);
    // The paper's breakdown: "solve" holds "solve_setup" (factorizations, preconditioner
    // builds) and "mesh_motion" holds "quality_smoothing"; "contact" is the Eikonal distance, the
    // switch and the valve's measures.
    record_.add_phase_seconds("solve", r.solve_seconds);
    record_.add_phase_seconds("solve_setup", r.setup_seconds);
    record_.add_phase_seconds("mesh_motion", r.mesh_seconds);
    if (r.smoothing_seconds > 0.0) record_.add_phase_seconds("quality_smoothing", r.smoothing_seconds);
    total_nonlinear_ += r.iterations;
    max_nonlinear_ = std::max<long>(max_nonlinear_, r.iterations);
    total_cut_backs_ += r.cut_backs;
    total_rest_starts_ += r.rest_starts;
    total_factorizations_ += r.factorizations;
    if (record_.rank() == 0)
      for (const std::string& cause : r.cut_back_causes)
        std::cout << fmt::format("  step {} (t = {}) cut back: {}\n", n, t, cause);
    if (record_.rank() == 0 && r.rest_starts > 0)
      std::cout << fmt::format("  step {} (t = {}): begun again from rest {} time(s), its start inverted a cell\n", n,
                               t, r.rest_starts);
    const double fluid_quality = uc_.fluid_min_quality();
    row.iterations.nonlinear = r.iterations;
    row.iterations.linear = r.linear_iterations;
    if (has_probe_) {
      const auto u = uc_.displacement_at(probe_);
      quantities.push_back({"ux_A", u[0]});
      quantities.push_back({"uy_A", u[1]});
      if (uc_.dim() == 3) quantities.push_back({"uz_A", u[2]});
    }
    const auto f = uc_.force_on(body_);
    quantities.push_back({"drag", f[0]});
    quantities.push_back({"lift", f[1]});
    if (uc_.dim() == 3) quantities.push_back({"side_force", f[2]});
    if (valve_) {
      auto timer = record_.phase("contact");
      valve_->after_step(uc_, t, quantities);
    }
    if (windkessel_) {
      quantities.push_back({"p_windkessel", windkessel_->outlet_pressure()});
      quantities.push_back({"Q_windkessel", windkessel_->model().flow_rate()});
    }
    if (hinges_) hinges_->after_step(t, dt, quantities);
    row.values.push_back({"residual", r.residual_norm});
    row.values.push_back({"cut_backs", static_cast<double>(r.cut_backs)});
    row.values.push_back({"min_quality", fluid_quality});
    row.values.push_back({"quality_smoothings", static_cast<double>(quality_smoothings())});
  }

  void set_hinges(std::unique_ptr<HingeConstraint> hinges) { hinges_ = std::move(hinges); }

  void after_step(long n, double t) override {
    if (output_ && n % output_interval_ == 0) {
      auto timer = record_.phase("output");
      output_->write(t);
    }
  }
  /// The step controller has put the state back to the step's start (step_controller.hpp).
  bool on_diverged(double t) override {
    if (output_) output_->write(t);       // the last accepted state, for the post-mortem
    if (valve_) valve_->finish(record_);  // the phases and events as far as the run got
    return true;
  }

  json totals() const override {
    return {{"total_nonlinear", total_nonlinear_},
            {"max_nonlinear", max_nonlinear_},
            {"total_cut_backs", total_cut_backs_},
            {"total_rest_starts", total_rest_starts_},
            {"total_factorizations", total_factorizations_},
            {"quality_smoothings", quality_smoothings()}};
  }
  void restore_totals(const json& m) override {
    total_nonlinear_ = m.at("total_nonlinear");
    max_nonlinear_ = m.at("max_nonlinear");
    total_cut_backs_ = m.at("total_cut_backs");
    total_rest_starts_ = m.value("total_rest_starts", 0L);  // checkpoints before it have none
    total_factorizations_ = m.at("total_factorizations");
    earlier_quality_smoothings_ = m.value("quality_smoothings", 0L);
  }

  void write_checkpoint(const std::string& path, long step, double time, const json& run) override {
    CheckpointState state;
    state.time = time;
    state.step = step;
    state.metadata = {{"run", run}};
    if (valve_) state.metadata["valve"] = valve_->state();
    if (windkessel_)
      state.metadata["windkessel"] = {{"p_c", windkessel_->model().capacitor_pressure()},
                                      {"Q", windkessel_->model().flow_rate()}};
    if (hinges_) state.metadata["hinges"] = hinges_->state();
    uc_.write_checkpoint(path, state);
  }
  ResumedState read_checkpoint(const std::string& path, double dt, bool new_dt_allowed) override {
    ResumedState r;
    try {
      r.state = uc_.read_checkpoint(path);
    } catch (const std::runtime_error& e) {  // the key that named the file, as the partitioned reader does
      throw std::runtime_error(std::string("unified.restart: ") + e.what());
    }
    r.run = r.state.metadata.at("run");
    if (valve_) valve_->restore(uc_, r.state.metadata.at("valve"));
    if (windkessel_ && r.state.metadata.contains("windkessel")) {
      const json& w = r.state.metadata.at("windkessel");
      windkessel_->restore(r.state.time, {w.at("p_c").get<double>(), w.at("Q").get<double>()});
    }
    if (hinges_) hinges_->restore(r.state.metadata.at("hinges"));
    const double written_dt = r.run.at("dt").get<double>();
    r.new_dt = std::abs(written_dt - dt) > 1e-14 * dt;
    if (r.new_dt && !new_dt_allowed)
      throw std::runtime_error(
          fmt::format("unified.restart: {} was written with dt = {}, the case has dt = {} "
                      "(set unified.restart_new_dt: true to go on with the new step)",
                      path, written_dt, dt));
    if (r.new_dt) r.note = fmt::format(", dt {} -> {}", written_dt, dt);
    return r;
  }

  void finish(RunRecord& record, long steps) override {
    const double mean = steps > 0 ? static_cast<double>(total_nonlinear_) / static_cast<double>(steps) : 0.0;
    record.set_quantity("nonlinear_iterations", {{"total", total_nonlinear_}, {"mean", mean}, {"max", max_nonlinear_}});
    record.set_quantity("cut_backs", {{"total", total_cut_backs_}});
    record.set_quantity("rest_starts", {{"total", total_rest_starts_}});
    if (settings_.refactor_contraction > 0.0)  // Newton's equals the nonlinear iterations
      record.set_quantity("factorizations", {{"total", total_factorizations_}});
    record.set_quantity("quality_smoothings", {{"total", quality_smoothings()}});
    if (valve_) valve_->finish(record);
    if (hinges_) record.set_quantity("hinge_events", hinges_->events());
    record.set_quantity("stress_state_drift", {{"value", uc_.stress_state_drift()}});
    if (settings_.rate_form) record.set_quantity("rate_stress_drift", {{"value", uc_.rate_stress_drift()}});
    if (settings_.solid_incompressible) {
      const auto volume = uc_.solid_volume_change();
      record.set_quantity("solid_volume_change", {{"total", volume.total}, {"max_cell", volume.max_cell}});
    }
    if (record.rank() == 0)
      std::cout << fmt::format("  nonlinear iterations: mean {:.2f}, max {}\n", mean, max_nonlinear_);
  }

 private:
  UnifiedContinuum& uc_;
  RunRecord& record_;
  const UnifiedSettings& settings_;
  bool steady_;
  bool has_probe_;
  std::array<double, 3> probe_{0, 0, 0};
  std::vector<int> body_;
  std::unique_ptr<FieldOutput> output_;
  int output_interval_;
  std::unique_ptr<ValveMonitor> valve_;
  std::unique_ptr<fluid::WindkesselOutlet> windkessel_;  ///< closes the outlet, or null
  std::vector<int> windkessel_markers_;
  std::unique_ptr<HingeConstraint> hinges_;  ///< the bileaflet valve's model (a), hinge_constraint.hpp
  long total_nonlinear_ = 0, max_nonlinear_ = 0, total_cut_backs_ = 0, total_factorizations_ = 0;
  long total_rest_starts_ = 0;
  long earlier_quality_smoothings_ = 0;  ///< by the processes before a restart

  /// The quality smoother's runs over the whole run, those before a restart included.
  long quality_smoothings() const { return earlier_quality_smoothings_ + uc_.quality_smoothings(); }
};

/// The steady solve has no valve, hinge or Windkessel: each of them is a process in time.
void refuse_steady_unless_plain(const json& settings) {
  for (const char* section : {"valve", "hinges"})
    if (settings.contains(section))
      throw std::runtime_error(
          fmt::format("time.steady: the case has a {} section, which needs a march in time "
                      "(set time.steady: false)",
                      section));
  if (settings.at("fluid").contains("windkessel"))
    throw std::runtime_error("time.steady: fluid.windkessel's outlet needs a march in time (set time.steady: false)");
}

/// The inflow scaled by the valve's factor: zero once the valve has closed (valve_monitor.hpp).
fluid::VelocityCondition gated_by(fluid::VelocityCondition inflow, const ValveMonitor& valve) {
  inflow.value = [plain = inflow.value, v = &valve](const std::array<double, 3>& x, double t) {
    std::array<double, 3> u = plain(x, t);
    for (double& c : u) c *= v->inflow_factor(t);
    return u;
  };
  inflow.imposed = [v = &valve](double t) { return v->inflow_imposed(t); };
  return inflow;
}

/// The contact-closed cells' law: the leaflets' with its shear modulus scaled by `factor` (the
/// incompressible solid's stress depends on mu alone).
solid::Material closed_law(solid::Material law, double factor) {
  std::visit([factor](auto& m) { m.mu *= factor; }, law);
  return law;
}

/// The valve's starting stress from the case (starting_configuration.hpp).
StartingStress starting_stress(const Mesh& mesh, const json& settings) {
  const json& valve = settings.at("valve");
  StartingStress start;
  start.leaflets = fluid::facet_tags(mesh, valve.at("leaflets").get<std::vector<std::string>>());
  const auto axis = valve.at("axis").get<std::vector<double>>();
  start.axis_point = {axis.at(0), axis.at(1)};
  start.sigma0 = valve.at("start_stress");
  start.duration = valve.at("start_duration");
  start.dt = settings.at("time").at("dt");
  return start;
}

/// What the start at rest holds: the walls, the clamped edges and the inlet.
std::vector<std::string> held_at_rest(const fluid::FluidParameters& fp, const solid::SolidCase& sc) {
  std::vector<std::string> held = fp.no_slip;
  for (const auto& c : sc.clamped) held.push_back(c);
  for (const auto& b : fp.inflow.boundaries) held.push_back(b);
  return held;
}

}  // namespace

void run_unified(const CaseFile& case_file, RunRecord& record) {
  const json& settings = case_file.settings;
  const json& cs = settings.at("coupling");
  Mesh mesh;
  {
    auto timer = record.phase("mesh");
    json geometry = settings.at("geometry");
    geometry.erase("regions");  // the continuum is the whole mesh
    mesh = load_mesh(geometry, record.comm());
  }
  const int d = mesh.dim;
  std::vector<int> solid_tags;
  for (const auto& name : cs.at("solid_regions").get<std::vector<std::string>>())
    solid_tags.push_back(mesh.names.cell_tag(name));
  std::vector<char> solid_cell(mesh.num_cells(), 0);
  for (int c = 0; c < mesh.num_cells(); ++c)
    solid_cell[c] = std::find(solid_tags.begin(), solid_tags.end(), mesh.cell_marker[c]) != solid_tags.end();

  const fluid::FluidParameters fp = fluid::fluid_parameters_from_json(settings.at("fluid"));
  const solid::SolidCase sc = solid::read_solid_case(settings);
  if (sc.degree != 1 && mesh.rank() == 0)
    std::cout << fmt::format("  unified: the continuum is P1; fem.degree = {} applies to the partitioned solid only\n",
                             sc.degree);
  const Teuchos::ParameterList solver_list = solver_parameters_from_json(settings.value("solver", json::object()));
  const std::vector<int> fixed = fluid::facet_tags(mesh, cs.at("fixed").get<std::vector<std::string>>());
  const UnifiedSettings continuum_settings = unified_settings(settings.at("unified"));
  const bool steady = settings.at("time").value("steady", false);
  if (steady) refuse_steady_unless_plain(settings);
  if (settings.contains("valve") && settings.at("valve").at("start_stress").get<double>() > 0.0) {
    auto timer = record.phase("starting_configuration");
    bend_to_starting_configuration(mesh, solid_cell, fp, {sc.material, sc.density, sc.gravity}, continuum_settings,
                                   fixed, solver_list, held_at_rest(fp, sc), starting_stress(mesh, settings));
  }
  const std::vector<double> reference_x = mesh.x;
  UnifiedContinuum uc(mesh, solid_cell, fp, {sc.material, sc.density, sc.gravity}, continuum_settings, fixed,
                      solver_list);
  std::unique_ptr<ValveMonitor> valve;
  fluid::VelocityCondition inflow = fluid::inflow_condition(mesh, fp.inflow);
  if (settings.contains("valve")) {
    valve = std::make_unique<ValveMonitor>(uc, settings.at("valve"), fp.inflow.boundaries);
    uc.set_closed_material({closed_law(sc.material, settings.at("valve").at("closed_stiffness")), fp.rho, {}});
    inflow = gated_by(std::move(inflow), *valve);
  }
  uc.add_velocity_condition(inflow);
  // The solid's clamped edge is a no-slip wall of the continuum.
  std::vector<std::string> walls = fp.no_slip;
  for (const auto& c : sc.clamped) walls.push_back(c);
  uc.add_velocity_condition(fluid::no_slip_condition(mesh, walls));
  uc.set_outflow(fluid::facet_tags(mesh, fp.outflow));
  std::vector<std::string> outlets = fp.outflow;
  outlets.insert(outlets.end(), fp.windkessel.boundaries.begin(), fp.windkessel.boundaries.end());
  uc.stabilize_backflow(fluid::facet_tags(mesh, outlets));
  const std::vector<int> body = fluid::facet_tags(mesh, fp.body);
  std::unique_ptr<HingeConstraint> hinges;  // before the first output: the plates start at initial_angle
  if (settings.contains("hinges")) hinges = std::make_unique<HingeConstraint>(uc, settings.at("hinges"));

  long long solid_cells = 0, local = std::count(solid_cell.begin(), solid_cell.end(), 1);
  MPI_Allreduce(&local, &solid_cells, 1, MPI_LONG_LONG, MPI_SUM, mesh.comm);
  record.set_mesh(mesh.num_global_cells, mesh.num_global_vertices,
                  {{"u", mesh.num_global_vertices * d}, {"p", mesh.num_global_vertices}, {"solid_cells", solid_cells}});
  if (mesh.rank() == 0)
    std::cout << fmt::format("  unified continuum: {} cells ({} solid), {} dofs, {}\n", mesh.num_global_cells,
                             solid_cells, uc.space().num_global_dofs(), uc.solver_description());

  std::unique_ptr<FieldOutput> output;
  if (settings.at("output").at("fields").get<bool>())
    output = std::make_unique<FieldOutput>(uc, reference_x, record.directory().string());
  UnifiedStepper stepper(uc, record, continuum_settings, steady, sc.probe, body, std::move(output),
                         settings.at("output").at("interval"), std::move(valve));
  if (!fp.windkessel.boundaries.empty())
    stepper.close_outlet(fluid::facet_tags(mesh, fp.windkessel.boundaries), fp.windkessel);
  stepper.set_hinges(std::move(hinges));
  run_time_loop(stepper, time_loop_settings(settings, "unified"), record);
}

}  // namespace fsilab::unified
