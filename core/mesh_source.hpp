#pragma once
/// The mesh a case asks for, from its `geometry:` section: a built-in generator or a gmsh
/// file (.msh read, .geo meshed), refined `level` times, partitioned over the communicator.

#include "core/mesh.hpp"

#include <nlohmann/json.hpp>

namespace fsilab {

/// Built on rank 0 only (other ranks get an empty mesh).
GlobalMesh build_global_mesh(const nlohmann::json& geometry, MPI_Comm comm);

/// Built, checked (no inverted cell) and distributed. Collective; throws on every rank.
Mesh load_mesh(const nlohmann::json& geometry, MPI_Comm comm);

}  // namespace fsilab
