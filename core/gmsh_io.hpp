#pragma once
/// Geometry and meshes through gmsh (C++ API, OpenCASCADE kernel).
///
/// Each function returns the whole mesh (call it on rank 0, then distribute()). The mesh
/// `level` is uniform refinement: level L splits every simplex of the level-0 mesh L times
/// (2^dim children each), so that convergence studies refine by exactly h/2 per level.

#include "core/mesh.hpp"

#include <array>
#include <functional>
#include <map>
#include <string>

namespace fsilab {

/// Read a .msh file (any version gmsh reads). Throws naming the file if it is missing/invalid.
GlobalMesh read_msh(const std::string& path, int level = 0);

/// Mesh a .geo file with gmsh, then refine `level` times. `parameters` set the file's
/// `DefineConstant[ name = {default, Name "Parameters/name"} ]` values (ONELAB).
GlobalMesh mesh_geo(const std::string& path, int level = 0, const std::map<std::string, double>& parameters = {});

/// Build a model with the gmsh API inside `build` (gmsh is initialized, a model added, the
/// OpenCASCADE kernel synchronized after), mesh it in `dim` dimensions, refine `level` times.
GlobalMesh mesh_generated(int dim, int level, const std::function<void()>& build);

/// Structured-like unstructured meshes of a box, for verification. Physical groups:
/// cells "domain"; facets "left" (x=min), "right" (x=max), "bottom" (y=min), "top" (y=max) and
/// in 3D "front" (z=min), "back" (z=max). `h` is the level-0 mesh size.
GlobalMesh unit_box_mesh(int dim, double h, int level, const std::array<double, 3>& lower = {0, 0, 0},
                         const std::array<double, 3>& upper = {1, 1, 1});

}  // namespace fsilab
