#include "core/mesh_source.hpp"

#include "core/collective.hpp"
#include "core/gmsh_io.hpp"
#include "core/mesh_region.hpp"
#include "core/partition.hpp"

#include <filesystem>
#include <map>
#include <stdexcept>

namespace fsilab {

GlobalMesh build_global_mesh(const nlohmann::json& geometry, MPI_Comm comm) {
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  if (rank != 0) return {};
  const int dim = geometry.at("dim");
  const int level = geometry.value("level", 0);
  GlobalMesh mesh;
  if (geometry.contains("generator")) {
    const std::string generator = geometry.at("generator");
    if (generator != "unit-box") throw std::runtime_error("geometry.generator: unknown generator '" + generator + "'");
    mesh = unit_box_mesh(dim, geometry.at("h").get<double>(), level);
  } else {
    const std::string file = geometry.at("file");
    const std::string ext = std::filesystem::path(file).extension().string();
    std::map<std::string, double> parameters;
    const nlohmann::json given = geometry.value("parameters", nlohmann::json::object());
    for (const auto& [name, value] : given.items()) parameters[name] = value.get<double>();
    mesh = ext == ".geo" ? mesh_geo(file, level, parameters) : read_msh(file, level);
  }
  if (geometry.contains("regions"))
    mesh = restrict_to_regions(mesh, geometry.at("regions").get<std::vector<std::string>>());
  if (mesh.dim != dim)
    throw std::runtime_error("geometry.dim is " + std::to_string(dim) + " but the mesh is " + std::to_string(mesh.dim) +
                             "-dimensional");
  return mesh;
}

Mesh load_mesh(const nlohmann::json& geometry, MPI_Comm comm) {
  // An error on rank 0 (missing file, gmsh failure) must reach every rank, not hang them.
  std::string error;
  GlobalMesh global;
  try {
    global = build_global_mesh(geometry, comm);
  } catch (const std::exception& e) {
    error = e.what();
  }
  throw_on_every_rank(comm, error);
  Mesh mesh = distribute(global, comm);
  int inverted = -1;
  for (int c = 0; c < mesh.num_cells() && inverted < 0; ++c)
    if (mesh.cell_volume(c) <= 0.0) inverted = c;
  long long first = inverted >= 0 ? mesh.cell_original_id[inverted] : -1, worst = -1;
  MPI_Allreduce(&first, &worst, 1, MPI_LONG_LONG, MPI_MAX, comm);
  if (worst >= 0)
    throw std::runtime_error("mesh cell " + std::to_string(worst) + " is inverted or degenerate (volume <= 0)");
  return mesh;
}

}  // namespace fsilab
