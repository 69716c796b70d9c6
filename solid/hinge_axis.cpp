#include "solid/hinge_axis.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

namespace fsilab::solid {

namespace {

double dot(const Vector3& u, const Vector3& v) { return u[0] * v[0] + u[1] * v[1] + u[2] * v[2]; }

Vector3 cross(const Vector3& u, const Vector3& v) {
  return {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
}

}  // namespace

Vector3 HingeAxis::lever(const double* x, int dim) const {
  Vector3 r{0.0, 0.0, 0.0};
  for (int i = 0; i < dim; ++i) r[i] = x[i] - point[i];
  return r;
}

Vector3 HingeAxis::across(const Vector3& r) const {
  const double along = dot(direction, r);
  return {r[0] - along * direction[0], r[1] - along * direction[1], r[2] - along * direction[2]};
}

double HingeAxis::distance(const double* x, int dim) const {
  if (dim == 2) return std::hypot(x[0] - point[0], x[1] - point[1]);  // the axis is z
  const Vector3 r = across(lever(x, dim));
  return std::sqrt(dot(r, r));
}

double HingeAxis::moment(const Vector3& r, const Vector3& force) const { return dot(direction, cross(r, force)); }

Vector3 HingeAxis::turned(const Vector3& r, double phi) const {
  const double c = std::cos(phi), s = std::sin(phi), along = (1.0 - c) * dot(direction, r);
  const Vector3 ar = cross(direction, r);
  return {c * r[0] + s * ar[0] + along * direction[0], c * r[1] + s * ar[1] + along * direction[1],
          c * r[2] + s * ar[2] + along * direction[2]};
}

std::vector<HingeAxis> hinge_axes_from_json(const nlohmann::json& hinges, int dim) {
  const std::size_t n = hinges.at("leaflets").size();
  const auto xyz = hinges.at("points").get<std::vector<double>>();
  if (xyz.size() != static_cast<std::size_t>(dim) * n)
    throw std::runtime_error(fmt::format("hinges.points: expected {} coordinates for each of the {} leaflets ({} "
                                         "numbers) in {}D, got {}",
                                         dim, n, dim * n, dim, xyz.size()));
  std::vector<HingeAxis> axes(n);
  for (std::size_t k = 0; k < n; ++k)
    for (int i = 0; i < dim; ++i) axes[k].point[i] = xyz[k * dim + i];
  if (!hinges.contains("axes")) return axes;
  if (dim != 3)
    throw std::runtime_error("hinges.axes: the hinge axes are given in 3D only (in 2D each turns about z)");
  const auto a = hinges.at("axes").get<std::vector<double>>();
  if (a.size() != 3 * n)
    throw std::runtime_error(fmt::format(
        "hinges.axes: expected a direction (x, y, z) for each of the {} leaflets ({} numbers), got {}", n, 3 * n,
        a.size()));
  for (std::size_t k = 0; k < n; ++k) {
    const Vector3 d{a[3 * k], a[3 * k + 1], a[3 * k + 2]};
    const double norm = std::sqrt(dot(d, d));
    if (!(norm > 0.0) || !std::isfinite(norm))
      throw std::runtime_error(fmt::format("hinges.axes: the direction of leaflet {} is ({}, {}, {}), not a direction",
                                           k + 1, d[0], d[1], d[2]));
    axes[k].direction = {d[0] / norm, d[1] / norm, d[2] / norm};
  }
  return axes;
}

int nearest_axis(const std::vector<HingeAxis>& axes, const double* x, int dim) {
  int best = -1;
  double best_d = 0.0;
  bool tie = false;
  for (std::size_t k = 0; k < axes.size(); ++k) {
    const double d = axes[k].distance(x, dim);
    if (best < 0 || d < best_d) {
      tie = best >= 0 && d > best_d * (1.0 - 1e-12);
      best = static_cast<int>(k);
      best_d = d;
    } else if (d < best_d * (1.0 + 1e-12)) {
      tie = true;
    }
  }
  return tie ? -1 : best;
}

}  // namespace fsilab::solid
