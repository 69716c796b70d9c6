#pragma once
/// The discrete total Lagrangian solid: internal force, consistent tangent, mass, loads.
///
/// The mesh is the reference configuration and is never moved: the displacement u lives on a
/// vector P1 or P2 space over it (FunctionSpace: node-major, components interleaved), and
/// every integral is over the reference body. With F = I + Grad u and the law's P(F):
///
///   internal force  f_int(u)_(i,a) = int P(F)_aJ dN_i/dX_J dX
///   tangent         K(u)_(i,a),(j,b) = int dN_i/dX_J A_aJbL(F) dN_j/dX_L dX,  A = dP/dF
///   mass            M_(i,a),(j,b) = int rho_0 N_i N_j delta_ab dX
///   external force  f_ext_(i,a) = int b_0,a N_i dX + int_{Gamma_N} t_0,a N_i dA
///
/// Loads are dead loads in the reference configuration: b_0 is per unit reference volume
/// (gravity: rho_0 g), t_0 per unit reference area (the first Piola traction P N). A fluid
/// traction given on the deformed interface must be pulled back by whoever computes it
/// (t_0 dA = t da); see solid/coupling_interface.hpp.

#include "core/assembler.hpp"
#include "core/function_space.hpp"
#include "solid/material.hpp"

#include <functional>
#include <memory>
#include <vector>

namespace fsilab::solid {

/// Body force per unit reference volume at reference point X (dim components into b).
using BodyForce = std::function<void(const double* X, double* b)>;
/// Traction per unit reference area at reference point X on a marked boundary.
using TractionFunction = std::function<void(const double* X, double* t)>;

class SolidOperator {
 public:
  /// degree 1 or 2; density rho_0 in the reference configuration.
  SolidOperator(const Mesh& mesh, int degree, Material material, double density);

  const Mesh& mesh() const { return *mesh_; }
  const FunctionSpace& space() const { return space_; }
  const Assembler& assembler() const { return assembler_; }
  const Material& material() const { return material_; }
  double density() const { return density_; }

  /// Gravity: b_0 = rho_0 g (g has dim components).
  void set_gravity(const std::vector<double>& g);
  void set_body_force(BodyForce b) { body_force_ = std::move(b); }
  /// A traction given as a function on the facets with any of `markers` (added to others).
  void add_traction(std::vector<int> markers, TractionFunction t);
  /// A traction given as a nodal field of space() (owned map) on the facets with `markers`;
  /// replaces the previous field. This is how a fluid solver loads the solid.
  void set_traction_field(std::vector<int> markers, const la::Vector& traction);
  void clear_loads();

  /// Owned-map vectors; `u` on the owned map.
  Teuchos::RCP<la::Vector> internal_force(const la::Vector& u) const;
  Teuchos::RCP<la::Vector> external_force() const;
  /// stiffness_factor * K(u) + mass_factor * M, assembled (fill-complete).
  Teuchos::RCP<la::FECrsMatrix> tangent(const la::Vector& u, double stiffness_factor = 1.0,
                                        double mass_factor = 0.0) const;
  Teuchos::RCP<la::FECrsMatrix> mass() const;
  /// Stored energy int W(F) dX (collective).
  double strain_energy(const la::Vector& u) const;
  /// Per local cell, the largest von Mises stress of the valve paper's eq. (16) over its
  /// quadrature points (solid/von_mises.hpp), of the law's Cauchy stress sigma = P F^T / J;
  /// in 2D of the plane-strain 3D state (F_zz = 1, so sigma_zz comes from the law). `u` on
  /// the owned map. Local: no communication beyond the ghost exchange.
  std::vector<double> cell_von_mises(const la::Vector& u) const;
  /// Smallest det F over the quadrature points (collective): <= 0 means an inverted element.
  double min_jacobian(const la::Vector& u) const;

  /// Owned dofs of the nodes on facets with any of `markers` (component < 0: all components).
  std::vector<int> boundary_dofs(const std::vector<int>& markers, int component = -1) const {
    return assembler_.boundary_dofs(markers, component);
  }

 private:
  struct TractionTerm {
    std::vector<int> markers;
    TractionFunction function;
  };

  void add_body_force(la::FEMultiVector& b) const;
  /// The traction functions and the traction field on their facets.
  void add_tractions(la::FEMultiVector& b) const;

  const Mesh* mesh_;
  FunctionSpace space_;
  Assembler assembler_;
  Material material_;
  double density_;
  BodyForce body_force_;
  std::vector<TractionTerm> tractions_;
  std::vector<int> traction_field_markers_;
  std::unique_ptr<la::Vector> traction_field_;  ///< ghosted
};

}  // namespace fsilab::solid
