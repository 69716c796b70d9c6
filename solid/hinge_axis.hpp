#pragma once
/// The hinge of a rigid or a very stiff leaflet as a line: a point h on it and its unit
/// direction a. In 2D the axis is the z line through the hinge point (a = e_z), so that a
/// turn about it is the plane rotation; in 3D the case gives a (hinges.axes).
///
/// A turn by φ about the axis (Rodrigues): R(φ) r = cos φ r + sin φ a × r + (1 - cos φ)(a · r) a,
/// for r = x - h. The moment about the axis of a force F at x is a · (r × F), and a turn moves
/// only r⊥ = r - (a · r) a, the part of r across the axis.
/// Used by coupling/ (the rigid participant) and unified/ (the stiff plates' constraint) alike.

#include <nlohmann/json.hpp>

#include <array>
#include <vector>

namespace fsilab::solid {

using Vector3 = std::array<double, 3>;

struct HingeAxis {
  Vector3 point{0.0, 0.0, 0.0};
  Vector3 direction{0.0, 0.0, 1.0};  ///< unit

  /// x - point, for x of `dim` coordinates (z = 0 in 2D).
  Vector3 lever(const double* x, int dim) const;
  /// The part of the lever across the axis.
  Vector3 across(const Vector3& r) const;
  /// The distance of x (of `dim` coordinates) from the axis line.
  double distance(const double* x, int dim) const;
  /// a · (r × F): the moment about the axis of the force F at the lever r.
  double moment(const Vector3& r, const Vector3& force) const;
  /// R(φ) r.
  Vector3 turned(const Vector3& r, double phi) const;
};

/// The axes of the case's leaflets (`hinges`): hinges.points (x, y per leaflet in 2D; x, y, z
/// in 3D) and, in 3D, hinges.axes (a direction per leaflet, normalized here; default z).
/// Throws std::runtime_error naming the key for a list of the wrong length, a zero direction, or
/// hinges.axes in 2D (where the axis is z).
std::vector<HingeAxis> hinge_axes_from_json(const nlohmann::json& hinges, int dim);

/// The axis nearest to x (of `dim` coordinates); -1 on a tie (to 1e-12, relative).
int nearest_axis(const std::vector<HingeAxis>& axes, const double* x, int dim);

}  // namespace fsilab::solid
