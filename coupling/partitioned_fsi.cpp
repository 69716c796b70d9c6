#include "coupling/partitioned_fsi.hpp"

#include "core/hdf5_file.hpp"
#include "core/linear_solver.hpp"
#include "core/mesh_region.hpp"
#include "core/mesh_source.hpp"
#include "core/partition.hpp"
#include "core/probe.hpp"
#include "core/progress.hpp"
#include "core/quantity.hpp"
#include "core/time_series.hpp"
#include "fixed_point/factory.hpp"
#include "coupling/interface_map.hpp"
#include "coupling/partitioned_checkpoint.hpp"
#include "coupling/predictor.hpp"
#include "fluid/boundary_conditions.hpp"
#include "fluid/mesh_motion.hpp"
#include "fluid/navier_stokes.hpp"
#include "solid/coupling_interface.hpp"
#include "solid/solid_case.hpp"

#include <fmt/format.h>

#include <chrono>
#include <climits>
#include <cmath>
#include <iostream>
#include <map>

namespace fsilab::coupling {

namespace {

using nlohmann::json;
using Clock = std::chrono::steady_clock;
using Key = std::array<double, 3>;

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

Key key_of(const double* x, int d) {
  Key k{0, 0, 0};
  for (int a = 0; a < d; ++a) k[a] = x[a];
  return k;
}

std::vector<int> tags_of(const Mesh& mesh, const std::vector<std::string>& names) {
  std::vector<int> tags;
  for (const auto& n : names) tags.push_back(mesh.names.facet_tag(n));
  return tags;
}

/// The fluid and solid regions of the case's one conforming mesh, each distributed over the
/// ranks; the parents (restrict_to_regions) are filled on rank 0, where the mesh is built.
struct Regions {
  Mesh fluid, solid;
  std::vector<int> fluid_parent, solid_parent;
};

/// Collective: an error on rank 0 (gmsh, an unknown region name) is thrown on every rank.
Regions split_regions(const json& settings, MPI_Comm comm) {
  const json& cs = settings.at("coupling");
  json geometry = settings.at("geometry");
  geometry.erase("regions");
  GlobalMesh fg, sg;
  Regions r;
  std::string error;
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  if (rank == 0) try {
      const GlobalMesh whole = build_global_mesh(geometry, comm);
      fg = restrict_to_regions(whole, cs.at("fluid_regions").get<std::vector<std::string>>(), &r.fluid_parent);
      sg = restrict_to_regions(whole, cs.at("solid_regions").get<std::vector<std::string>>(), &r.solid_parent);
    } catch (const std::exception& e) {
      error = e.what();
    }
  hdf5::agree(comm, error);  // not about HDF5: the shared "throw on every rank" helper
  r.fluid = distribute(fg, comm);
  r.solid = distribute(sg, comm);
  return r;
}

/// Whether the mesh motion inverted a fluid cell on any rank (collective, so that every rank
/// throws together); `first` gets the lowest original number of an inverted cell.
bool any_inverted(const Mesh& mesh, long long& first) {
  long long mine = LLONG_MAX;
  for (int c = 0; c < mesh.num_cells(); ++c)
    if (mesh.cell_volume(c) <= 0.0) mine = std::min<long long>(mine, mesh.cell_original_id[c]);
  MPI_Allreduce(&mine, &first, 1, MPI_LONG_LONG, MPI_MIN, mesh.comm);
  return first != LLONG_MAX;
}

/// What the summary sums or keeps over the whole run, so that a restart goes on from it
/// (the checkpoint's "run").
struct RunTotals {
  long coupling = 0, max_coupling = 0, fluid = 0, solid = 0;
  long fluid_factorizations = 0;  ///< counted for the summary when the fluid reuses them
  // The quantities of the case, one series each: the probe's displacement (ux_A, uy_A), the
  // force on the body (drag, lift), the flow rates, and the largest interface displacement
  // (what an unstable coupling makes grow) with the reference x of the vertex that has it.
  std::vector<double> times;
  std::vector<std::pair<std::string, std::vector<double>>> series;
};

json saved(const RunTotals& r) {
  return {{"total_coupling", r.coupling}, {"max_coupling", r.max_coupling}, {"total_fluid", r.fluid},
          {"total_solid", r.solid},       {"times", r.times},               {"series", r.series},
          {"total_fluid_factorizations", r.fluid_factorizations}};
}

RunTotals totals_from(const json& j) {
  RunTotals r;
  r.coupling = j.at("total_coupling");
  r.max_coupling = j.at("max_coupling");
  r.fluid = j.at("total_fluid");
  r.solid = j.at("total_solid");
  r.fluid_factorizations = j.value("total_fluid_factorizations", 0L);  // absent in older checkpoints
  r.times = j.at("times").get<std::vector<double>>();
  r.series = j.at("series").get<decltype(r.series)>();
  return r;
}

}  // namespace

void run_fsi(const CaseFile& case_file, RunRecord& record) {
  const json& settings = case_file.settings;
  const json& cs = settings.at("coupling");
  const std::string strategy = settings.at("strategy");
  if (strategy == "unified") throw std::runtime_error("problem fsi is the partitioned solver: pick a coupling scheme with --strategy (aitken, iqn-ils, ...), not unified");
  const std::string interface_name = cs.at("interface");

  // --- the one conforming mesh, split into its fluid and solid regions
  Regions regions;
  {
    auto timer = record.phase("mesh");
    regions = split_regions(settings, record.comm());
  }
  Mesh& fluid_mesh = regions.fluid;
  Mesh& solid_mesh = regions.solid;
  const int d = fluid_mesh.dim;

  // --- fluid
  const json& fluid = settings.at("fluid");
  const fluid::FluidParameters fp = fluid::fluid_parameters_from_json(fluid);
  const Teuchos::ParameterList solver_list = solver_parameters_from_json(settings.value("solver", json::object()));
  fluid::NavierStokes ns(fluid_mesh, fp, solver_list);
  fluid::add_case_conditions(ns);
  // The interface: u = M, looked up by the node's current position (filled after each move,
  // for this rank's interface vertices).
  std::map<Key, Key> interface_velocity;
  ns.add_velocity_condition({{fluid_mesh.names.facet_tag(interface_name)},
                             [&interface_velocity](const Key& x, double) {
                               const auto it = interface_velocity.find(x);
                               if (it == interface_velocity.end())
                                 throw std::logic_error("fsi: interface velocity asked at an unknown position");
                               return it->second;
                             }});
  const std::vector<int> body = tags_of(fluid_mesh, fp.body);
  std::vector<std::pair<std::string, std::vector<int>>> flow_rates;  // Q_<group>
  for (const std::string& g : fp.flow_rate) flow_rates.push_back({"Q_" + g, tags_of(fluid_mesh, {g})});
  // Mesh motion: the interface moves by x, the other marked boundaries stay.
  std::map<Key, Key> interface_displacement;  // by reference position, this rank's vertices
  std::vector<std::string> fixed_names = cs.at("fixed").get<std::vector<std::string>>();
  fluid::LinearSmoother smoother(fluid_mesh,
                                 {{{fluid_mesh.names.facet_tag(interface_name)},
                                   [&interface_displacement](const Key& X, double) {
                                     const auto it = interface_displacement.find(X);
                                     if (it == interface_displacement.end())
                                       throw std::logic_error("fsi: interface displacement asked at an unknown position");
                                     return it->second;
                                   }}},
                                 tags_of(fluid_mesh, fixed_names), solver_list);

  // --- solid
  const solid::SolidCase sc = solid::read_solid_case(settings);
  if (!sc.scheme) throw std::runtime_error("fsi: solid.scheme must be a time scheme, not static");
  solid::SolidOperator op(solid_mesh, sc.degree, sc.material, sc.density);
  if (!sc.gravity.empty()) op.set_gravity(sc.gravity);
  LinearSolver solid_solver(solver_list);
  const std::vector<int> clamp = op.boundary_dofs(tags_of(solid_mesh, sc.clamped));
  solid::CouplingInterface solid(op, {solid_mesh.names.facet_tag(interface_name)}, clamp, *sc.scheme, solid_solver,
                                 sc.newton);
  solid.initialize(0.0);
  std::unique_ptr<PointProbe> probe;
  if (!sc.probe.empty()) probe = std::make_unique<PointProbe>(op.space(), Key{sc.probe[0], sc.probe[1], 0.0});
  la::Vector solid_ghosted(op.space().overlap_map());

  // --- interface
  const InterfaceMap imap(fluid_mesh, std::move(regions.fluid_parent), fluid_mesh.names.facet_tag(interface_name),
                          solid_mesh, std::move(regions.solid_parent), solid_mesh.names.facet_tag(interface_name),
                          op.space());
  const int n_if = imap.global_size() * d;
  const std::vector<int>& fluid_interface = imap.fluid_vertices();  // this rank's, owned and ghost
  std::vector<Key> reference_positions(fluid_interface.size());
  for (std::size_t i = 0; i < fluid_interface.size(); ++i)
    reference_positions[i] = key_of(fluid_mesh.vertex(fluid_interface[i]), d);
  Eigen::VectorXd fluid_displacement(static_cast<Eigen::Index>(fluid_interface.size()) * d);

  record.set_mesh(fluid_mesh.num_global_cells + solid_mesh.num_global_cells,
                  fluid_mesh.num_global_vertices + solid_mesh.num_global_vertices - imap.global_size(),
                  {{"u", fluid_mesh.num_global_vertices * d}, {"p", fluid_mesh.num_global_vertices},
                   {"displacement", op.space().num_global_dofs()}, {"interface", n_if}});

  std::unique_ptr<fixed_point::Acceleration> scheme = fixed_point::make_acceleration(strategy, cs.value(strategy, json::object()));
  const fixed_point::ConvergenceCriteria criteria = fixed_point::criteria_from_json(cs.value("convergence", json::object()));
  InterfacePredictor predictor(cs.at("predictor_order").get<int>());
  const bool verbose = cs.at("verbose").get<bool>();
  if (fluid_mesh.rank() == 0)
    std::cout << fmt::format("  fsi {}: fluid {} cells ({} dofs), solid {} cells ({} dofs, P{}), {} interface vertices\n",
                             strategy, fluid_mesh.num_global_cells, ns.space().num_global_dofs(),
                             solid_mesh.num_global_cells, op.space().num_global_dofs(), sc.degree, imap.global_size());

  const double dt = sc.dt;

  // --- start at rest, or resume a checkpoint with the totals it had. After every object that
  // reads the reference mesh at construction (smoother, interface positions), since the
  // checkpoint moves the fluid mesh to where it stood. Step n ends at t0 + (n - n0) dt: (n0, t0)
  // is (0, 0), or the checkpoint's when the run goes on from one with another time step.
  PartitionedCheckpoint checkpoint(fluid_mesh, ns, solid, imap, predictor, *scheme, dt);
  RunTotals totals;
  long n0 = 0, first_step = 1;
  double t0 = 0.0;
  if (cs.contains("restart")) {
    const std::string path = cs.at("restart");
    bool new_dt = false;
    const CheckpointState state = checkpoint.read(path, cs.at("restart_new_dt").get<bool>(), &new_dt);
    if (new_dt) {
      n0 = state.step;
      t0 = state.time;
    }
    first_step = state.step + 1;
    totals = totals_from(state.metadata.at("run"));
    record.resume(state.step, state.metadata.at("run").value("record", nlohmann::json()));
    if (fluid_mesh.rank() == 0)
      std::cout << fmt::format("  resumed from {} at step {} (t = {}){}\n", path, state.step, state.time,
                               new_dt ? fmt::format(", dt {} -> {}: predictor from the last state, {} starts afresh",
                                                    state.metadata.at("case").at("dt").get<double>(), dt,
                                                    scheme->name())
                                      : "");
  } else {
    predictor.push(imap.new_vector());
  }
  const auto time_of = [&](long n) { return t0 + static_cast<double>(n - n0) * dt; };
  long steps = n0 + std::lround((sc.end_time - t0) / dt);
  if (sc.max_steps > 0) steps = std::min(steps, sc.max_steps);
  if (first_step > steps + 1)
    throw std::runtime_error(fmt::format("coupling.restart: {} is at step {} (t = {}), past this case's end at step {} "
                                         "(t = {}): raise time.end",
                                         cs.at("restart").get<std::string>(), first_step - 1, time_of(first_step - 1),
                                         steps, time_of(steps)));
  const int checkpoint_interval = cs.at("checkpoint_interval");
  auto write_checkpoint = [&](long n) {
    auto timer = record.phase("checkpoint");
    json run = saved(totals);
    run["record"] = record.carried();  // so that a resumed run's summary covers the whole run
    checkpoint.write((record.directory() / "checkpoint.h5").string(), n, time_of(n), run);
  };
  Progress progress(fluid_mesh.comm, sc.end_time, steps);
  progress.resumed_from(first_step - 1, time_of(first_step - 1));

  const la::Vector& residual = ns.residual();
  Eigen::VectorXd forces(static_cast<Eigen::Index>(imap.fluid_owned_vertices().size()) * d);
  la::Vector traction(op.space().owned_map());
  auto record_value = [&series = totals.series](StepReport& row, std::size_t& k, const std::string& name, double v) {
    if (k == series.size()) series.push_back({name, {}});
    series[k++].second.push_back(v);
    row.values.push_back({name, v});
  };

  for (long n = first_step; n <= steps; ++n) {
    const double t = time_of(n);
    const std::vector<double> x_old = fluid_mesh.x;
    const la::Vector u_old(ns.solution(), Teuchos::Copy);
    bool solid_stepped = false;
    int fluid_iterations = 0, solid_iterations = 0;
    long linear_iterations = 0;
    double fluid_seconds = 0, solid_seconds = 0, motion_seconds = 0;

    const fixed_point::FixedPointMap H = [&](const InterfaceVector& x, InterfaceVector& x_tilde) {
      fluid_mesh.x = x_old;
      ns.solution().assign(u_old);
      if (solid_stepped) solid.restore();
      auto t0 = Clock::now();
      imap.scatter_to_fluid(x, fluid_displacement);
      for (std::size_t i = 0; i < fluid_interface.size(); ++i)
        interface_displacement[reference_positions[i]] = key_of(&fluid_displacement[static_cast<Eigen::Index>(i) * d], d);
      smoother.move_to(t, dt, ns.mesh_velocity());
      interface_velocity.clear();
      for (const int v : fluid_interface)
        interface_velocity[key_of(fluid_mesh.vertex(v), d)] = key_of(&ns.mesh_velocity()[static_cast<std::size_t>(v) * d], d);
      if (long long cell = 0; any_inverted(fluid_mesh, cell))
        throw Diverged(fmt::format("step {}: fluid cell {} (original number) inverted by the mesh motion", n, cell));
      motion_seconds += seconds_since(t0);
      t0 = Clock::now();
      const fluid::StepResult fr = ns.step(t, dt);
      fluid_seconds += seconds_since(t0);
      fluid_iterations += fr.iterations;
      totals.fluid_factorizations += fr.factorizations;
      linear_iterations += fr.linear_iterations;
      record.add_phase_seconds("fluid_assembly", fr.assembly_seconds);
      record.add_phase_seconds("fluid_solve", fr.solve_seconds);
      auto r = residual.getData(0);
      for (std::size_t i = 0; i < imap.fluid_owned_vertices().size(); ++i) {
        const int node = ns.space().vertex_node(imap.fluid_owned_vertices()[i]);
        for (int a = 0; a < d; ++a) forces[static_cast<Eigen::Index>(i) * d + a] = -r[node * (d + 1) + a];
      }
      imap.forces_to_traction(forces, traction);
      solid.set_interface_traction(traction);
      t0 = Clock::now();
      const solid::NewtonReport sr = solid.step(dt);
      solid_seconds += seconds_since(t0);
      solid_stepped = true;
      solid_iterations += sr.iterations;
      linear_iterations += sr.linear_iterations;
      imap.gather_solid(op.space(), solid.displacement(), x_tilde.local());
    };

    InterfaceVector x = predictor.predict();
    const fixed_point::IterationReport report = scheme->solve_step(H, x, criteria);
    record.add_phase_seconds("fluid", fluid_seconds);
    record.add_phase_seconds("solid", solid_seconds);
    record.add_phase_seconds("mesh_motion", motion_seconds);
    record.add_phase_seconds("acceleration", report.acceleration_seconds);
    if (verbose && fluid_mesh.rank() == 0) {
      std::string res;
      for (double rn : report.residual_norms) res += fmt::format(" {:.2e}", rn);
      std::cout << fmt::format("  step {} t {:.4f}: {} {} its, residuals{}\n", n, t, report.scheme,
                               report.iterations, res);
    }
    if (!report.converged() && report.status != fixed_point::IterationStatus::single_pass)
      throw Diverged(fmt::format("step {} (t = {}): coupling {}: {}", n, t, to_string(report.status), report.reason));
    predictor.push(x);

    totals.coupling += report.iterations;
    totals.max_coupling = std::max<long>(totals.max_coupling, report.iterations);
    totals.fluid += fluid_iterations;
    totals.solid += solid_iterations;
    StepReport row;
    row.step = n;
    row.time = t;
    row.iterations.coupling = report.iterations;
    row.iterations.nonlinear = fluid_iterations + solid_iterations;
    row.iterations.linear = linear_iterations;
    totals.times.push_back(t);
    std::size_t k = 0;
    if (probe) {
      op.space().to_ghosted(solid.displacement(), solid_ghosted);
      const auto a = probe->evaluate(solid_ghosted);
      record_value(row, k, "ux_A", a[0]);
      record_value(row, k, "uy_A", a[1]);
    }
    if (!body.empty()) {
      const auto f = ns.force_on(body);
      record_value(row, k, "drag", f[0]);
      record_value(row, k, "lift", f[1]);
    }
    for (const auto& [name, tags] : flow_rates) record_value(row, k, name, ns.flow_rate(tags));
    const InterfaceMap::Largest largest = imap.largest(x);
    record_value(row, k, "u_interface_max", largest.value);
    record_value(row, k, "x_interface_max", largest.position[0]);  // where: a travelling bulge moves
    row.values.push_back({"fluid_newton", static_cast<double>(fluid_iterations)});
    row.values.push_back({"solid_newton", static_cast<double>(solid_iterations)});
    row.values.push_back({"coupling_residual", report.residual_norms.empty() ? 0.0 : report.residual_norms.back()});
    if (!report.updates.empty()) row.values.push_back({"omega", report.updates.back().omega});
    row.values.push_back({"fluid_seconds", fluid_seconds});
    row.values.push_back({"solid_seconds", solid_seconds});
    row.values.push_back({"mesh_motion_seconds", motion_seconds});
    record.end_step(row);
    progress.update(row);
    if (checkpoint_interval > 0 && n % checkpoint_interval == 0) write_checkpoint(n);
  }
  if (checkpoint_interval == 0 || steps % checkpoint_interval != 0) write_checkpoint(steps);

  // Each quantity against its reference (below), and the extremes of the whole run (a
  // transient such as the pressure wave).
  const json reference = cs.value("reference", json::object());
  for (const auto& [name, y] : totals.series) {
    // A periodic reference ([mean, amplitude, frequency]: FSI2, FSI3) is met by the last full
    // period's statistics, the same as the unified solver reports; anything else by the end value.
    const json ref = reference.value(name, json());
    json q = ref.is_array() ? series_quantity(totals.times, y, ref) : compared_value(y.back(), ref);
    if (q.contains("reference") && cs.contains("reference_source")) q["reference"]["source"] = cs.at("reference_source");
    const Maximum high = maximum(totals.times, y);
    std::vector<double> negated(y.size());
    for (std::size_t i = 0; i < y.size(); ++i) negated[i] = -y[i];
    const Maximum low = maximum(totals.times, negated);
    q["max"] = high.value;
    q["t_max"] = high.time;
    q["min"] = -low.value;
    q["t_min"] = low.time;
    record.set_quantity(name, q);
  }
  const double mean_coupling = steps > 0 ? static_cast<double>(totals.coupling) / static_cast<double>(steps) : 0.0;
  record.set_quantity("coupling_iterations", {{"total", totals.coupling}, {"mean", mean_coupling}, {"max", totals.max_coupling}});
  record.set_quantity("fluid_newton_iterations", {{"total", totals.fluid}});
  record.set_quantity("solid_newton_iterations", {{"total", totals.solid}});
  if (fp.nonlinear.refactor_contraction > 0.0)  // else it equals the fluid's Newton iterations
    record.set_quantity("fluid_factorizations", {{"total", totals.fluid_factorizations}});
  record.set_quantity("coupling_scheme", {{"name", scheme->name()}, {"settings", scheme->settings()}});
  if (fluid_mesh.rank() == 0) {
    std::string line;
    for (const auto& [name, y] : totals.series) line += fmt::format("  {} {:.6e}", name, y.back());
    std::cout << line << fmt::format("\n  coupling iterations: mean {:.2f}, max {}\n", mean_coupling, totals.max_coupling);
  }
}

}  // namespace fsilab::coupling
