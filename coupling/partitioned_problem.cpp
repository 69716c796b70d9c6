#include "coupling/partitioned_problem.hpp"

#include "core/collective.hpp"

#include "core/hdf5_file.hpp"
#include "core/mesh_region.hpp"
#include "core/mesh_source.hpp"
#include "core/partition.hpp"
#include "fixed_point/factory.hpp"
#include "fluid/boundary_conditions.hpp"

#include <fmt/format.h>

#include <iostream>
#include <stdexcept>

namespace fsilab::coupling {

namespace {

using nlohmann::json;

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
  throw_on_every_rank(comm, error);
  r.fluid = distribute(fg, comm);
  r.solid = distribute(sg, comm);
  return r;
}

/// The steady coupling (time.steady): the participants' steady solves under a scheme that iterates.
void couple_steady(const json& settings, FluidParticipant& flow, SolidParticipant& structure) {
  if (settings.at("strategy") == "explicit")
    throw std::runtime_error(
        "time.steady: the explicit scheme makes one pass, which does not couple the steady state; pick aitken, "
        "iqn-ils, anderson or constant");
  if (settings.contains("valve"))
    throw std::runtime_error("time.steady: the case has a valve section, which needs a march in time");
  flow.set_steady(true);
  structure.set_steady(true);
}

}  // namespace

PartitionedProblem::PartitionedProblem(const json& settings, RunRecord& record) {
  const json& cs = settings.at("coupling");
  strategy = settings.at("strategy");
  if (strategy == "unified")
    throw std::runtime_error(
        "problem fsi is the partitioned solver: pick a coupling scheme with --strategy (aitken, iqn-ils, ...), not "
        "unified");
  const auto interface_names = cs.at("interface").get<std::vector<std::string>>();
  std::vector<int> fluid_parent, solid_parent;
  {
    auto timer = record.phase("mesh");
    Regions regions = split_regions(settings, record.comm());
    fluid_mesh = std::move(regions.fluid);
    solid_mesh = std::move(regions.solid);
    fluid_parent = std::move(regions.fluid_parent);
    solid_parent = std::move(regions.solid_parent);
  }
  const int d = fluid_mesh.dim;

  fluid_parameters = fluid::fluid_parameters_from_json(settings.at("fluid"));
  const Teuchos::ParameterList solver_list = solver_parameters_from_json(settings.value("solver", json::object()));
  fluid = std::make_unique<fluid::NavierStokes>(fluid_mesh, fluid_parameters, solver_list);
  fluid::add_case_conditions(*fluid);
  body = tags_of(fluid_mesh, fluid_parameters.body);
  for (const std::string& g : fluid_parameters.flow_rate) flow_rates.push_back({"Q_" + g, tags_of(fluid_mesh, {g})});

  solid_case = solid::read_solid_case(settings);
  const solid::SolidCase& sc = solid_case;
  if (!sc.scheme) throw std::runtime_error("fsi: solid.scheme must be a time scheme, not static");
  solid_operator = std::make_unique<solid::SolidOperator>(solid_mesh, sc.degree, sc.material, sc.density);
  if (!sc.gravity.empty()) solid_operator->set_gravity(sc.gravity);
  solid_solver = std::make_unique<LinearSolver>(solver_list, std::vector<int>{}, solid_mesh.dim);
  const std::vector<int> clamp = solid_operator->boundary_dofs(tags_of(solid_mesh, sc.clamped));
  const std::vector<int> solid_tags = tags_of(solid_mesh, interface_names);
  solid = std::make_unique<solid::CouplingInterface>(*solid_operator, solid_tags, clamp, *sc.scheme, *solid_solver,
                                                     sc.newton);
  solid->initialize(0.0);
  if (!sc.probe.empty())
    probe = std::make_unique<PointProbe>(
        solid_operator->space(),
        std::array<double, 3>{sc.probe[0], sc.probe[1], sc.probe.size() > 2 ? sc.probe[2] : 0.0});

  const std::vector<int> fluid_tags = tags_of(fluid_mesh, interface_names);
  interface = std::make_unique<InterfaceMap>(fluid_mesh, std::move(fluid_parent), fluid_tags, solid_mesh,
                                             std::move(solid_parent), solid_tags, solid_operator->space());
  // Mesh motion: the interface moves by the iterate, the other marked boundaries stay.
  flow = std::make_unique<FluidParticipant>(*fluid, fluid_mesh, *interface, fluid_tags,
                                            tags_of(fluid_mesh, cs.at("fixed").get<std::vector<std::string>>()),
                                            solver_list);
  if (const double threshold = cs.at("quality_threshold"); threshold > 0.0)
    flow->smooth_quality(threshold, cs.at("quality_steps"),
                         tags_of(fluid_mesh, cs.at("fixed").get<std::vector<std::string>>()));
  structure = std::make_unique<SolidParticipant>(*solid, *interface);
  if (settings.at("time").value("steady", false)) couple_steady(settings, *flow, *structure);

  const long long n_interface = static_cast<long long>(interface->global_size()) * d;
  record.set_mesh(fluid_mesh.num_global_cells + solid_mesh.num_global_cells,
                  fluid_mesh.num_global_vertices + solid_mesh.num_global_vertices - interface->global_size(),
                  {{"u", fluid_mesh.num_global_vertices * d},
                   {"p", fluid_mesh.num_global_vertices},
                   {"displacement", solid_operator->space().num_global_dofs()},
                   {"interface", n_interface}});

  scheme = fixed_point::make_acceleration(strategy, cs.value(strategy, json::object()));
  criteria = fixed_point::criteria_from_json(cs.value("convergence", json::object()));
  predictor = std::make_unique<InterfacePredictor>(cs.at("predictor_order").get<int>());
  verbose = cs.at("verbose").get<bool>();
  if (settings.contains("valve")) valve = settings.at("valve");
  if (fluid_mesh.rank() == 0)
    std::cout << fmt::format(
        "  fsi {}: fluid {} cells ({} dofs), solid {} cells ({} dofs, P{}), {} interface vertices\n", strategy,
        fluid_mesh.num_global_cells, fluid->space().num_global_dofs(), solid_mesh.num_global_cells,
        solid_operator->space().num_global_dofs(), sc.degree, interface->global_size());
}

}  // namespace fsilab::coupling
