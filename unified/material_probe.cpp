#include "unified/material_probe.hpp"

namespace fsilab::unified {

namespace {

Mesh with_coordinates(const Mesh& mesh, const std::vector<double>& x) {
  Mesh copy = mesh;
  copy.x = x;
  return copy;
}

}  // namespace

MaterialProbe::MaterialProbe(const Mesh& mesh, const std::vector<double>& reference, const std::array<double, 3>& X)
    : mesh_(&mesh),
      reference_(with_coordinates(mesh, reference)),
      space_(reference_, 1, mesh.dim),
      probe_(space_, X),
      field_(space_.overlap_map()) {}

std::array<double, 3> MaterialProbe::displacement() const {
  const int d = mesh_->dim;
  {
    auto u = field_.getDataNonConst(0);
    for (int v = 0; v < mesh_->num_vertices(); ++v)
      for (int a = 0; a < d; ++a) {
        const std::size_t k = static_cast<std::size_t>(v) * d + a;
        u[static_cast<std::size_t>(space_.vertex_node(v)) * d + a] = mesh_->x[k] - reference_.x[k];
      }
  }
  const std::vector<double> u = probe_.evaluate(field_);
  std::array<double, 3> result{0, 0, 0};
  for (int a = 0; a < d; ++a) result[a] = u[a];
  return result;
}

}  // namespace fsilab::unified
