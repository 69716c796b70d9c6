#include "core/mesh_region.hpp"

#include "core/facet_key.hpp"

#include <algorithm>
#include <stdexcept>
#include <unordered_set>

namespace fsilab {

GlobalMesh restrict_to_regions(const GlobalMesh& mesh, const std::vector<std::string>& regions,
                               std::vector<int>* vertex_parent) {
  std::vector<int> tags;
  for (const auto& name : regions) tags.push_back(mesh.names.cell_tag(name));
  const int d = mesh.dim, vpc = d + 1;
  GlobalMesh sub;
  sub.dim = d;
  sub.names.facet_groups = mesh.names.facet_groups;
  sub.names.point_groups = mesh.names.point_groups;
  for (const auto& name : regions) sub.names.cell_groups[name] = mesh.names.cell_tag(name);

  std::vector<int> new_index(mesh.num_vertices(), -1), parent;
  auto keep_vertex = [&](int v) {
    if (new_index[v] < 0) {
      new_index[v] = static_cast<int>(parent.size());
      parent.push_back(v);
      sub.x.insert(sub.x.end(), mesh.x.begin() + static_cast<std::ptrdiff_t>(v) * d,
                   mesh.x.begin() + static_cast<std::ptrdiff_t>(v + 1) * d);
    }
    return new_index[v];
  };
  // A facet stays if it is a face of a kept cell; the facets of an interface then become
  // boundary facets of each region. Its vertices being kept is not enough: the clamped edge
  // of a thin 3D leaflet is a strip of solid faces whose every vertex the fluid touches too.
  std::unordered_set<FacetKey, FacetKeyHash> faces;
  for (int c = 0; c < mesh.num_cells(); ++c) {
    if (std::find(tags.begin(), tags.end(), mesh.cell_marker[c]) == tags.end()) continue;
    const int* cell = &mesh.cells[static_cast<std::size_t>(c) * vpc];
    for (int i = 0; i < vpc; ++i) sub.cells.push_back(keep_vertex(cell[i]));
    sub.cell_marker.push_back(mesh.cell_marker[c]);
    for (int opposite = 0; opposite < vpc; ++opposite) {
      int face[3];
      for (int i = 0, k = 0; i < vpc; ++i)
        if (i != opposite) face[k++] = cell[i];
      faces.insert(facet_key(face, d));
    }
  }
  if (sub.cells.empty()) throw std::runtime_error("the mesh regions selected have no cells");
  for (int f = 0; f < mesh.num_facets(); ++f) {
    if (!faces.count(facet_key(&mesh.facets[static_cast<std::size_t>(f) * d], d))) continue;
    for (int i = 0; i < d; ++i) sub.facets.push_back(new_index[mesh.facets[f * d + i]]);
    sub.facet_marker.push_back(mesh.facet_marker[f]);
  }
  if (vertex_parent) *vertex_parent = std::move(parent);
  return sub;
}

}  // namespace fsilab
