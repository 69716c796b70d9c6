#include "verification/run_elliptic.hpp"

#include "core/linear_solver.hpp"
#include "core/mesh_source.hpp"
#include "core/probe.hpp"
#include "core/xdmf_writer.hpp"
#include "verification/elliptic.hpp"
#include "verification/manufactured.hpp"

#include <fmt/format.h>

#include <cmath>
#include <iostream>

namespace fsilab::verification {

namespace {

using nlohmann::json;

json relative_error(double error, double norm) {
  return {{"value", error}, {"relative", norm > 0 ? error / norm : error}};
}

void run(const CaseFile& case_file, RunRecord& record, EllipticProblem problem) {
  const json& settings = case_file.settings;
  Mesh mesh;
  {
    auto t = record.phase("mesh");
    mesh = load_mesh(settings.at("geometry"), record.comm());
  }

  EllipticSettings s;
  s.problem = problem;
  s.degree = settings.at("fem").at("degree");
  if (problem == EllipticProblem::linear_elasticity) {
    s.youngs_modulus = settings.at("manufactured").at("E");
    s.poisson_ratio = settings.at("manufactured").at("nu");
  }
  s.solver = solver_parameters_from_json(settings.value("solver", json::object()));

  EllipticResult r;
  {
    auto t = record.phase("assembly+solve");
    r = solve_manufactured(mesh, s);
  }
  record.add_phase_seconds("assembly", r.assembly_seconds);
  record.add_phase_seconds("solve", r.solve.setup_seconds + r.solve.solve_seconds);
  const FunctionSpace& V = *r.space;
  const std::string field = problem == EllipticProblem::poisson ? "u" : "displacement";
  record.set_mesh(mesh.num_global_cells, mesh.num_global_vertices, {{field, V.num_global_dofs()}});

  StepReport step;
  step.step = 1;
  step.iterations.linear = r.solve.iterations;
  if (!r.solve.converged)
    throw std::runtime_error("linear solve did not converge: relative residual " +
                             fmt::format("{:.3e}", r.solve.relative_residual) +
                             (r.solve.message.empty() ? "" : " (" + r.solve.message + ")"));

  // Quantities: global errors, and two local ones measured by the shared probes.
  la::Vector ghosted(V.overlap_map());
  V.to_ghosted(*r.solution, ghosted);
  const TrigProduct exact(mesh.dim, V.components());
  const std::array<double, 3> centre = {0.5, 0.5, mesh.dim == 3 ? 0.5 : 0.0};
  const auto u_centre = PointProbe(V, centre).evaluate(ghosted);
  record.set_quantity("l2_error", relative_error(r.l2_error, r.l2_norm));
  record.set_quantity("h1_error", relative_error(r.h1_error, r.h1_norm));
  record.set_quantity("u_centre", {{"value", u_centre[0]},
                                   {"reference", {{"value", exact.value(0, centre.data())}}},
                                   {"error", {{"absolute", std::abs(u_centre[0] - exact.value(0, centre.data()))}}}});
  if (mesh.names.facet_groups.count("right")) {
    const double flux = boundary_integral(V, ghosted, {mesh.names.facet_tag("right")})[0];
    record.set_quantity("u_integral_right", {{"value", flux}});
  }
  record.set_quantity(
      "linear_solver",
      {{"value", r.solve.relative_residual}, {"method", r.solver_description}, {"iterations", r.solve.iterations}});
  step.values = {{"l2_error", r.l2_error}, {"h1_error", r.h1_error}, {"u_centre", u_centre[0]}};
  record.end_step(step);

  if (settings.at("output").at("fields").get<bool>()) {
    auto t = record.phase("output");
    la::Vector exact_field(V.owned_map());
    V.interpolate(exact_field, [&](const std::array<double, 3>& x, int k) { return exact.value(k, x.data()); });
    XdmfWriter writer(mesh, record.directory().string());
    writer.write(0.0, {XdmfWriter::Field::nodal(field, V, *r.solution),
                       XdmfWriter::Field::nodal(field + "_exact", V, exact_field), XdmfWriter::rank_field(mesh)});
  }

  if (mesh.rank() == 0)
    std::cout << fmt::format(
        "  {} P{} on {} cells, {} dofs: L2 error {:.3e} (relative {:.3e}), H1 error {:.3e}, "
        "u(centre) = {:.6f} (exact {:.6f}), {} in {} iterations\n",
        field, s.degree, mesh.num_global_cells, V.num_global_dofs(), r.l2_error, r.l2_error / r.l2_norm, r.h1_error,
        u_centre[0], exact.value(0, centre.data()), r.solver_description, r.solve.iterations);
}

}  // namespace

void run_poisson(const CaseFile& case_file, RunRecord& record) { run(case_file, record, EllipticProblem::poisson); }

void run_linear_elasticity(const CaseFile& case_file, RunRecord& record) {
  run(case_file, record, EllipticProblem::linear_elasticity);
}

}  // namespace fsilab::verification
