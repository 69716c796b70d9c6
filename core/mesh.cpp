#include "core/mesh.hpp"

#include <cmath>
#include <stdexcept>

namespace fsilab {

namespace {
int lookup(const std::map<std::string, int>& groups, const std::string& name, const char* what) {
  auto it = groups.find(name);
  if (it != groups.end()) return it->second;
  std::string known;
  for (const auto& [n, tag] : groups) known += (known.empty() ? "" : ", ") + n;
  throw std::runtime_error("mesh has no " + std::string(what) + " physical group '" + name +
                           "' (known: " + (known.empty() ? "none" : known) + ")");
}
}  // namespace

int PhysicalNames::cell_tag(const std::string& name) const { return lookup(cell_groups, name, "cell"); }
int PhysicalNames::facet_tag(const std::string& name) const { return lookup(facet_groups, name, "facet"); }

std::array<double, 3> Mesh::cell_centroid(int c) const {
  std::array<double, 3> centroid{0, 0, 0};
  const int* v = cell_vertices(c);
  for (int i = 0; i <= dim; ++i)
    for (int a = 0; a < dim; ++a) centroid[a] += vertex(v[i])[a] / (dim + 1);
  return centroid;
}

double Mesh::cell_volume(int c) const {
  const int* v = cell_vertices(c);
  if (dim == 2) {
    const double *a = vertex(v[0]), *b = vertex(v[1]), *d = vertex(v[2]);
    return 0.5 * ((b[0] - a[0]) * (d[1] - a[1]) - (d[0] - a[0]) * (b[1] - a[1]));
  }
  const double *a = vertex(v[0]), *b = vertex(v[1]), *d = vertex(v[2]), *e = vertex(v[3]);
  const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
  const double w[3] = {d[0] - a[0], d[1] - a[1], d[2] - a[2]};
  const double z[3] = {e[0] - a[0], e[1] - a[1], e[2] - a[2]};
  return (u[0] * (w[1] * z[2] - w[2] * z[1]) - u[1] * (w[0] * z[2] - w[2] * z[0]) +
          u[2] * (w[0] * z[1] - w[1] * z[0])) /
         6.0;
}

double Mesh::cell_diameter(int c) const {
  const int* v = cell_vertices(c);
  double h2 = 0.0;
  for (int i = 0; i <= dim; ++i)
    for (int j = i + 1; j <= dim; ++j) {
      double d2 = 0.0;
      for (int k = 0; k < dim; ++k) {
        const double d = vertex(v[i])[k] - vertex(v[j])[k];
        d2 += d * d;
      }
      h2 = std::max(h2, d2);
    }
  return std::sqrt(h2);
}

double Mesh::facet_measure(int f) const {
  const int* v = &facets[static_cast<size_t>(f) * dim];
  if (dim == 2) return std::hypot(vertex(v[1])[0] - vertex(v[0])[0], vertex(v[1])[1] - vertex(v[0])[1]);
  const double *a = vertex(v[0]), *b = vertex(v[1]), *d = vertex(v[2]);
  const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
  const double w[3] = {d[0] - a[0], d[1] - a[1], d[2] - a[2]};
  const double n[3] = {u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]};
  return 0.5 * std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
}

int Mesh::rank() const {
  int r = 0;
  MPI_Comm_rank(comm, &r);
  return r;
}
int Mesh::size() const {
  int s = 1;
  MPI_Comm_size(comm, &s);
  return s;
}

}  // namespace fsilab
