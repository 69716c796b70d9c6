#include "coupling/hinged_problem.hpp"

#include "core/collective.hpp"
#include "core/mesh_region.hpp"
#include "core/mesh_source.hpp"
#include "core/partition.hpp"
#include "fixed_point/factory.hpp"
#include "solid/hinge_axis.hpp"
#include "fluid/boundary_conditions.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <iostream>
#include <stdexcept>

namespace fsilab::coupling {

namespace {

using nlohmann::json;
using solid::HingeAxis;

constexpr double kDegree = M_PI / 180.0;
const char* const kInterface = "leaflets";

/// A point of `dim` coordinates for a message.
std::string point_text(const double* x, int dim) {
  return dim == 2 ? fmt::format("({}, {})", x[0], x[1]) : fmt::format("({}, {}, {})", x[0], x[1], x[2]);
}

/// The leaflets' facet groups become one tag, after checking that every vertex of leaflet k
/// is nearest to hinge k (the rule by which the composite participant splits the interface).
void merge_leaflet_groups(GlobalMesh& mesh, const std::vector<std::string>& names, const json& hinges_section) {
  const std::vector<HingeAxis> hinges = solid::hinge_axes_from_json(hinges_section, mesh.dim);
  int merged = 0;
  for (const auto& [name, tag] : mesh.names.facet_groups) merged = std::max(merged, tag + 1);
  for (std::size_t k = 0; k < names.size(); ++k) {
    const int tag = mesh.names.facet_tag(names[k]);
    for (int f = 0; f < mesh.num_facets(); ++f) {
      if (mesh.facet_marker[f] != tag) continue;
      for (int a = 0; a < mesh.dim; ++a) {
        const double* x = &mesh.x[static_cast<std::size_t>(mesh.facets[f * mesh.dim + a]) * mesh.dim];
        if (solid::nearest_axis(hinges, x, mesh.dim) != static_cast<int>(k))
          throw std::runtime_error(fmt::format(
              "hinges.points: the vertex {} of {} is not nearest to its own hinge {}; each plate "
              "must lie nearer its hinge than any other",
              point_text(x, mesh.dim), names[k], point_text(hinges[k].point.data(), mesh.dim)));
      }
      mesh.facet_marker[f] = merged;
    }
    mesh.names.facet_groups.erase(names[k]);
  }
  mesh.names.facet_groups[kInterface] = merged;
}

struct Regions {
  Mesh fluid, solid;
  std::vector<int> fluid_parent, solid_parent;
};

/// Collective: an error on rank 0 (gmsh, a region name, a hinge) is thrown on every rank.
Regions split_regions(const json& settings, MPI_Comm comm) {
  const json& cs = settings.at("coupling");
  const json& hinges = settings.at("hinges");
  json geometry = settings.at("geometry");
  geometry.erase("regions");
  GlobalMesh fg, sg;
  Regions r;
  std::string error;
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  if (rank == 0) try {
      GlobalMesh whole = build_global_mesh(geometry, comm);
      merge_leaflet_groups(whole, hinges.at("leaflets").get<std::vector<std::string>>(), hinges);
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

/// rho ∫ |x - h|^2 dA over the plate cells nearest each hinge, over all ranks (2D).
std::vector<double> plate_inertia_2d(const Mesh& solid, const std::vector<HingeAxis>& hinges, double rho) {
  std::vector<double> I(hinges.size(), 0.0);
  for (int c = 0; c < solid.num_cells(); ++c) {
    const int* v = solid.cell_vertices(c);
    double centroid[2] = {0.0, 0.0};
    for (int a = 0; a < 3; ++a)
      for (int i = 0; i < 2; ++i) centroid[i] += solid.vertex(v[a])[i] / 3.0;
    const int k = solid::nearest_axis(hinges, centroid, 2);
    if (k < 0) continue;  // merge_leaflet_groups has ruled out plates that reach a tie
    double second_moment = 0.0;
    for (int a = 0; a < 3; ++a) {
      const double* p = solid.vertex(v[a]);
      const double* q = solid.vertex(v[(a + 1) % 3]);
      const double mx = 0.5 * (p[0] + q[0]) - hinges[k].point[0], my = 0.5 * (p[1] + q[1]) - hinges[k].point[1];
      second_moment += (mx * mx + my * my) / 3.0;
    }
    I[k] += rho * std::abs(solid.cell_volume(c)) * second_moment;
  }
  MPI_Allreduce(MPI_IN_PLACE, I.data(), static_cast<int>(I.size()), MPI_DOUBLE, MPI_SUM, solid.comm);
  return I;
}

/// rho ∫ |r⊥|^2 dV over the disc cells nearest each axis, over all ranks (3D), r⊥ the lever
/// across the axis: a quadratic, integrated exactly on a tetrahedron of volume V with corners
/// q_a by ∫ q_i q_j dV = V/20 (Σ_a q_ai q_aj + Σ_a q_ai Σ_b q_bj).
std::vector<double> plate_inertia_3d(const Mesh& solid, const std::vector<HingeAxis>& hinges, double rho) {
  std::vector<double> I(hinges.size(), 0.0);
  for (int c = 0; c < solid.num_cells(); ++c) {
    const int* v = solid.cell_vertices(c);
    double centroid[3] = {0.0, 0.0, 0.0};
    for (int a = 0; a < 4; ++a)
      for (int i = 0; i < 3; ++i) centroid[i] += solid.vertex(v[a])[i] / 4.0;
    const int k = solid::nearest_axis(hinges, centroid, 3);
    if (k < 0) continue;
    double squares = 0.0;
    solid::Vector3 sum{0.0, 0.0, 0.0};
    for (int a = 0; a < 4; ++a) {
      const solid::Vector3 q = hinges[k].across(hinges[k].lever(solid.vertex(v[a]), 3));
      for (int i = 0; i < 3; ++i) squares += q[i] * q[i], sum[i] += q[i];
    }
    const double second_moment = (squares + sum[0] * sum[0] + sum[1] * sum[1] + sum[2] * sum[2]) / 20.0;
    I[k] += rho * std::abs(solid.cell_volume(c)) * second_moment;
  }
  MPI_Allreduce(MPI_IN_PLACE, I.data(), static_cast<int>(I.size()), MPI_DOUBLE, MPI_SUM, solid.comm);
  return I;
}

/// Leaflet k's interface slots and their reference points, from the map's entry orders.
std::vector<LeafletPart> leaflet_parts(const json& hinges, const std::vector<double>& inertia, const Mesh& fluid,
                                       const Mesh& solid, const InterfaceMap& map) {
  const int dim = fluid.dim;
  const std::vector<HingeAxis> points = solid::hinge_axes_from_json(hinges, dim);
  const auto sense = hinges.at("opening_sense").get<std::vector<double>>();
  if (sense.size() != points.size())
    throw std::runtime_error(fmt::format("hinges.opening_sense: expected one value (+1 or -1) per leaflet ({}), got {}",
                                         points.size(), sense.size()));
  std::vector<LeafletPart> parts(points.size());
  for (std::size_t k = 0; k < parts.size(); ++k) {
    parts[k].settings = hinge_settings_from_json(hinges, inertia[k]);
    parts[k].geometry.hinge = points[k].point;
    parts[k].geometry.axis = points[k].direction;
    parts[k].geometry.reference_angle = hinges.at("mesh_angle").get<double>() * kDegree;
    parts[k].geometry.opening_sense = static_cast<int>(sense[k]);
    parts[k].angle0 = hinges.value("initial_angle", hinges.at("mesh_angle").get<double>()) * kDegree;
  }
  auto assign = [&](const Mesh& mesh, const std::vector<int>& vertices, bool motion) {
    for (std::size_t i = 0; i < vertices.size(); ++i) {
      const double* x = mesh.vertex(vertices[i]);
      const int k = solid::nearest_axis(points, x, dim);
      if (k < 0)
        throw std::runtime_error(
            fmt::format("hinges.points: {} is as near one hinge as another", point_text(x, dim)));
      LeafletPart& p = parts[static_cast<std::size_t>(k)];
      (motion ? p.motion_vertices : p.load_vertices).push_back(static_cast<int>(i));
      std::vector<double>& xy = motion ? p.geometry.motion_points : p.geometry.load_points;
      xy.insert(xy.end(), x, x + dim);
    }
  };
  assign(solid, map.solid_vertices(), true);
  assign(fluid, map.fluid_owned_vertices(), false);  // the fluid mesh is still the reference
  return parts;
}

/// n probes evenly across the channel (its y extent over all ranks) on the line x = x0.
std::vector<std::unique_ptr<PointProbe>> pressure_line(const fluid::NavierStokes& fluid, const Mesh& mesh, double x0,
                                                       int n) {
  double lo = 1e300, hi = -1e300;
  for (int v = 0; v < mesh.num_vertices(); ++v) {
    lo = std::min(lo, mesh.vertex(v)[1]);
    hi = std::max(hi, mesh.vertex(v)[1]);
  }
  MPI_Allreduce(MPI_IN_PLACE, &lo, 1, MPI_DOUBLE, MPI_MIN, mesh.comm);
  MPI_Allreduce(MPI_IN_PLACE, &hi, 1, MPI_DOUBLE, MPI_MAX, mesh.comm);
  std::vector<std::unique_ptr<PointProbe>> probes;
  for (int i = 0; i < n; ++i)
    probes.push_back(
        std::make_unique<PointProbe>(fluid.space(), std::array<double, 3>{x0, lo + (i + 0.5) * (hi - lo) / n, 0.0}));
  return probes;
}

/// The start lies between the stops (HingedLeaflet asks the same, without the key); the mesh's
/// angle is only the smoother's reference and may lie anywhere.
void check_angles(const json& hinges) {
  const double closed = hinges.at("closed_angle"), open = hinges.at("open_angle");
  const double angle = hinges.value("initial_angle", hinges.at("mesh_angle").get<double>());
  if (!(closed <= angle && angle <= open))
    throw std::runtime_error(fmt::format(
        "hinges.initial_angle (default mesh_angle): expected an angle in [closed_angle, open_angle] = [{}, {}] deg, "
        "got {}",
        closed, open, angle));
}

}  // namespace

solid::HingeSettings hinge_settings_from_json(const json& h, double inertia) {
  solid::HingeSettings s;
  s.inertia = inertia;
  s.closed_angle = h.at("closed_angle").get<double>() * kDegree;
  s.open_angle = h.at("open_angle").get<double>() * kDegree;
  s.cycle_period = h.at("cycle_period");
  s.relative_tolerance = h.at("relative_tolerance");
  s.absolute_tolerance = h.at("absolute_tolerance");
  s.max_step = h.at("max_step");
  return s;
}

HingedProblem::HingedProblem(const json& settings, RunRecord& record) {
  const json& cs = settings.at("coupling");
  const json& hinges = settings.at("hinges");
  strategy = settings.at("strategy");
  if (strategy == "unified")
    throw std::runtime_error("hinged leaflets: the partitioned model needs a coupling scheme, not strategy unified");
  leaflet_names = hinges.at("leaflets").get<std::vector<std::string>>();
  check_angles(hinges);
  std::vector<int> fluid_parent, solid_parent;
  {
    auto timer = record.phase("mesh");
    Regions regions = split_regions(settings, record.comm());
    fluid_mesh = std::move(regions.fluid);
    solid_mesh = std::move(regions.solid);
    fluid_parent = std::move(regions.fluid_parent);
    solid_parent = std::move(regions.solid_parent);
  }
  const int dim = fluid_mesh.dim;

  fluid_parameters = fluid::fluid_parameters_from_json(settings.at("fluid"));
  const Teuchos::ParameterList solver_list = solver_parameters_from_json(settings.value("solver", json::object()));
  fluid = std::make_unique<fluid::NavierStokes>(fluid_mesh, fluid_parameters, solver_list);
  fluid::add_case_conditions(*fluid);
  for (const std::string& g : fluid_parameters.flow_rate)
    flow_rates.push_back({"Q_" + g, {fluid_mesh.names.facet_tag(g)}});

  solid_space = std::make_unique<FunctionSpace>(solid_mesh, 1, dim);
  const int fluid_tag = fluid_mesh.names.facet_tag(kInterface);
  interface =
      std::make_unique<InterfaceMap>(fluid_mesh, std::move(fluid_parent), fluid_tag, solid_mesh,
                                     std::move(solid_parent), solid_mesh.names.facet_tag(kInterface), *solid_space);
  std::vector<int> fixed;
  for (const std::string& g : cs.at("fixed").get<std::vector<std::string>>())
    fixed.push_back(fluid_mesh.names.facet_tag(g));
  flow = std::make_unique<FluidParticipant>(*fluid, fluid_mesh, *interface, fluid_tag, fixed, solver_list);

  const std::vector<HingeAxis> points = solid::hinge_axes_from_json(hinges, dim);
  const double rho_s = settings.at("solid").at("rho");
  inertia = hinges.contains("inertia") ? hinges.at("inertia").get<std::vector<double>>()
            : dim == 2                 ? plate_inertia_2d(solid_mesh, points, rho_s)
                                       : plate_inertia_3d(solid_mesh, points, rho_s);
  if (inertia.size() != points.size())
    throw std::runtime_error(
        fmt::format("hinges.inertia: expected one value per leaflet ({}), got {}", points.size(), inertia.size()));
  for (double s : hinges.at("opening_sense").get<std::vector<double>>())
    if (s != 1.0 && s != -1.0)
      throw std::runtime_error(fmt::format(
          "hinges.opening_sense: expected +1 (opening turns counterclockwise) or -1 (clockwise), got {}", s));
  leaflets = std::make_unique<HingedLeaflets>(record.comm(),
                                              leaflet_parts(hinges, inertia, fluid_mesh, solid_mesh, *interface),
                                              interface->local_size(), fluid_mesh, interface->fluid_owned_vertices());

  const auto lines = hinges.at("pressure_lines").get<std::vector<double>>();
  if (lines.size() != 2)
    throw std::runtime_error(
        fmt::format("hinges.pressure_lines: expected [x_upstream, x_downstream], got {} numbers", lines.size()));
  const int n_probes = hinges.at("pressure_points");
  upstream = pressure_line(*fluid, fluid_mesh, lines[0], n_probes);
  downstream = pressure_line(*fluid, fluid_mesh, lines[1], n_probes);

  record.set_mesh(fluid_mesh.num_global_cells + solid_mesh.num_global_cells,
                  fluid_mesh.num_global_vertices + solid_mesh.num_global_vertices - interface->global_size(),
                  {{"u", fluid_mesh.num_global_vertices * dim},
                   {"p", fluid_mesh.num_global_vertices},
                   {"angle", static_cast<long long>(points.size())},
                   {"interface", static_cast<long long>(interface->global_size()) * dim}});
  scheme = fixed_point::make_acceleration(strategy, cs.value(strategy, json::object()));
  criteria = fixed_point::criteria_from_json(cs.value("convergence", json::object()));
  predictor = std::make_unique<InterfacePredictor>(cs.at("predictor_order").get<int>());
  verbose = cs.at("verbose").get<bool>();
  reset_at_stops = hinges.at("reset_coupling_at_stops").get<bool>();
  if (fluid_mesh.rank() == 0) {
    std::cout << fmt::format("  fsi {} with rigid hinged leaflets: fluid {} cells ({} dofs), {} interface vertices\n",
                             strategy, fluid_mesh.num_global_cells, fluid->space().num_global_dofs(),
                             interface->global_size());
    for (std::size_t k = 0; k < points.size(); ++k)
      std::cout << fmt::format("  {}: hinge {}, I = {:.4e} {}\n", leaflet_names[k],
                               point_text(points[k].point.data(), dim), inertia[k], dim == 2 ? "kg m^2/m" : "kg m^2");
  }
}

}  // namespace fsilab::coupling
