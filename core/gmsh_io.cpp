#include "core/gmsh_io.hpp"

#include <gmsh.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <filesystem>
#include <stdexcept>
#include <unordered_map>

namespace fsilab {

namespace {

/// gmsh is a process-wide singleton: initialise it for one model's lifetime, quietly.
class GmshSession {
 public:
  GmshSession() {
    gmsh::initialize();
    gmsh::option::setNumber("General.Terminal", 0);
    gmsh::option::setNumber("General.Verbosity", 1);
  }
  ~GmshSession() { gmsh::finalize(); }
  GmshSession(const GmshSession&) = delete;
  GmshSession& operator=(const GmshSession&) = delete;
};

int simplex_type(int dim) { return dim == 1 ? 1 : dim == 2 ? 2 : 4; }  // line2, tri3, tet4

/// Elements of one dimension with the physical tag of their group (0 when in none).
void collect_elements(int dim, std::vector<std::size_t>& node_tags, std::vector<int>& markers) {
  std::unordered_map<std::size_t, bool> seen;
  gmsh::vectorpair groups;
  gmsh::model::getPhysicalGroups(groups, dim);
  auto add_entity = [&](int entity, int marker) {
    std::vector<int> types;
    std::vector<std::vector<std::size_t>> tags, nodes;
    gmsh::model::mesh::getElements(types, tags, nodes, dim, entity);
    const int npe = dim + 1;
    for (std::size_t t = 0; t < types.size(); ++t) {
      if (types[t] != simplex_type(dim))
        throw std::runtime_error("gmsh mesh has non-simplex elements of dimension " + std::to_string(dim) + " (type " +
                                 std::to_string(types[t]) + "); fsilab needs triangles/tetrahedra");
      for (std::size_t e = 0; e < tags[t].size(); ++e) {
        if (!seen.emplace(tags[t][e], true).second) continue;  // in two groups: first wins
        node_tags.insert(node_tags.end(), nodes[t].begin() + e * npe, nodes[t].begin() + (e + 1) * npe);
        markers.push_back(marker);
      }
    }
  };
  for (const auto& [d, tag] : groups) {
    std::vector<int> entities;
    gmsh::model::getEntitiesForPhysicalGroup(d, tag, entities);
    for (int entity : entities) add_entity(entity, tag);
  }
  if (dim == gmsh::model::getDimension()) {
    // Cells outside every physical group still belong to the mesh (marker 0).
    gmsh::vectorpair entities;
    gmsh::model::getEntities(entities, dim);
    for (const auto& [d, entity] : entities) add_entity(entity, 0);
  }
}

/// The current gmsh model as a GlobalMesh (only vertices used by cells are kept).
GlobalMesh extract_model() {
  GlobalMesh mesh;
  mesh.dim = gmsh::model::getDimension();
  if (mesh.dim != 2 && mesh.dim != 3)
    throw std::runtime_error("gmsh model has dimension " + std::to_string(mesh.dim) + "; need 2 or 3");
  const int dim = mesh.dim;

  std::vector<std::size_t> cell_nodes, facet_nodes;
  collect_elements(dim, cell_nodes, mesh.cell_marker);
  {
    gmsh::vectorpair facet_groups;
    gmsh::model::getPhysicalGroups(facet_groups, dim - 1);
    if (!facet_groups.empty()) collect_elements(dim - 1, facet_nodes, mesh.facet_marker);
  }
  if (mesh.cell_marker.empty()) throw std::runtime_error("gmsh model has no cells");

  std::vector<std::size_t> tags;
  std::vector<double> coords, parametric;
  gmsh::model::mesh::getNodes(tags, coords, parametric, -1, -1, false, false);
  std::unordered_map<std::size_t, std::size_t> tag_index;
  for (std::size_t i = 0; i < tags.size(); ++i) tag_index[tags[i]] = i;

  std::unordered_map<std::size_t, int> vertex_of;  // gmsh node tag -> compact vertex
  auto vertex = [&](std::size_t tag) {
    auto [it, inserted] = vertex_of.try_emplace(tag, static_cast<int>(vertex_of.size()));
    if (inserted) {
      const std::size_t i = tag_index.at(tag);
      for (int k = 0; k < dim; ++k) mesh.x.push_back(coords[3 * i + k]);
    }
    return it->second;
  };
  for (std::size_t t : cell_nodes) mesh.cells.push_back(vertex(t));
  for (std::size_t t : facet_nodes) {
    auto it = vertex_of.find(t);
    if (it == vertex_of.end()) throw std::runtime_error("gmsh facet node not on any cell");
    mesh.facets.push_back(it->second);
  }

  // Positive orientation, so that signed volumes detect inversion later.
  for (int c = 0; c < mesh.num_cells(); ++c) {
    int* v = &mesh.cells[static_cast<std::size_t>(c) * (dim + 1)];
    const double* a = &mesh.x[v[0] * dim];
    double J[3][3];
    for (int j = 0; j < dim; ++j)
      for (int k = 0; k < dim; ++k) J[k][j] = mesh.x[v[j + 1] * dim + k] - a[k];
    const double det = dim == 2 ? J[0][0] * J[1][1] - J[0][1] * J[1][0]
                                : J[0][0] * (J[1][1] * J[2][2] - J[1][2] * J[2][1]) -
                                      J[0][1] * (J[1][0] * J[2][2] - J[1][2] * J[2][0]) +
                                      J[0][2] * (J[1][0] * J[2][1] - J[1][1] * J[2][0]);
    if (det < 0) std::swap(v[0], v[1]);
  }

  gmsh::vectorpair groups;
  gmsh::model::getPhysicalGroups(groups);
  for (const auto& [d, tag] : groups) {
    std::string name;
    gmsh::model::getPhysicalName(d, tag, name);
    if (name.empty()) name = std::to_string(tag);
    if (d == dim) mesh.names.cell_groups[name] = tag;
    else if (d == dim - 1) mesh.names.facet_groups[name] = tag;
    else if (d == 0) mesh.names.point_groups[name] = tag;
  }
  return mesh;
}

void refine(int level) {
  for (int l = 0; l < level; ++l) gmsh::model::mesh::refine();
}

/// gmsh reports errors by throwing a std::string; make them ordinary exceptions.
template <class F>
GlobalMesh with_gmsh(F&& f) {
  try {
    return f();
  } catch (const std::string& message) {
    throw std::runtime_error("gmsh: " + message);
  }
}

void require_file(const std::string& path) {
  if (!std::filesystem::exists(path)) throw std::runtime_error("mesh file '" + path + "' does not exist");
}

}  // namespace

GlobalMesh read_msh(const std::string& path, int level) {
  require_file(path);
  return with_gmsh([&] {
    GmshSession session;
    gmsh::open(path);
    refine(level);
    return extract_model();
  });
}

GlobalMesh mesh_geo(const std::string& path, int level, const std::map<std::string, double>& parameters) {
  require_file(path);
  return with_gmsh([&] {
    GmshSession session;
    for (const auto& [name, value] : parameters) gmsh::onelab::setNumber("Parameters/" + name, {value});
    gmsh::open(path);
    gmsh::model::mesh::generate(gmsh::model::getDimension());
    refine(level);
    return extract_model();
  });
}

GlobalMesh mesh_generated(int dim, int level, const std::function<void()>& build) {
  return with_gmsh([&] {
    GmshSession session;
    gmsh::model::add("fsilab");
    build();
    gmsh::model::occ::synchronize();
    gmsh::model::mesh::generate(dim);
    refine(level);
    return extract_model();
  });
}

GlobalMesh unit_box_mesh(int dim, double h, int level, const std::array<double, 3>& lower,
                         const std::array<double, 3>& upper) {
  return mesh_generated(dim, level, [&] {
    namespace occ = gmsh::model::occ;
    const int body = dim == 2 ? occ::addRectangle(lower[0], lower[1], 0, upper[0] - lower[0], upper[1] - lower[1])
                              : occ::addBox(lower[0], lower[1], lower[2], upper[0] - lower[0], upper[1] - lower[1],
                                            upper[2] - lower[2]);
    occ::synchronize();
    gmsh::option::setNumber("Mesh.MeshSizeMin", h);
    gmsh::option::setNumber("Mesh.MeshSizeMax", h);
    gmsh::model::setPhysicalName(dim, gmsh::model::addPhysicalGroup(dim, {body}, 1), "domain");
    // Name each side by the coordinate plane its bounding box lies in.
    const char* names[3][2] = {{"left", "right"}, {"bottom", "top"}, {"front", "back"}};
    std::map<std::string, std::vector<int>> sides;
    gmsh::vectorpair boundary;
    gmsh::model::getBoundary({{dim, body}}, boundary, false, false, false);
    // OpenCASCADE pads bounding boxes by about 1e-7 of the model size.
    const double tol = 1e-5 * (upper[0] - lower[0]);
    for (const auto& [d, tag] : boundary) {
      double b[6];
      gmsh::model::getBoundingBox(d, std::abs(tag), b[0], b[1], b[2], b[3], b[4], b[5]);
      for (int k = 0; k < dim; ++k) {
        if (std::abs(b[k + 3] - b[k]) > tol) continue;
        sides[names[k][std::abs(b[k] - lower[k]) < tol ? 0 : 1]].push_back(std::abs(tag));
      }
    }
    int next = 10;
    for (const auto& [name, tags] : sides)
      gmsh::model::setPhysicalName(dim - 1, gmsh::model::addPhysicalGroup(dim - 1, tags, next++), name);
  });
}

}  // namespace fsilab
