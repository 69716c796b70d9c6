#pragma once
/// The stress state of the solid cells of the unified continuum (DESIGN §3.4), with the
/// reference geometry it is measured against.
///
/// Per cell: the deformation gradient F (path (b), identity in fluid cells) and, with the rate
/// form, the carried stress tau of the paper's equation (7) (path (a), zero otherwise), both
/// in 3 x 3 matrices of which the top-left D x D is used. A step reads them at t^{n-1}; only
/// an accepted step moves them to t^n, from the midpoint velocity Ū of the step:
///   F^n = F^{n-1} + k grad_X Ū   (the mesh moves with the material, solid_cell.hpp),
///   tau^n from (7) with the Cayley velocity gradient that carries F^{n-1} to F^n.
/// The drifts say how well the state and the geometry, and tau and the neo-Hookean stress it
/// integrates, still agree.

#include "core/assembler.hpp"
#include "core/mesh.hpp"

#include <Eigen/Dense>

#include <vector>

namespace fsilab::unified {

/// How far the solid is from keeping its volume: the relative change of its total volume and
/// the largest |det F - 1| of a cell.
struct SolidVolumeChange {
  double total = 0.0, max_cell = 0.0;
};

class SolidState {
 public:
  /// The current coordinates of `mesh` are the reference configuration; `solid[c]` marks the
  /// cells that carry a state. `shear_modulus` is the rate form's mu (unused without it).
  SolidState(const Mesh& mesh, std::vector<char> solid, bool rate_form, double shear_modulus);

  /// The reference map's inverse J_0^{-1} of a cell (3 x 3, identity outside D x D).
  const Eigen::Matrix3d& reference_inverse(int c) const { return G0_inv_[c]; }
  /// The reference cell's diameter.
  double reference_diameter(int c) const { return h0_[c]; }
  const Eigen::Matrix3d& F(int c) const { return F_[c]; }
  const Eigen::Matrix3d& tau(int c) const { return tau_[c]; }
  const std::vector<Eigen::Matrix3d>& deformation_gradients() const { return F_; }
  const std::vector<Eigen::Matrix3d>& stresses() const { return tau_; }

  /// Moves the state to t^n from the accepted midpoint velocity (ghosted (u, p) of `assembler`'s
  /// space, D + 1 components per vertex).
  void accept(const Assembler& assembler, const la::Vector& w_ghosted, double k);

  /// Cell c begins to carry a state in its present configuration: its reference becomes the
  /// current cell, F = I, tau = 0, so that it joins stress-free (a contact-closed cell, or a
  /// leaflet whose starting stress is reset).
  void begin_state(int c);
  /// Every solid cell's F becomes its geometry's, J J_0^{-1}, after the mesh was moved between
  /// steps; with the rate form tau turns with it, Q tau Q^T for Q = F_new F_old^{-1} (the
  /// rotation, for a rigid placement).
  void follow_geometry();
  /// Cell c carries no state any more (a contact-closed cell released to the fluid).
  void end_state(int c);
  bool carries_state(int c) const { return solid_[c] != 0; }

  /// Largest |F^n - F(geometry)| over the solid cells (collective).
  double geometry_drift() const;
  /// Largest |tau - mu (F F^T - I)| / mu over the solid cells (collective).
  double rate_drift() const;
  /// Collective.
  SolidVolumeChange volume_change() const;

  /// What a failed step is rewound to.
  struct Saved {
    std::vector<Eigen::Matrix3d> F, tau;
  };
  Saved save() const { return {F_, tau_}; }
  /// The reference inverses, diameters and flags as checkpoint cell arrays (9, 1 and 1 values
  /// a cell), and back: a cell that began its state during the run has its own reference.
  void references_to_arrays(std::vector<double>& G0_inv, std::vector<double>& h0, std::vector<double>& carries) const;
  void references_from_arrays(const std::vector<double>& G0_inv, const std::vector<double>& h0,
                              const std::vector<double>& carries);
  void restore(const Saved& s);

  /// F and tau as checkpoint cell arrays (9 values a cell, row-major), and back.
  void to_arrays(std::vector<double>& F, std::vector<double>& tau) const;
  void from_arrays(const std::vector<double>& F, const std::vector<double>& tau);

 private:
  const Mesh* mesh_;
  std::vector<char> solid_;
  bool rate_form_;
  double mu_;
  std::vector<Eigen::Matrix3d> G0_inv_;
  std::vector<double> h0_;
  std::vector<Eigen::Matrix3d> F_, tau_;
};

/// The map of cell c from the reference simplex, J = [x_1 - x_0, ..., x_d - x_0], in a 3 x 3
/// matrix (identity outside the top-left d x d), at the mesh's current coordinates.
Eigen::Matrix3d cell_jacobian(const Mesh& mesh, int c);

}  // namespace fsilab::unified
